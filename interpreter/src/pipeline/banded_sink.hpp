// BandedSink: the Sink of a one-thread full frame that records the walk's device geometry and
// draws it band by band, so that each band's rows stay in the core's cache while they are
// cleared and drawn. Every primitive is recorded once (a closed set of plain command structs, as
// SkRecord does) with the frame rows it may touch (BoundsSink's conservative box) and appended
// to the list of each band it meets; a flush clears each band (the first time) and replays its
// list into a RasterSink whose canvas is clipped to the band. draw_segments gives the same
// pixels inside any clip box, so the banded picture is the whole one exactly. A flood or
// boundary fill reads the picture: it flushes, is drawn on the whole clip box, and recording
// goes on. With Banding::Auto a picture whose first primitives write few pixels each (long
// lines, small stars: walk-bound, not cache-bound) is drawn directly after that probe. Short
// opaque thin lines inside the clip box are recorded apart, as 12-byte ThinLines per band.
#pragma once

#include "pipeline/bounds_sink.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/raster_sink.hpp"
#include "pipeline/segment_walker.hpp"
#include "raster/coverage_mask.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace df::pipeline {

namespace band_command {

struct Polyline {
    std::uint32_t first;
    std::uint32_t count;
    raster::PolylineClosure closure;
    raster::Stroke stroke;
    int phase; // the pattern index the walk had at the first point
};
struct Shape {
    std::uint32_t first;
    std::uint32_t count;
    raster::PolylineClosure closure;
    raster::Stroke stroke;
};
// An area's interior, already clipped to the whole clip region (RasterSink::clip_area); its
// outline is recorded as a closed Polyline from phase 0, as RasterSink::area draws it.
struct ClippedFill {
    std::uint32_t first;
    std::uint32_t count;
    raster::Paint paint;
};
struct Box {
    Point a;
    Point b;
    raster::Paint paint;
};
struct Conic {
    DeviceConic conic;
    ConicPart part;
    Filled filled;
    AreaStyle style;
    raster::Stroke line;
};
struct Dot {
    Point at;
    Color color;
};
struct Marker {
    Point at;
    MarkerType type;
    Color color;
};
struct Text {
    Point anchor;
    std::uint32_t first;
    std::uint32_t count;
    int scale;
    TextDirection direction;
    Color color;
};

// An opaque solid 1-pixel line whose end pixels lie in the clip box, recorded by itself (not as
// a BandCommand) in the lists of lines of the bands it meets: its first pixel and its algorithm,
// the offset to its last pixel, and its colour as it is (the line is opaque).
// 12 bytes: W2's 100,000 short lines record in 1.2 MB.
struct ThinLine {
    std::uint32_t xy;     // x | algorithm << 15 | y << 16 (x < 2^15; 1: DDA, 0: Bresenham)
    std::uint32_t offset; // (dx | dy << 16) as 16-bit two's complements
    std::uint32_t argb;

    static_assert(static_cast<int>(LineAlgorithm::Bresenham) == 0 &&
                  static_cast<int>(LineAlgorithm::Dda) == 1);
    int x() const { return static_cast<int>(xy & 0x7FFFu); }
    int y() const { return static_cast<int>(xy >> 16); }
    LineAlgorithm algorithm() const { return static_cast<LineAlgorithm>((xy >> 15) & 1u); }
    int dx() const { return static_cast<std::int16_t>(offset & 0xFFFFu); }
    int dy() const { return static_cast<std::int16_t>(offset >> 16); }
};

} // namespace band_command

using BandCommand = std::variant<band_command::Polyline, band_command::Shape,
                                 band_command::ClippedFill, band_command::Box, band_command::Conic,
                                 band_command::Dot, band_command::Marker, band_command::Text>;

class BandedSink {
public:
    // frame: the picture (device row y is memory row frame.height-1-y); clip: the pixels that
    // may be written (inside frame); clip_rect: the whole clip region in device coordinates
    // (polygons are clipped to it whatever part is drawn). Every row of frame is filled with
    // background before anything is drawn on it.
    BandedSink(PixelView frame, const raster::DeviceBox& clip, const clip::ClipRect& clip_rect,
               Color background, const BandedDraw& how);
    ~BandedSink();
    BandedSink(const BandedSink&) = delete;
    BandedSink& operator=(const BandedSink&) = delete;

