// BandedSink: recording a walk's device geometry per band and replaying it band by band.
#include "pipeline/banded_sink.hpp"

#include "pipeline/bounds_sink.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace df::pipeline {

namespace {

// Bounds on what one recording holds before it is drawn (so that a display file of millions of
// primitives does not record them all): about 16 MB of commands and 32 MB of points.
constexpr std::size_t max_commands = std::size_t{1} << 17;
constexpr std::size_t max_points = std::size_t{1} << 21;
constexpr std::size_t max_chars = std::size_t{1} << 22;
// A band's ThinLines: storage grown from 48 KB to 3 MB.
constexpr std::size_t initial_band_lines = std::size_t{1} << 12;
constexpr std::size_t max_band_lines = std::size_t{1} << 18;

// Replays one command into a band's RasterSink.
struct Player {
    RasterSink& sink;
    const Point* points;
    const char* chars;

    std::span<const Point> span_of(std::uint32_t first, std::uint32_t count) const {
        return {points + first, count};
    }
    void operator()(const band_command::Polyline& c) const {
        int phase = c.phase;
        sink.polyline(span_of(c.first, c.count), c.closure, c.stroke, phase);
    }
    void operator()(const band_command::Shape& c) const {
        sink.shape(span_of(c.first, c.count), c.closure, c.stroke);
    }
    void operator()(const band_command::ClippedFill& c) const {
        sink.fill_clipped(span_of(c.first, c.count), c.paint);
    }
    void operator()(const band_command::Box& c) const { sink.box(c.a, c.b, c.paint); }
    void operator()(const band_command::Conic& c) const {
        sink.conic(c.conic, c.part, c.style, c.line, c.filled);
    }
    void operator()(const band_command::Dot& c) const { sink.dot(c.at, c.color); }
    void operator()(const band_command::Marker& c) const { sink.marker(c.at, c.type, c.color); }
    void operator()(const band_command::Text& c) const {
        sink.text(c.anchor, std::string_view(chars + c.first, c.count), c.scale, c.direction,
                  c.color);
    }
};

bool opaque(const raster::Paint& paint) {
    return paint.color.opaque() && (!paint.patterned || paint.background.opaque());
}

// Whether a command paints only opaque spans through Canvas::span, each of its pixels once:
// RasterSink's box, its polygon interior (the scan line's runs are disjoint) and its whole
// filled conic (whose outline of width 1 is part of the same rows). Painted front to back
// through a coverage mask such a command gives the pixels it gives drawn in order.
struct OpaqueFill {
    bool operator()(const band_command::Box& c) const { return opaque(c.paint); }
    bool operator()(const band_command::ClippedFill& c) const { return opaque(c.paint); }
    bool operator()(const band_command::Conic& c) const {
        const AreaStyle& style = c.style;
        return c.part == ConicPart::Whole && c.filled == Filled::Yes && style.paint &&
               opaque(*style.paint) &&
               (!style.outline || (style.outline->width == 1 && style.outline->color.opaque()));
    }
    template <class Other>
    bool operator()(const Other&) const {
        return false;
    }
};

// About how many pixels and rows of the box `area` a command that OpaqueFill accepts paints:
// its box's there, the pixels times the share of its box a disc fills (pi/4) or a polygon (1/2,
// as the probe has it).
struct FillEstimate {
    const Point* points;
    raster::DeviceBox area;

