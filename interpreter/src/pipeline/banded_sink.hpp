// BandedSink: the Sink of a one-thread full frame that records the walk's device geometry and
// draws it band by band, so that each band's rows stay in the core's cache while they are
// cleared and drawn. Every primitive is recorded once (a closed set of plain command structs, as
// SkRecord does) with the frame rows it may touch (BoundsSink's conservative box) and appended
// to the list of each band it meets; a flush clears each band (the first time) and replays its
// list into a RasterSink whose canvas is clipped to the band. draw_segments gives the same
// pixels inside any clip box, so the banded picture is the whole one exactly. A flood or
// boundary fill reads the picture: it flushes, is drawn on the whole clip box, and recording
// goes on. With Banding::Auto a picture whose first primitives write few pixels each (short
// lines, small stars: walk-bound, not cache-bound) is drawn directly after that probe.
#pragma once

#include "pipeline/bounds_sink.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/raster_sink.hpp"
#include "pipeline/segment_walker.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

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
    BandedSink(const BandedSink&) = delete;
    BandedSink& operator=(const BandedSink&) = delete;

    void pick_id(std::int32_t) {}
    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int& phase);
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
    // the box, a conic outline w + h; lines, text and markers nothing, since they gain nothing
    // from the bands (W1 1.18x and W6 1.62x slower in bands of 64 rows, W2 3.7x: their rows
    // are scattered or few, and each band a line crosses clips it again).
    enum class Work : std::uint8_t { Line, Outline, Fill };

    // Records the command if its bounds meet the clip box; work: what its pixel count is like.
    void record(const BandCommand& command, const DeviceBounds& bounds, Work work);
    std::uint32_t keep_points(std::span<const Point> points);
    void flush();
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
    raster::Canvas nowhere_; // an empty clip box: runs a pattern phase on without drawing

    std::vector<BandCommand> commands_;
    std::vector<Point> points_;
    std::vector<char> chars_;
    std::vector<std::vector<std::uint32_t>> bands_; // command indices per band, in order
    std::size_t probed_ = 0;                        // commands seen by the probe so far
    double probe_work_ = 0.0;                       // their estimated pixels
};

} // namespace df::pipeline
