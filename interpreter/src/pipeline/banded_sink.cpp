// BandedSink: recording a walk's device geometry per band and replaying it band by band.
#include "pipeline/banded_sink.hpp"

#include "pipeline/bounds_sink.hpp"

#include <algorithm>
#include <cmath>

namespace df::pipeline {

namespace {

// Bounds on what one recording holds before it is drawn (so that a display file of millions of
// primitives does not record them all): about 16 MB of commands and 32 MB of points.
constexpr std::size_t max_commands = std::size_t{1} << 17;
constexpr std::size_t max_points = std::size_t{1} << 21;
constexpr std::size_t max_chars = std::size_t{1} << 22;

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

bool exact(Point p) {
    return std::fabs(p.x) < raster::exact_coordinate_limit &&
           std::fabs(p.y) < raster::exact_coordinate_limit; // false for NaN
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
    bands_.resize(static_cast<std::size_t>(band_count_));
    if (how_.banding == Banding::Auto && band_count_ <= 1) {
        flush(); // the clear: one band is the whole frame
        direct_ = true;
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
        bands_[static_cast<std::size_t>(b)].push_back(index);
    }
    if (how_.banding == Banding::Auto && probed_ < how_.probe) {
        const double w = bounds.x1 - bounds.x0 + 1.0;
        const double h = bounds.y1 - bounds.y0 + 1.0;
        probe_work_ += work == Work::Fill ? w * h * 0.5 : work == Work::Outline ? w + h : 0.0;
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
            for (int r = frame_.height - 1 - last_row_; r <= frame_.height - 1 - first_row_; ++r) {
                raster::fill_pixels(frame_.row(r), frame_.width, background_.argb);
            }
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
    }
}

void BandedSink::flush() {
    const int rows = how_.band_rows;
    // From the top band down and each band's rows from its top, so that the clear runs
    // forwards through memory as a whole-frame clear does (device row 0 is the bottom row).
    for (int b = band_count_ - 1; b >= 0; --b) {
        const int y0 = first_row_ + b * rows;
        const int y1 = std::min(last_row_, y0 + rows - 1);
        if (!cleared_) {
            for (int r = frame_.height - 1 - y1; r <= frame_.height - 1 - y0; ++r) {
                raster::fill_pixels(frame_.row(r), frame_.width, background_.argb);
            }
        }
        std::vector<std::uint32_t>& list = bands_[static_cast<std::size_t>(b)];
        if (list.empty()) {
            continue;
        }
        raster::Canvas canvas(frame_,
                              intersect(clip_, raster::DeviceBox{0, y0, frame_.width - 1, y1}));
        RasterSink sink(canvas, clip_rect_, LinePath::Fast);
        const Player player{sink, points_.data(), chars_.data()};
        for (const std::uint32_t index : list) {
            std::visit(player, commands_[index]);
        }
        list.clear();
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

void BandedSink::polyline(std::span<const Point> points, raster::PolylineClosure closure,
                          const raster::Stroke& stroke, int& phase) {
    if (direct_) {
        direct_sink_.polyline(points, closure, stroke, phase);
        return;
    }
    const int phase_in = phase;
    // The walk carries the phase on to the next line: stroke_line's rule for one solid thin
    // segment between exact end points, else the rasterizer itself on an empty clip box (the
    // phase does not depend on the clip box).
    if (points.size() == 2 && closure == raster::PolylineClosure::Open && stroke.mask == 0xFFFF &&
        stroke.width <= 1 && exact(points[0]) && exact(points[1])) {
        const std::int64_t dx = floor_to_int(points[1].x) - floor_to_int(points[0].x);
        const std::int64_t dy = floor_to_int(points[1].y) - floor_to_int(points[0].y);
        const std::int64_t steps = std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
        phase = static_cast<int>(((phase & 15) + steps + 1) & 15);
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
           b, Work::Line);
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
           filled == Filled::Yes && style.paint ? Work::Fill : Work::Outline);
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