    struct Cover {
        double pixels = 0.0;
        double rows = 0.0;
    };
    Cover in_area(double share, double x0, double y0, double x1, double y1) const {
        const double w = std::min<double>(x1, area.x1 + 1.0) - std::max<double>(x0, area.x0);
        const double h = std::min<double>(y1, area.y1 + 1.0) - std::max<double>(y0, area.y0);
        return w > 0.0 && h > 0.0 ? Cover{share * w * h, h} : Cover{};
    }
    Cover operator()(const band_command::Box& c) const {
        return in_area(1.0, std::min(c.a.x, c.b.x), std::min(c.a.y, c.b.y), std::max(c.a.x, c.b.x),
                       std::max(c.a.y, c.b.y));
    }
    Cover operator()(const band_command::ClippedFill& c) const {
        double x0 = points[c.first].x;
        double x1 = x0;
        double y0 = points[c.first].y;
        double y1 = y0;
        for (std::uint32_t i = c.first + 1; i < c.first + c.count; ++i) {
            x0 = std::min(x0, points[i].x);
            x1 = std::max(x1, points[i].x);
            y0 = std::min(y0, points[i].y);
            y1 = std::max(y1, points[i].y);
        }
        return in_area(0.5, x0, y0, x1, y1);
    }
    Cover operator()(const band_command::Conic& c) const {
        const double rx = c.conic.rx;
        const double ry = c.conic.circle ? c.conic.rx : c.conic.ry;
        return in_area(0.785, c.conic.cx - rx, c.conic.cy - ry, c.conic.cx + rx + 1.0,
                       c.conic.cy + ry + 1.0);
    }
    template <class Other>
    Cover operator()(const Other&) const {
        return {};
    }
};

// What a BandedSink leaves to the next picture on its thread, so that the next does not
// allocate, zero and copy its storage again and fault its pages in anew:
// - the bands' ThinLine vectors, one by one (up to 8 MB): 27 instructions a W2 line;
// - the recording (commands, points, characters, the bands' lists; up to 16 MB). Freed at each
//   picture's end, it was the top of glibc's heap, given back to the kernel and faulted in again
//   by the next picture: ~800 pages a frame of W3, W4o or W4f, each fault slow in a virtual
//   machine (W4o in bands as a process's first picture 1,450-1,535 ns a circle against 443-524
//   after another picture had grown the heap, on a Zen 5 VM).
constexpr std::size_t max_spare_line_bytes = std::size_t{8} << 20;
constexpr std::size_t max_spare_recording_bytes = std::size_t{16} << 20;
struct Spare {
    std::vector<std::vector<band_command::ThinLine>> lines;

    std::vector<BandCommand> commands;
    std::vector<Point> points;
    std::vector<char> chars;
    std::vector<std::vector<std::uint32_t>> bands;
};
thread_local Spare spare;

std::size_t recording_bytes(const std::vector<BandCommand>& commands,
                            const std::vector<Point>& points, const std::vector<char>& chars,
                            const std::vector<std::vector<std::uint32_t>>& bands) {
    std::size_t total = commands.capacity() * sizeof(BandCommand) +
                        points.capacity() * sizeof(Point) + chars.capacity();
    for (const std::vector<std::uint32_t>& list : bands) {
        total += list.capacity() * sizeof(std::uint32_t);
    }
    return total;
}

// Device rows y0 … y1 of the frame (none when y1 < y0) filled with v: memory rows
// height - 1 - y1 … height - 1 - y0, one fill_block.
void fill_device_rows(const PixelView& frame, int y0, int y1, std::uint32_t v) {
    if (y1 < y0) {
        return;
    }
    raster::fill_block(frame.row(frame.height - 1 - y1), frame.stride, y1 - y0 + 1, frame.width, v);
}

// floor(v) for |v| < 2^40.
std::int64_t floor_to_int(double v) {
    const auto truncated = static_cast<std::int64_t>(v);
    return static_cast<double>(truncated) > v ? truncated - 1 : truncated;
}

} // namespace

