// BoundsSink: the device-space box of every pixel a segment's walk may write (conservative:
// stroke widths, markers and text cells included; a flood or boundary fill may reach the
// whole clip box), clipped to the pixels that can be written.
#pragma once

#include "pipeline/device_space.hpp"
#include "pipeline/segment_walker.hpp"

#include <df/interpreter.hpp>

#include <limits>
#include <span>

namespace df::pipeline {

class BoundsSink {
public:
    explicit BoundsSink(const raster::DeviceBox& clip) : clip_(clip) {}

    void pick_id(std::int32_t) {}

    void polyline(std::span<const Point> points, raster::PolylineClosure,
                  const raster::Stroke& stroke, int&) {
        add_points(points, stroke.width / 2 + 1);
    }
    void area(std::span<const Point> points, const AreaStyle& style) {
        add_points(points, style.outline ? style.outline->width / 2 + 1 : 1);
    }
    void box(Point a, Point b, const raster::Paint&) {
        add(a, 1);
        add(b, 1);
    }
    void conic(const DeviceConic& c, ConicPart, const AreaStyle& style, const raster::Stroke& line,
               Filled) {
        const int width = std::max(line.width, style.outline ? style.outline->width : 1);
        const long long pad = width / 2 + 1;
        add_box(c.cx - c.rx - pad, c.cy - c.ry - pad, c.cx + c.rx + pad, c.cy + c.ry + pad);
    }
    void dot(Point p, Color) { add(p, 0); }
    void marker(Point p, MarkerType, Color) { add(p, 3); }
    void text(Point anchor, std::string_view chars, int scale, TextDirection direction, Color) {
        const long long x = pixel_of(anchor.x);
        const long long y = pixel_of(anchor.y);
        const long long cell = 8LL * scale;
        const long long n = static_cast<long long>(chars.size());
        if (direction == TextDirection::Horizontal) {
            add_box(x, y - cell + 1, x + cell * n - 1, y);
        } else {
            add_box(x, y - cell + 1, x + cell - 1, y + cell * (n - 1));
        }
    }
    void flood(Point, const raster::Paint&) { everything(); }
    void boundary(Point, Color, const raster::Paint&) { everything(); }

    DeviceBounds bounds() const {
        if (x0_ > x1_ || y0_ > y1_) {
            return DeviceBounds{}; // nothing drawn (the casts below would wrap)
        }
        DeviceBounds b{static_cast<int>(std::max<long long>(x0_, clip_.x0)),
                       static_cast<int>(std::max<long long>(y0_, clip_.y0)),
                       static_cast<int>(std::min<long long>(x1_, clip_.x1)),
                       static_cast<int>(std::min<long long>(y1_, clip_.y1))};
        if (b.empty()) {
            return DeviceBounds{};
        }
        return b;
    }

private:
    void add(Point p, int pad) {
        add_box(static_cast<long long>(pixel_of(p.x)) - pad,
                static_cast<long long>(pixel_of(p.y)) - pad,
                static_cast<long long>(pixel_of(p.x)) + pad,
                static_cast<long long>(pixel_of(p.y)) + pad);
    }
    // add(p, pad) for every point, by the extremes: pixel_of is monotone, and takes NaN to its
    // least value.
    void add_points(std::span<const Point> points, int pad) {
        if (points.empty()) {
            return;
        }
        constexpr double infinity = std::numeric_limits<double>::infinity();
        double x0 = infinity, y0 = infinity, x1 = -infinity, y1 = -infinity;
        bool nan = false;
        for (const Point& p : points) {
            x0 = p.x < x0 ? p.x : x0;
            x1 = p.x > x1 ? p.x : x1;
            y0 = p.y < y0 ? p.y : y0;
            y1 = p.y > y1 ? p.y : y1;
            nan |= (p.x != p.x) | (p.y != p.y); // no branches: the loop stays straight
        }
        if (nan) {
            // The NaN coordinates' pixel_of is the least value; recompute exactly, per axis.
            for (const Point& p : points) {
                add(p, pad);
            }
            return;
        }
        add_box(
            static_cast<long long>(pixel_of(x0)) - pad, static_cast<long long>(pixel_of(y0)) - pad,
            static_cast<long long>(pixel_of(x1)) + pad, static_cast<long long>(pixel_of(y1)) + pad);
    }
    void add_box(long long x0, long long y0, long long x1, long long y1) {
        x0_ = std::min(x0_, x0);
        y0_ = std::min(y0_, y0);
        x1_ = std::max(x1_, x1);
        y1_ = std::max(y1_, y1);
    }
    void everything() { add_box(clip_.x0, clip_.y0, clip_.x1, clip_.y1); }

    raster::DeviceBox clip_;
    long long x0_ = 1LL << 40;
    long long y0_ = 1LL << 40;
    long long x1_ = -(1LL << 40);
    long long y1_ = -(1LL << 40);
};

inline DeviceBounds bounds_of(const SegmentView& segment, const Transform2D& to_device,
                              const DeviceSpace& space, Color background) {
    BoundsSink sink(space.clip_pixels);
    thread_local WalkBuffers buffers; // so that bounding many segments allocates once
    SegmentWalker walker(segment, to_device, background, space.clip_rect, sink, buffers);
    walker.walk();
    return sink.bounds();
}

} // namespace df::pipeline