    void pick_id(std::int32_t) {}
    // The line instruction's case (two points, opaque solid 1-pixel stroke, both end pixels in
    // the clip box) is recorded inline as a ThinLine once the picture is drawn in bands.
    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int& phase) {
        if (thin_lines_fit_ && points.size() == 2 && closure == raster::PolylineClosure::Open &&
            stroke.mask == 0xFFFF && stroke.width <= 1) {
            if (thin_lines_ && stroke.color.opaque() && inside(points[0], points[1])) {
                record_thin_line(points[0], points[1], stroke, phase);
                return;
            }
            if (!direct_ && skipped_beyond(points[0], points[1], phase)) {
                return;
            }
        }
        polyline_general(points, closure, stroke, phase);
    }
    // polyline({a, b}, Open, stroke, phase) for a stroke that is raster::thin_opaque_solid.
    [[gnu::always_inline]] void thin_line(Point a, Point b, const raster::Stroke& stroke,
                                          int& phase) {
        if (thin_lines_ && inside(a, b)) {
            record_thin_line(a, b, stroke, phase);
            return;
        }
        const Point ends[2] = {a, b};
        polyline(ends, raster::PolylineClosure::Open, stroke, phase);
    }
    void shape(std::span<const Point> points, raster::PolylineClosure closure,
               const raster::Stroke& stroke);
    void area(std::span<const Point> points, const AreaStyle& style);
    void box(Point a, Point b, const raster::Paint& paint);
    void conic(const DeviceConic& c, ConicPart part, const AreaStyle& style,
               const raster::Stroke& line, Filled filled);
    void dot(Point p, Color color);
    void marker(Point p, MarkerType type, Color color);
    void text(Point anchor, std::string_view chars, int scale, TextDirection direction,
              Color color);
    void flood(Point seed, const raster::Paint& paint);
    void boundary(Point seed, Color border, const raster::Paint& paint);

    // Draws what is recorded (and clears the bands not yet cleared): the picture is complete.
    void finish();

    // Whether the probe sent the picture to the direct path; from then on the caller may walk
    // straight into direct_sink() (drawing on the whole clip box), skipping this sink's calls.
    bool drawing_directly() const { return direct_; }
    // Whether the probe may still send the picture to the direct path (else the caller need
    // not look at drawing_directly() again).
    bool probing() const {
        return !direct_ && how_.banding == Banding::Auto && probed_ < how_.probe;
    }
    RasterSink& direct_sink() { return direct_sink_; }