BandedSink::BandedSink(PixelView frame, const raster::DeviceBox& clip,
                       const clip::ClipRect& clip_rect, Color background, const BandedDraw& how)
    : frame_(frame), clip_(clip), clip_rect_(clip_rect), background_(background), how_(how),
      whole_(frame, clip), direct_sink_(whole_, clip_rect, LinePath::Fast),
      nowhere_(frame, raster::DeviceBox{0, 0, -1, -1}) {
    how_.band_rows = std::max(1, how_.band_rows);
    first_row_ = std::max(0, how_.first_row);
    last_row_ = how_.last_row < 0 ? frame.height - 1 : std::min(how_.last_row, frame.height - 1);
    band_count_ = last_row_ < first_row_ ? 0 : (last_row_ - first_row_) / how_.band_rows + 1;
    // Each list is empty when put back (flush clears it), every vector here when taken.
    commands_ = std::exchange(spare.commands, {});
    points_ = std::exchange(spare.points, {});
    chars_ = std::exchange(spare.chars, {});
    bands_ = std::exchange(spare.bands, {});
    bands_.resize(static_cast<std::size_t>(band_count_));
    if (how_.banding == Banding::Auto && band_count_ <= 1) {
        flush(); // the clear: one band is the whole frame
        direct_ = true;
        return;
    }
    // ThinLine's fields (x in 15 bits, y and the offsets in 16) hold any pixel and offset of a
    // frame of at most 2^15 pixels a side (frames are at most 16384); the clip box is kept inside
    // the rows drawn.
    const raster::DeviceBox lines_box =
        intersect(clip_, raster::DeviceBox{0, first_row_, frame_.width - 1, last_row_});
    if (frame_.width <= 32768 && frame_.height <= 32768 && !lines_box.empty()) {
        x_begin_ = lines_box.x0;
        x_end_ = lines_box.x1 + 1.0;
        y_begin_ = lines_box.y0;
        y_end_ = lines_box.y1 + 1.0;
#if defined(__SSE2__)
        begin_ = _mm_set_pd(y_begin_, x_begin_);
        end_ = _mm_set_pd(y_end_, x_end_);
#endif
        thin_lines_fit_ = true;
        if (how_.banding == Banding::Always || how_.probe == 0) {
            start_thin_lines();
        }
    }
}

void BandedSink::start_thin_lines() {
    const auto bands = static_cast<std::size_t>(band_count_);
    band_of_row_.resize(static_cast<std::size_t>(last_row_ + 1));
    for (int y = first_row_; y <= last_row_; ++y) {
        band_of_row_[static_cast<std::size_t>(y)] =
            static_cast<std::uint16_t>((y - first_row_) / how_.band_rows);
    }
    band_lines_.resize(bands);
    for (std::vector<band_command::ThinLine>& lines : band_lines_) {
        if (spare.lines.empty()) {
            break;
        }
        lines = std::move(spare.lines.back());
        spare.lines.pop_back();
    }
    bins_.resize(bands);
    for (std::size_t b = 0; b < bands; ++b) {
        std::vector<band_command::ThinLine>& lines = band_lines_[b];
        bins_[b] = LineBin{lines.data(), lines.data() + lines.size()};
    }
    lines_marked_.resize(bands);
    thin_lines_ = true;
}

BandedSink::~BandedSink() {
    for (std::vector<std::uint32_t>& list : bands_) {
        list.clear(); // a picture given up before its flush (an exception) leaves entries
    }
    commands_.clear();
    points_.clear();
    chars_.clear();
    // A sink inside another's picture has put its recording back first: the larger stays.
    const std::size_t bytes = recording_bytes(commands_, points_, chars_, bands_);
    if (bytes <= max_spare_recording_bytes &&
        bytes > recording_bytes(spare.commands, spare.points, spare.chars, spare.bands)) {
        spare.commands = std::move(commands_);
        spare.points = std::move(points_);
        spare.chars = std::move(chars_);
        spare.bands = std::move(bands_);
    }
    std::size_t line_bytes = 0;
    for (const std::vector<band_command::ThinLine>& lines : spare.lines) {
        line_bytes += lines.size() * sizeof(band_command::ThinLine);
    }
    for (std::vector<band_command::ThinLine>& lines : band_lines_) {
        line_bytes += lines.size() * sizeof(band_command::ThinLine);
        if (!lines.empty() && line_bytes <= max_spare_line_bytes) {
            spare.lines.push_back(std::move(lines));
        }
    }
}

void BandedSink::mark_lines(std::size_t band) {
    const auto recorded = static_cast<std::uint32_t>(lines_in(band));
    if (recorded != lines_marked_[band]) {
        bands_[band].push_back(line_run | recorded);
        lines_marked_[band] = recorded;
    }
}

void BandedSink::grow_bin(std::size_t band) {
    std::vector<band_command::ThinLine>& lines = band_lines_[band];
    const std::size_t count = lines_in(band);
    if (count >= max_band_lines) {
        flush();
        return;
    }
    lines.resize(std::max(initial_band_lines, 2 * count));
    bins_[band] = LineBin{lines.data() + count, lines.data() + lines.size()};
}

