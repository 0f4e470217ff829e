// Conservative device bounds from a segment's world-space content box (see content_bounds.hpp).
// Every device point of a walk is the composed affine map of a world point inside the box (or,
// for curves and flattened conics, a convex combination of such points), so it lies in the
// box of the four mapped corners up to rounding; the pixels of a primitive lie within its
// points' pixels widened by the pads BoundsSink uses.
#include "pipeline/content_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <variant>

namespace df::pipeline {

namespace {

class ContentScan {
public:
    explicit ContentScan(const SegmentView& segment) : segment_(segment) {}

    ContentBox result() const { return box_; }

    void operator()(const op::SetLineWidth& o) {
        width_pad_ = std::max(width_pad_, static_cast<long long>(o.width) / 2 + 1);
    }
    void operator()(const op::SetTextSize& o) { text_scale_ = o.scale; }
    void operator()(const op::Move& o) { pen_ = o.to; }
    void operator()(const op::Line& o) {
        add(pen_, width_pad_);
        add(o.to, width_pad_);
        pen_ = o.to;
    }
    void operator()(const op::Dot& o) { add(o.at, 0); }
    void operator()(const op::Polyline& o) { add_points(segment_[o.points], width_pad_); }
    void operator()(const op::Polygon& o) { add_points(segment_[o.points], width_pad_); }
    void operator()(const op::Rect& o) { add_points(segment_[o.corners], width_pad_); }
    void operator()(const op::Bar& o) { add_points(segment_[o.corners], 1); }
    void operator()(const op::Circle& o) { add_conic(o.center.x, o.center.y, o.radius, o.radius); }
    void operator()(const op::FillCircle& o) {
        add_conic(o.center.x, o.center.y, o.radius, o.radius);
    }
    void operator()(const op::Ellipse& o) { add_conic_params(segment_[o.params], 3); }
    void operator()(const op::FillEllipse& o) { add_conic_params(segment_[o.params], 3); }
    void operator()(const op::Arc& o) { add_conic_params(segment_[o.params], 2); }
    void operator()(const op::EllipticalArc& o) { add_conic_params(segment_[o.params], 3); }
    void operator()(const op::PieSlice& o) { add_conic_params(segment_[o.params], 2); }
    void operator()(const op::Sector& o) { add_conic_params(segment_[o.params], 3); }
    void operator()(const op::Bezier& o) { add_points(segment_[o.points], width_pad_); }
    void operator()(const op::BSpline& o) { add_points(segment_[o.points], width_pad_); }
    void operator()(const op::Hermite& o) {
        // The curve lies in the hull of p0, p0 + t0/3, p1 - t1/3, p1.
        const auto v = segment_[o.params];
        add({v[0], v[1]}, width_pad_);
        add({v[2], v[3]}, width_pad_);
        add({v[0] + v[4] / 3, v[1] + v[5] / 3}, width_pad_);
        add({v[2] - v[6] / 3, v[3] - v[7] / 3}, width_pad_);
    }
    void operator()(const op::Text& o) {
        // The cells run right or up from the anchor's pixel, and one cell down.
        const long long cell = 8LL * text_scale_;
        const long long n = std::max<long long>(1, static_cast<long long>(o.chars.count));
        add(o.at, cell * n);
    }
    void operator()(const op::Mark& o) { add(o.at, 3); }
    void operator()(const op::FloodFill&) { box_.raster_operation = true; }
    void operator()(const op::BoundaryFill&) { box_.raster_operation = true; }
    // The other attributes change nothing of where pixels go.
    template <class Other>
    void operator()(const Other&) {}

private:
    void add(Point p, long long pad) {
        box_.x0 = std::min(box_.x0, p.x);
        box_.y0 = std::min(box_.y0, p.y);
        box_.x1 = std::max(box_.x1, p.x);
        box_.y1 = std::max(box_.y1, p.y);
        box_.pad = std::max(box_.pad, pad);
    }
    void add_points(std::span<const double> values, long long pad) {
        for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
            add({values[i], values[i + 1]}, pad);
        }
    }
    void add_conic(double cx, double cy, double rx, double ry) {
        rx = std::fabs(rx);
        ry = std::fabs(ry);
        add({cx - rx, cy - ry}, width_pad_);
        add({cx + rx, cy + ry}, width_pad_);
    }
    // values: cx cy r … (radii = 2: one radius) or cx cy rx ry … (radii = 3).
    void add_conic_params(std::span<const double> v, int radii) {
        add_conic(v[0], v[1], v[2], radii == 2 ? v[2] : v[3]);
    }