private:
    // The device bounds, within the clip box, of what one sink call would draw.
    template <class Call>
    DeviceBounds bounded(Call&& call) const {
        BoundsSink bounds(clip_);
        call(bounds);
        return bounds.bounds();
    }
    // What the probe counts of a command's pixels, from its box (w x h): a fill about half of
    // the box; lines, conic outlines, text and markers nothing, since they gain nothing from
    // the bands (W1 1.18x and W6 1.62x slower in bands of 64 rows: their rows are scattered or
    // few, and each band a line crosses clips it again; W4o's circles, 80 % of them cut by a
    // band edge, 2,025 instructions a circle drawn whole against 4,081 in bands, 1.48x faster
    // whole on a Zen 5, whose L3 takes the frame's scattered stores well).
    // A short line (ShortLine: a thin opaque line in the clip box of at most short_line_steps
    // steps) counts as work_threshold pixels: W2's lines gain from the bands once they are
    // recorded as ThinLines (their stores hit L2 instead of a slow L3), W1's long ones do not.
    enum class Work : std::uint8_t { Line, ShortLine, Fill };
    static constexpr std::int64_t short_line_steps = 32;

    // Whether a and b name pixels of the clip box (false for NaN; inside a box of non-negative
    // pixels floor is truncation). Without branches: with SSE2, 4 compares of coordinate pairs
    // (W2: 16 instructions a line fewer than 8 scalar compares), else the 8 compares.
    bool inside(Point a, Point b) const {
#if defined(__SSE2__)
        const __m128d pa = _mm_set_pd(a.y, a.x);
        const __m128d pb = _mm_set_pd(b.y, b.x);
        const __m128d in = _mm_and_pd(_mm_and_pd(_mm_cmple_pd(begin_, pa), _mm_cmplt_pd(pa, end_)),
                                      _mm_and_pd(_mm_cmple_pd(begin_, pb), _mm_cmplt_pd(pb, end_)));
        return _mm_movemask_pd(in) == 3;
#else
        return (a.x >= x_begin_) & (a.x < x_end_) & (a.y >= y_begin_) & (a.y < y_end_) &
               (b.x >= x_begin_) & (b.x < x_end_) & (b.y >= y_begin_) & (b.y < y_end_);
#endif
    }
    [[gnu::always_inline]] void record_thin_line(Point a, Point b, const raster::Stroke& stroke,
                                                 int& phase) {
        const auto x0 = static_cast<int>(a.x);
        const auto y0 = static_cast<int>(a.y);
        const auto y1 = static_cast<int>(b.y);
        const int dx = static_cast<int>(b.x) - x0;
        const int dy = y1 - y0;
        // In masks rather than std::min and std::max, which g++ compiled to branches that
        // W2's random directions mispredicted half the time (0.5 a line).
        const int x_sign = dx >> 31; // -1 when negative (C++20: arithmetic shift)
        const int y_sign = dy >> 31;
        const int x_steps = (dx ^ x_sign) - x_sign;
        const int y_steps = (dy ^ y_sign) - y_sign;
        const int more = x_steps - y_steps;
        const int steps = y_steps + (more & ~(more >> 31));
        phase = ((phase & 15) + steps + 1) & 15;
        const std::size_t first = band_of_row_[static_cast<std::size_t>(y0 + (dy & y_sign))];
        const std::size_t last = band_of_row_[static_cast<std::size_t>(y1 - (dy & y_sign))];
        const band_command::ThinLine line{
            static_cast<std::uint32_t>(x0) | static_cast<std::uint32_t>(stroke.algorithm) << 15 |
                static_cast<std::uint32_t>(y0) << 16,
            (static_cast<std::uint32_t>(dx) & 0xFFFFu) | static_cast<std::uint32_t>(dy) << 16,
            stroke.color.argb};
        if (first != last) [[unlikely]] {
            append_across(first, last, line); // W2: 9 % of the lines
            return;
        }
        append_line(first, line);
    }
    // A band's ThinLines: storage (its size the capacity) and the next free place.
    struct LineBin {
        band_command::ThinLine* next = nullptr;
        band_command::ThinLine* end = nullptr;
    };
    [[gnu::always_inline]] void append_line(std::size_t band, const band_command::ThinLine& line) {
        LineBin* bin = &bins_[band];
        if (bin->next == bin->end) [[unlikely]] {
            grow_bin(band); // or flush
        }
        *bin->next++ = line;
    }
    void grow_bin(std::size_t band);
    void append_across(std::size_t first, std::size_t last, const band_command::ThinLine& line);
    std::size_t lines_in(std::size_t band) const {
        return static_cast<std::size_t>(bins_[band].next - band_lines_[band].data());
    }
    // Whether the solid thin line from a to b lies wholly beyond one side of the clip box (as
    // half the lines do in one thread's rows of a frame drawn on two); then only the phase is
    // run on, without bounding the line (W2 on two threads: 1.2x slower with the bounds).
    bool skipped_beyond(Point a, Point b, int& phase) const;
    // From here on (the picture is drawn in bands) ThinLines are recorded.
    void start_thin_lines();
    void polyline_general(std::span<const Point> points, raster::PolylineClosure closure,
                          const raster::Stroke& stroke, int& phase);
    // Some of the ThinLines of the band of device rows y0 … y1, drawn in it (or further down).
    void draw_thin_lines(std::span<const band_command::ThinLine> lines, int y0, int y1);
    // Before a command joins a band's list: the band's lines recorded so far come first.
    void mark_lines(std::size_t band);

    // Records the command if its bounds meet the clip box; work: what its pixel count is like.
    void record(const BandCommand& command, const DeviceBounds& bounds, Work work);
    std::uint32_t keep_points(std::span<const Point> points);
    void flush();
    // The index in a band's list from which every entry is a command that may be painted
    // front to back (OpaqueFill in banded_sink.cpp), list.size() when the last may not;
    // lines_after: ThinLines recorded after the list's last entry (drawn last), which leave nothing
    // to paint so.
    static std::size_t opaque_fills_from(std::span<const std::uint32_t> list,
                                         std::span<const BandCommand> commands, bool lines_after);
    void probe_done();

    PixelView frame_;
    raster::DeviceBox clip_;
    clip::ClipRect clip_rect_;
    Color background_;
    BandedDraw how_;
    int first_row_ = 0; // the device rows cleared and drawn
    int last_row_ = -1;
    int band_count_ = 1;
    bool cleared_ = false;
    bool direct_ = false;
    raster::Canvas whole_;
    RasterSink direct_sink_;
    raster::Canvas nowhere_;        // an empty clip box: runs a pattern phase on without drawing
    raster::CoverageMask coverage_; // a band's pixels painted so far, front to back

    std::vector<BandCommand> commands_;
    std::vector<Point> points_;
    std::vector<char> chars_;
    // Per band, in order: command indices, and (with line_run set) "the band's ThinLines up
    // to this count"; the band's ThinLines after the last such entry are drawn after its list.
    std::vector<std::vector<std::uint32_t>> bands_;
    static constexpr std::uint32_t line_run = 1u << 31;
    std::vector<std::vector<band_command::ThinLine>> band_lines_;
    std::vector<std::uint32_t> lines_marked_; // per band: its ThinLines before its last entry
    // The band of each device row (0 … last_row_; those below first_row_ are not drawn).
    std::vector<std::uint16_t> band_of_row_;
    std::vector<LineBin> bins_;
    // ThinLines are recorded once the picture is drawn in bands (after the probe with
    // Banding::Auto) in a frame whose pixels fit their 16-bit fields.
    bool thin_lines_ = false;
    bool thin_lines_fit_ = false; // whether the frame and the clip box allow them
    double x_begin_ = 0.0;
    double x_end_ = 0.0;
    double y_begin_ = 0.0;
    double y_end_ = 0.0;
#if defined(__SSE2__)
    __m128d begin_ = _mm_setzero_pd(); // {x_begin_, y_begin_}
    __m128d end_ = _mm_setzero_pd();   // {x_end_, y_end_}
#endif
    std::size_t probed_ = 0;  // commands seen by the probe so far
    double probe_work_ = 0.0; // their estimated pixels
};

} // namespace df::pipeline