bool BandedSink::skipped_beyond(Point a, Point b, int& phase) const {
    const bool beyond = (a.y < y_begin_ && b.y < y_begin_) || (a.y >= y_end_ && b.y >= y_end_) ||
                        (a.x < x_begin_ && b.x < x_begin_) || (a.x >= x_end_ && b.x >= x_end_);
    if (!beyond || !raster::inside_exact_range(a) || !raster::inside_exact_range(b)) {
        return false;
    }
    const std::int64_t dx = floor_to_int(b.x) - floor_to_int(a.x);
    const std::int64_t dy = floor_to_int(b.y) - floor_to_int(a.y);
    const std::int64_t steps = std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
    phase = static_cast<int>(((phase & 15) + steps + 1) & 15);
    return true;
}

void BandedSink::append_across(std::size_t first, std::size_t last,
                               const band_command::ThinLine& line) {
    for (std::size_t band = first; band <= last; ++band) {
        append_line(band, line);
    }
}

void BandedSink::draw_thin_lines(std::span<const band_command::ThinLine> lines, int y0, int y1) {
    using band_command::ThinLine;
    std::uint32_t* const bottom = frame_.row(frame_.height - 1); // device row 0
    const std::ptrdiff_t stride = frame_.stride;
    // In locals: the pixel stores (std::uint32_t) may alias int members, which would be
    // loaded again after every line.
    const int lowest = y0 - how_.band_rows;
    const raster::WideBox rows{clip_.x0, y0, clip_.x1, y1};
    for (const ThinLine& line : lines) {
        const std::uint32_t argb = line.argb;
        const LineAlgorithm algorithm = line.algorithm();
        const int x = line.x();
        const int y = line.y();
        const int dy = line.dy();
        const int end_y = y + dy;
        const int down = dy & (dy >> 31); // dy when negative (masks, as in record_thin_line)
        const int low = y + down;
        const int high = end_y - down;
        // A line that goes on into the band below is drawn whole: that band is drawn after
        // this one, and draws this line again in its order, so what it wrote there is
        // overwritten as it should be (by the clear, by the line itself or by what follows).
        // One that reaches further is clipped like the others: drawn whole it would be drawn
        // again in every band it crosses, twice its pixels in all.
        if ((high <= y1) & (low >= lowest)) {
            raster::opaque_walk_memory(bottom - y * stride + x, stride, line.dx(), dy, algorithm,
                                       argb);
            continue;
        }
        // Into the bands above, which are drawn, or across more than the band below: the
        // steps of the line's walk inside this band's rows (its columns are inside the clip box).
        const raster::LineWalk walk = raster::line_walk(x, y, x + line.dx(), end_y, algorithm);
        const raster::StepRange range = raster::steps_inside(walk, rows);
        raster::walk_line(walk, range, [&](std::int64_t px, std::int64_t py, std::int64_t) {
            bottom[px - py * stride] = argb;
        });
    }
}

std::uint32_t BandedSink::keep_points(std::span<const Point> points) {
    const auto first = static_cast<std::uint32_t>(points_.size());
    points_.insert(points_.end(), points.begin(), points.end());
    return first;
}

void BandedSink::record(const BandCommand& command, const DeviceBounds& bounds, Work work) {
    if (direct_) {
        // The second command of an area (its outline) after the probe ended on its first.
        std::visit(Player{direct_sink_, points_.data(), chars_.data()}, command);
        points_.clear();
        chars_.clear();
        return;
    }
    const auto index = static_cast<std::uint32_t>(commands_.size());
    commands_.push_back(command);
    // bounds lie inside clip_, itself inside the rows drawn: band offsets are non-negative.
    const int first = (bounds.y0 - first_row_) / how_.band_rows;
    const int last = std::min((bounds.y1 - first_row_) / how_.band_rows, band_count_ - 1);
    for (int b = first; b <= last; ++b) {
        if (thin_lines_) {
            mark_lines(static_cast<std::size_t>(b));
        }
        bands_[static_cast<std::size_t>(b)].push_back(index);
    }
    if (how_.banding == Banding::Auto && probed_ < how_.probe) {
        const double w = bounds.x1 - bounds.x0 + 1.0;
        const double h = bounds.y1 - bounds.y0 + 1.0;
        probe_work_ += work == Work::Fill        ? w * h * 0.5
                       : work == Work::ShortLine ? how_.work_threshold
                                                 : 0.0;
        if (++probed_ == how_.probe) {
            probe_done();
            return;
        }
    }
    if (commands_.size() >= max_commands || points_.size() >= max_points ||
        chars_.size() >= max_chars) {
        flush();
    }
}

