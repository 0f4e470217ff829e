// pick() and segment_bounds(): geometric queries over the same walk the renderer uses. Pick
// tests the device point against each primitive's device geometry (distance to strokes within
// the aperture plus half the line width, inside filled areas, inside text cells); the top-most
// visible, detectable segment with a hit wins, and within it the last primitive hit (drawn on
// top). A point outside the clip region picks nothing: what is clipped away is not there.
#include "pipeline/bounds_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/segment_walker.hpp"

#include <df/interpreter.hpp>

#include <cmath>
#include <numbers>

namespace df {

namespace pipeline {
namespace {

double distance_to_segment(Point p, Point a, Point b) {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool inside_even_odd(Point p, std::span<const Point> polygon) {
    bool inside = false;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Point& a = polygon[i];
        const Point& b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
            inside = !inside;
        }
    }
    return inside;
}

class PickSink {
public:
    PickSink(Point point, double aperture) : point_(point), aperture_(aperture) {}

    void pick_id(std::int32_t id) { pick_id_ = id; }

    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int&) {
        if (near_edges(points, closure == raster::PolylineClosure::Closed, stroke.width)) {
            hit();
        }
    }
    void area(std::span<const Point> points, const AreaStyle& style) {
        if ((style.paint && points.size() >= 3 && inside_even_odd(point_, points)) ||
            near_edges(points, true, style.outline ? style.outline->width : 1)) {
            hit();
        }
    }
    void box(Point a, Point b, const raster::Paint&) {
        if (point_.x >= std::min(a.x, b.x) - aperture_ &&
            point_.x <= std::max(a.x, b.x) + aperture_ &&
            point_.y >= std::min(a.y, b.y) - aperture_ &&
            point_.y <= std::max(a.y, b.y) + aperture_) {
            hit();
        }
    }
    void conic(const DeviceConic& c, ConicPart part, const AreaStyle& style,
               const raster::Stroke& line, Filled filled) {
        const double dx = point_.x - (c.cx + 0.5);
        const double dy = point_.y - (c.cy + 0.5);
        const double rx = std::max(c.rx, 0);
        const double ry = std::max(c.ry, 0);
        // Distance to the ellipse, approximated through its normalised radius.
        const double rmin = std::max(1.0, std::min(rx, ry));
        const double f = std::hypot(dx / std::max(rx, 0.5), dy / std::max(ry, 0.5));
        const double distance = std::fabs(f - 1.0) * rmin;
        const double slack = aperture_ + line.width / 2.0 + 0.5;
        const bool on_outline = distance <= slack;
        const bool inside = f <= 1.0 && filled == Filled::Yes && style.paint;
        if (!on_outline && !inside) {
            return;
        }
        if (part != ConicPart::Whole) {
            double angle = std::atan2(dy * rx, dx * std::max(ry, 0.5)) * 180.0 / std::numbers::pi;
            if (c.circle) {
                angle = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
            }
            double from = std::fmod(angle - c.start, 360.0);
            if (from < 0) {
                from += 360.0;
            }
            if (from > c.end - c.start && f > 0.0) {
                return;
            }
        }
        hit();
    }
    void dot(Point p, Color) {
        if (std::hypot(point_.x - p.x, point_.y - p.y) <= aperture_ + 0.75) {
            hit();
        }
    }
    void marker(Point p, MarkerType, Color) {
        if (std::hypot(point_.x - p.x, point_.y - p.y) <= aperture_ + 3.5) {
            hit();
        }
    }
    void text(Point anchor, std::string_view chars, int scale, TextDirection direction, Color) {
        const double x = std::floor(anchor.x);
        const double y = std::floor(anchor.y) + 1;
        const double cell = 8.0 * scale;
        const double n = static_cast<double>(chars.size());
        const double w = direction == TextDirection::Horizontal ? cell * n : cell;
        const double h = direction == TextDirection::Horizontal ? cell : cell * n;
        const double bottom = direction == TextDirection::Horizontal ? y - cell : y - cell;
        if (point_.x >= x - aperture_ && point_.x <= x + w + aperture_ &&
            point_.y >= bottom - aperture_ && point_.y <= bottom + h + aperture_) {
            hit();
        }
    }
    void flood(Point, const raster::Paint&) {}
    void boundary(Point, Color, const raster::Paint&) {}

    std::optional<std::int32_t> result() const { return result_; }

private:
    bool near_edges(std::span<const Point> points, bool closed, int width) const {
        const double slack = aperture_ + width / 2.0 + 0.5;
        if (points.size() == 1) {
            return std::hypot(point_.x - points[0].x, point_.y - points[0].y) <= slack;
        }
        for (std::size_t i = 0; i + 1 < points.size(); ++i) {
            if (distance_to_segment(point_, points[i], points[i + 1]) <= slack) {
                return true;
            }
        }
        return closed && points.size() > 2 &&
               distance_to_segment(point_, points.back(), points.front()) <= slack;
    }
    void hit() { result_ = pick_id_; }

    Point point_;
    double aperture_;
    std::int32_t pick_id_ = 0;
    std::optional<std::int32_t> result_;
};

} // namespace
} // namespace pipeline

std::optional<PickResult> pick(const DisplayFile& file, const View& view, Point device,
                               double aperture) {
    const auto space = pipeline::device_space(view);
    if (!space || !std::isfinite(device.x) || !std::isfinite(device.y) || !(aperture >= 0.0)) {
        return std::nullopt;
    }
    const raster::DeviceBox& clip = space->clip_pixels;
    if (!clip.contains(pipeline::pixel_of(device.x), pipeline::pixel_of(device.y))) {
        return std::nullopt;
    }
    const auto order = pipeline::drawing_order(file);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const Segment& row = **it;
        if (row.attributes.detectability != Detectability::Detectable) {
            continue;
        }
        const Transform2D to_device = space->window_to_device * row.attributes.transform;
        const SegmentView segment = file.view(row);
        // Cheap rejection by the segment's device bounds first.
        const DeviceBounds bounds =
            pipeline::bounds_of(segment, to_device, *space, view.background);
        const double pad = aperture + 1.0;
        if (bounds.empty() || device.x < bounds.x0 - pad || device.x > bounds.x1 + 1 + pad ||
            device.y < bounds.y0 - pad || device.y > bounds.y1 + 1 + pad) {
            continue;
        }
        pipeline::PickSink sink(device, aperture);
        pipeline::SegmentWalker walker(segment, to_device, view.background, space->clip_rect, sink);
        walker.walk();
        if (const auto id = sink.result()) {
            return PickResult{row.name, *id};
        }
    }
    return std::nullopt;
}

DeviceBounds segment_bounds(const DisplayFile& file, const View& view, SegmentName name) {
    const auto space = pipeline::device_space(view);
    const auto row = file.segment(name);
    if (!space || !row || row->size == 0) {
        return DeviceBounds{};
    }
    const Transform2D to_device = space->window_to_device * row->attributes.transform;
    return pipeline::bounds_of(file.view(name), to_device, *space, view.background);
}

} // namespace df