    const SegmentView& segment_;
    ContentBox box_{std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(),
                    0,
                    false};
    Point pen_{};
    long long width_pad_ = 1 / 2 + 1; // the default width 1
    std::uint32_t text_scale_ = 1;
};

} // namespace

ContentBox content_box(const SegmentView& segment) {
    ContentScan scan(segment);
    for (const Instruction& instruction : segment.instructions) {
        std::visit(scan, instruction);
    }
    return scan.result();
}

std::optional<DeviceBounds> conservative_bounds(const ContentBox& contents,
                                                const Transform2D& to_device,
                                                const DeviceSpace& space) {
    const raster::DeviceBox& clip = space.clip_pixels;
    if (contents.raster_operation) {
        return DeviceBounds{clip.x0, clip.y0, clip.x1, clip.y1};
    }
    if (contents.empty()) {
        return DeviceBounds{};
    }
    // The box of the four mapped corners, as the mapped centre ± the reach of the half extents
    // (|a|·hx + |b|·hy across, |d|·hx + |e|·hy up): the same box up to rounding, in a third of
    // the instructions (W6: 1,000 a frame).
    const Transform2D& m = to_device;
    const double hx = contents.x1 / 2 - contents.x0 / 2;
    const double hy = contents.y1 / 2 - contents.y0 / 2;
    const Point c = m.apply({contents.x0 / 2 + contents.x1 / 2, contents.y0 / 2 + contents.y1 / 2});
    const double reach_x = std::fabs(m.a()) * hx + std::fabs(m.b()) * hy;
    const double reach_y = std::fabs(m.d()) * hx + std::fabs(m.e()) * hy;
    const double x0 = c.x - reach_x;
    const double x1 = c.x + reach_x;
    const double y0 = c.y - reach_y;
    const double y1 = c.y + reach_y;
    // The rounding of a mapped point (a·x + b·y + c, a few operations) and of the world points
    // themselves is a few units of 2^-53 of the terms' magnitudes; 2^-40 of them is far more.
    const double wx = std::max(std::fabs(contents.x0), std::fabs(contents.x1));
    const double wy = std::max(std::fabs(contents.y0), std::fabs(contents.y1));
    const double slack_x =
        2.0 + (std::fabs(m.a()) * wx + std::fabs(m.b()) * wy + std::fabs(m.c())) * 0x1p-40;
    const double slack_y =
        2.0 + (std::fabs(m.d()) * wx + std::fabs(m.e()) * wy + std::fabs(m.f())) * 0x1p-40;
    constexpr double limit = 1073741824.0; // 2^30, as pixel_of
    const bool in_range = std::fabs(x0) < limit && std::fabs(x1) < limit && std::fabs(y0) < limit &&
                          std::fabs(y1) < limit && slack_x < 65536.0 && slack_y < 65536.0 &&
                          contents.pad < (1LL << 24);
    if (!in_range) { // NaN fails too
        return std::nullopt;
    }
    // In range, floor as truncation and a step down (no library call).
    const auto floor_of = [](double v) {
        const auto t = static_cast<long long>(v);
        return static_cast<double>(t) > v ? t - 1 : t;
    };
    const long long px0 = floor_of(x0 - slack_x) - contents.pad;
    const long long py0 = floor_of(y0 - slack_y) - contents.pad;
    const long long px1 = floor_of(x1 + slack_x) + contents.pad;
    const long long py1 = floor_of(y1 + slack_y) + contents.pad;
    const DeviceBounds b{static_cast<int>(std::max<long long>(px0, clip.x0)),
                         static_cast<int>(std::max<long long>(py0, clip.y0)),
                         static_cast<int>(std::min<long long>(px1, clip.x1)),
                         static_cast<int>(std::min<long long>(py1, clip.y1))};
    return b.empty() ? DeviceBounds{} : b;
}

} // namespace df::pipeline