void BandedSink::probe_done() {
    if (probe_work_ < how_.work_threshold * static_cast<double>(probed_)) {
        // What is recorded is drawn on the whole clip box, in order, after the clear: as the
        // direct path would have drawn it, without clipping the lines to each band (W6: 1.3 %
        // of the frame's instructions when the probe's stars were replayed by bands).
        if (!cleared_) {
            fill_device_rows(frame_, first_row_, last_row_, background_.argb);
            cleared_ = true;
        }
        const Player player{direct_sink_, points_.data(), chars_.data()};
        for (const BandCommand& command : commands_) {
            std::visit(player, command);
        }
        for (std::vector<std::uint32_t>& list : bands_) {
            list.clear();
        }
        commands_.clear();
        points_.clear();
        chars_.clear();
        direct_ = true;
    } else if (thin_lines_fit_) {
        start_thin_lines();
    }
}

std::size_t BandedSink::opaque_fills_from(std::span<const std::uint32_t> list,
                                          std::span<const BandCommand> commands, bool lines_after) {
    std::size_t from = list.size();
    if (lines_after) {
        return from;
    }
    while (from > 0 && (list[from - 1] & line_run) == 0 &&
           std::visit(OpaqueFill{}, commands[list[from - 1]])) {
        --from;
    }
    return from;
}

void BandedSink::flush() {
    const int rows = how_.band_rows;
    // From the top band down and each band's rows from its top, so that the clear runs
    // forwards through memory as a whole-frame clear does (device row 0 is the bottom row).
    for (int b = band_count_ - 1; b >= 0; --b) {
        const int y0 = first_row_ + b * rows;
        const int y1 = std::min(last_row_, y0 + rows - 1);
        std::vector<std::uint32_t>& list = bands_[static_cast<std::size_t>(b)];
        const std::size_t recorded = thin_lines_ ? lines_in(static_cast<std::size_t>(b)) : 0;
        const raster::DeviceBox band =
            intersect(clip_, raster::DeviceBox{0, y0, frame_.width - 1, y1});
        // The list's entries [0, behind) are drawn in order, then [behind, end) front to back
        // when the stores that saves outweigh the mask's cost per span (see BandedDraw).
        std::size_t behind = list.size();
        if (how_.front_to_back_from < std::numeric_limits<double>::infinity() && !band.empty()) {
            const std::size_t from = opaque_fills_from(
                list, commands_,
                thin_lines_ && recorded > lines_marked_[static_cast<std::size_t>(b)]);
            const FillEstimate estimate{points_.data(), band};
            FillEstimate::Cover cover;
            for (std::size_t i = from; i < list.size(); ++i) {
                const FillEstimate::Cover c = std::visit(estimate, commands_[list[i]]);
                cover.pixels += c.pixels;
                cover.rows += c.rows;
            }
            const double area =
                (band.x1 - band.x0 + 1.0) * static_cast<double>(band.y1 - band.y0 + 1);
            // times covered x pixels per span >= front_to_back_from
            if (from < list.size() &&
                cover.pixels * cover.pixels >= how_.front_to_back_from * area * cover.rows) {
                behind = from;
            }
        }
        // When all the band holds is such fills, the clear comes last, behind them all.
        const bool clear_behind = !cleared_ && behind == 0 && !list.empty();
        if (!cleared_ && !clear_behind) {
            fill_device_rows(frame_, y0, y1, background_.argb);
        }
        if (list.empty() && recorded == 0) {
            continue;
        }
        raster::Canvas canvas(frame_, band);
        RasterSink sink(canvas, clip_rect_, LinePath::Fast);
        const Player player{sink, points_.data(), chars_.data()};
        band_command::ThinLine* const lines =
            thin_lines_ ? band_lines_[static_cast<std::size_t>(b)].data() : nullptr;
        std::size_t lines_drawn = 0;
        for (std::size_t i = 0; i < behind; ++i) {
            const std::uint32_t entry = list[i];
            if (entry & line_run) {
                const std::size_t to = entry & ~line_run;
                draw_thin_lines({lines + lines_drawn, to - lines_drawn}, y0, y1);
                lines_drawn = to;
            } else {
                std::visit(player, commands_[entry]);
            }
        }
        if (behind < list.size()) {
            coverage_.reset(frame_.width, y0, y1);
            canvas.paint_behind(&coverage_);
            for (std::size_t i = list.size(); i-- > behind;) {
                std::visit(player, commands_[list[i]]);
            }
            canvas.paint_behind(nullptr);
            if (clear_behind && frame_.width > 0) {
                const std::uint32_t argb = background_.argb;
                for (int y = y1; y >= y0; --y) {
                    raster::fill_behind(coverage_, frame_.row(frame_.height - 1 - y), y, 0,
                                        frame_.width - 1, argb);
                }
            }
        }
        list.clear();
        if (thin_lines_) {
            draw_thin_lines({lines + lines_drawn, recorded - lines_drawn}, y0, y1);
            bins_[static_cast<std::size_t>(b)].next = lines;
            lines_marked_[static_cast<std::size_t>(b)] = 0;
        }
    }
    cleared_ = true;
    commands_.clear();
    points_.clear();
    chars_.clear();
}

void BandedSink::finish() {
    if (!direct_) {
        flush();
    }
}

void BandedSink::polyline_general(std::span<const Point> points, raster::PolylineClosure closure,
                                  const raster::Stroke& stroke, int& phase) {
    if (direct_) {
        direct_sink_.polyline(points, closure, stroke, phase);
        return;
    }
    const int phase_in = phase;
    Work work = Work::Line;
    // The walk carries the phase on to the next line: stroke_line's rule for one solid thin
    // segment between exact end points, else the rasterizer itself on an empty clip box (the
    // phase does not depend on the clip box).
    if (points.size() == 2 && closure == raster::PolylineClosure::Open && stroke.mask == 0xFFFF &&
        stroke.width <= 1 && raster::inside_exact_range(points[0]) &&
        raster::inside_exact_range(points[1])) {
        const std::int64_t dx = floor_to_int(points[1].x) - floor_to_int(points[0].x);
        const std::int64_t dy = floor_to_int(points[1].y) - floor_to_int(points[0].y);
        const std::int64_t steps = std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
        phase = static_cast<int>(((phase & 15) + steps + 1) & 15);
        if (stroke.color.opaque() && steps <= short_line_steps && thin_lines_fit_ &&
            inside(points[0], points[1])) {
            work = Work::ShortLine;
        }
    } else {
        raster::stroke_polyline(nowhere_, points, closure, stroke, phase);
    }
    const DeviceBounds b = bounded([&](BoundsSink& sink) {
        int unused = 0;
        sink.polyline(points, closure, stroke, unused);
    });
    if (b.empty()) {
        return;
    }
    const std::uint32_t first = keep_points(points);
    record(band_command::Polyline{first, static_cast<std::uint32_t>(points.size()), closure, stroke,
                                  phase_in},
           b, work);
}

void BandedSink::shape(std::span<const Point> points, raster::PolylineClosure closure,
                       const raster::Stroke& stroke) {
    if (direct_) {
        direct_sink_.shape(points, closure, stroke);
        return;
    }
    const DeviceBounds b = bounded([&](BoundsSink& sink) {
        int unused = 0;
        sink.polyline(points, closure, stroke, unused);
    });
    if (b.empty()) {
        return;
    }
    const std::uint32_t first = keep_points(points);
    record(band_command::Shape{first, static_cast<std::uint32_t>(points.size()), closure, stroke},
           b, Work::Line);
}

void BandedSink::area(std::span<const Point> points, const AreaStyle& style) {
    if (direct_) {
        direct_sink_.area(points, style);
        return;
    }
    // RasterSink::area's steps on the whole clip box, the clipping done once for all bands.
    if (direct_sink_.area_misses(points, style)) {
        return;
    }
    if (style.paint) {
        const std::span<const Point> clipped = direct_sink_.clip_area(points);
        if (clipped.size() >= 3) {
            const DeviceBounds b = bounded([&](BoundsSink& sink) {
                sink.area(clipped, AreaStyle{style.paint, std::nullopt});
            });
            if (!b.empty()) {
                const std::uint32_t first = keep_points(clipped);
                record(band_command::ClippedFill{first, static_cast<std::uint32_t>(clipped.size()),
                                                 *style.paint},
                       b, Work::Fill);
            }
        }
    }
    if (style.outline) {
        const DeviceBounds b = bounded([&](BoundsSink& sink) {
            int unused = 0;
            sink.polyline(points, raster::PolylineClosure::Closed, *style.outline, unused);
        });
        if (!b.empty()) {
            const std::uint32_t first = keep_points(points);
            record(band_command::Polyline{first, static_cast<std::uint32_t>(points.size()),
                                          raster::PolylineClosure::Closed, *style.outline, 0},
                   b, Work::Line);
        }
    }
}

void BandedSink::box(Point a, Point b, const raster::Paint& paint) {
    if (direct_) {
        direct_sink_.box(a, b, paint);
        return;
    }
    const DeviceBounds box = bounded([&](BoundsSink& sink) { sink.box(a, b, paint); });
    if (box.empty()) {
        return;
    }
    record(band_command::Box{a, b, paint}, box, Work::Fill);
}

void BandedSink::conic(const DeviceConic& c, ConicPart part, const AreaStyle& style,
                       const raster::Stroke& line, Filled filled) {
    if (direct_) {
        direct_sink_.conic(c, part, style, line, filled);
        return;
    }
    const DeviceBounds b =
        bounded([&](BoundsSink& sink) { sink.conic(c, part, style, line, filled); });
    if (b.empty()) {
        return;
    }
    record(band_command::Conic{c, part, filled, style, line}, b,
           filled == Filled::Yes && style.paint ? Work::Fill : Work::Line);
}

void BandedSink::dot(Point p, Color color) {
    if (direct_) {
        direct_sink_.dot(p, color);
        return;
    }
    const DeviceBounds b = bounded([&](BoundsSink& sink) { sink.dot(p, color); });
    if (b.empty()) {
        return;
    }
    record(band_command::Dot{p, color}, b, Work::Line);
}

void BandedSink::marker(Point p, MarkerType type, Color color) {
    if (direct_) {
        direct_sink_.marker(p, type, color);
        return;
    }
    const DeviceBounds b = bounded([&](BoundsSink& sink) { sink.marker(p, type, color); });
    if (b.empty()) {
        return;
    }
    record(band_command::Marker{p, type, color}, b, Work::Line);
}

void BandedSink::text(Point anchor, std::string_view chars, int scale, TextDirection direction,
                      Color color) {
    if (direct_) {
        direct_sink_.text(anchor, chars, scale, direction, color);
        return;
    }
    const DeviceBounds b =
        bounded([&](BoundsSink& sink) { sink.text(anchor, chars, scale, direction, color); });
    if (b.empty()) {
        return;
    }
    const auto first = static_cast<std::uint32_t>(chars_.size());
    chars_.insert(chars_.end(), chars.begin(), chars.end());
    record(band_command::Text{anchor, first, static_cast<std::uint32_t>(chars.size()), scale,
                              direction, color},
           b, Work::Line);
}

void BandedSink::flood(Point seed, const raster::Paint& paint) {
    if (!direct_) {
        flush();
    }
    direct_sink_.flood(seed, paint);
}

void BandedSink::boundary(Point seed, Color border, const raster::Paint& paint) {
    if (!direct_) {
        flush();
    }
    direct_sink_.boundary(seed, border, paint);
}

} // namespace df::pipeline
