// SegmentWalker: the playback of one segment. A visitor over the op structs that keeps the pen
// and the attribute state (reset at every segment start), maps every primitive through the
// segment's image transformation and the window-to-viewport map into device space, and hands
// device geometry to a Sink. The rasterizer, the bounds and the pick query are three sinks of
// this one walk, so they cannot disagree on where a primitive is.
//
// Conics: when the composed map takes the conic to a circle or an axis-aligned ellipse, the sink
// gets a DeviceConic for the exact midpoint algorithms; otherwise (rotation with unequal
// scales, shear, or astronomically large values) the conic is flattened to a polygon within
// 0.25 px. Curves are flattened in device space (affine maps commute with them).
#pragma once

#include "clip/rect.hpp"
#include "raster/canvas.hpp"
#include "raster/curves.hpp"
#include "raster/fill_patterns.hpp"
#include "raster/line.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>
#include <df/transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace df::pipeline {

// A conic in device space for the exact midpoint algorithms: integer centre and radii and, for
// arcs and sectors, a counter-clockwise device angle range (polar angles for circles, the
// elliptic angle for ellipses, as the conic rasterizer defines them).
struct DeviceConic {
    int cx = 0;
    int cy = 0;
    int rx = 0;
    int ry = 0;
    bool circle = false;
    double start = 0.0;
    double end = 360.0;
};

enum class ConicPart : std::uint8_t { Whole, Arc, Sector };

// A filled area: its paint (none: hollow, no interior) and its outline (none: not outlined).
struct AreaStyle {
    std::optional<raster::Paint> paint;
    std::optional<raster::Stroke> outline;
};

// Largest device coordinate or radius handed to the integer conic walkers; beyond it a conic is
// flattened (it is far off the frame or astronomically large) with a bounded number of points.
inline constexpr double conic_exact_limit = 1073741824.0; // 2^30
inline constexpr double flatness = 0.25;                  // px
inline constexpr std::size_t max_conic_points = 1u << 16;
inline constexpr double max_curve_extent = 268435456.0; // 2^28 px

// Sink concept (duck-typed):
//   polyline(std::span<const Point> device, raster::PolylineClosure, const raster::Stroke&,
//            int& phase)   // the pattern phase runs on and is updated
//   shape(std::span<const Point> device, raster::PolylineClosure, const raster::Stroke&)
//            // optional: polyline from phase 0 with the final phase unused
//   area(std::span<const Point> device, const AreaStyle&)          // polygon: fill + outline
//   box(Point a, Point b, const raster::Paint&)                     // axis-aligned filled box
//   conic(const DeviceConic&, ConicPart, const AreaStyle&, const raster::Stroke&, Filled)
//   dot(Point, Color) ; marker(Point, MarkerType, Color)
//   text(Point anchor, std::string_view, int scale, TextDirection, Color)
//   flood(Point seed, const raster::Paint&) ; boundary(Point seed, Color border, const Paint&)
//   pick_id(std::int32_t)   // the pick id of the primitives that follow
//   thin_line(Point a, Point b, const raster::Stroke&, int& phase)
//            // optional: polyline({a, b}, Open, stroke, phase) for a stroke that is
//            // raster::thin_opaque_solid
enum class Filled : std::uint8_t { No, Yes };

// Scratch space for device points, kept by a caller that walks many segments so that a walk
// allocates only while the largest primitive grows.
struct WalkBuffers {
    std::vector<Point> points;
    std::vector<Point> curve;
};

template <class Sink>
class SegmentWalker {
public:
    // visible: the device region that can be drawn into; conics and curves wholly outside it
    // are skipped before any flattening.
    SegmentWalker(const SegmentView& view, const Transform2D& to_device, Color background,
                  const clip::ClipRect& visible, Sink& sink)
        : SegmentWalker(view, to_device, background, visible, sink, own_buffers_) {}
    SegmentWalker(const SegmentView& view, const Transform2D& to_device, Color background,
                  const clip::ClipRect& visible, Sink& sink, WalkBuffers& buffers)
        : view_(view), to_device_(to_device),
          axis_aligned_(to_device.b() == 0.0 && to_device.d() == 0.0), background_(background),
          visible_(visible), sink_(sink), points_(buffers.points), curve_(buffers.curve),
          device_pen_(device(pen_)) {
        update_stroke();
    }
    SegmentWalker(const SegmentWalker&) = delete;
    SegmentWalker& operator=(const SegmentWalker&) = delete;

    void walk() {
        walk_instructions(view_.instructions.data(),
                          view_.instructions.data() + view_.instructions.size());
    }

    // Instructions [first, last) only (clamped to the segment), from the playback state
    // set by resume() (render_range: drawing what was added since the last frame).
    void walk(std::size_t first, std::size_t last) {
        last = std::min(last, view_.instructions.size());
        if (first >= last) {
            return;
        }
        // By pointers, as walk() does: an index would reload the view's data after every store.
        walk_instructions(view_.instructions.data() + first, view_.instructions.data() + last);
    }
    void resume(const PlaybackState& playback) {
        state_ = playback.attributes;
        pen_ = playback.pen;
        phase_ = playback.pattern_phase;
        // What the walker caches from the state and the pen.
        device_pen_ = device(pen_);
        update_stroke();
    }
    PlaybackState playback() const { return PlaybackState{state_, pen_, phase_}; }

    const AttributeState& state() const { return state_; }

    // Whether the sink has a path of its own for opaque solid 1-pixel lines (thin_line).
    static constexpr bool sink_takes_thin_lines =
        requires(Sink & sink, Point a, const raster::Stroke& stroke, int& phase) {
        sink.thin_line(a, a, stroke, phase);
    };

    // ---- attributes -----------------------------------------------------------------------
    [[gnu::always_inline]] void operator()(const op::SetColor& o) {
        state_.color = o.color;
        stroke_.color = o.color;
        thin_opaque_ = thin_solid_ && o.color.opaque();
    }
    void operator()(const op::SetLineStyle& o) {
        state_.line_style = o.style;
        state_.line_pattern = o.pattern;
        update_stroke();
    }
    void operator()(const op::SetLineWidth& o) {
        state_.line_width = o.width;
        update_stroke();
    }
    void operator()(const op::SetFill& o) {
        state_.fill_style = o.style;
        state_.fill_color = o.color;
        state_.fill_pattern = o.pattern;
    }
    void operator()(const op::SetLineAlgorithm& o) {
        state_.line_algorithm = o.algorithm;
        update_stroke();
    }
    void operator()(const op::SetTextSize& o) { state_.text_size = o.scale; }
    void operator()(const op::SetTextDirection& o) { state_.text_direction = o.direction; }
    void operator()(const op::SetMarker& o) { state_.marker = o.type; }
    void operator()(const op::SetPickId& o) {
        state_.pick_id = o.id;
        sink_.pick_id(o.id);
    }

    // ---- primitives -----------------------------------------------------------------------
    [[gnu::always_inline]] void operator()(const op::Move& o) {
        pen_ = o.to;
        device_pen_ = device(o.to);
        phase_ = 0;
    }
    [[gnu::always_inline]] void operator()(const op::Line& o) {
        // Consecutive lines from the pen form a polyline: the pattern runs on across them.
        const Point ends[2] = {device_pen_, device(o.to)};
        // A sink with a path of its own for opaque solid 1-pixel lines gets them there, the
        // stroke tested once per change of it rather than per line (W2: 3 instructions a line
        // set against ~15).
        if constexpr (sink_takes_thin_lines) {
            if (thin_opaque_) {
                sink_.thin_line(ends[0], ends[1], stroke_, phase_);
            } else {
                sink_.polyline(ends, raster::PolylineClosure::Open, stroke_, phase_);
            }
        } else {
            sink_.polyline(ends, raster::PolylineClosure::Open, stroke_, phase_);
        }
        pen_ = o.to;
        device_pen_ = ends[1];
    }
    void operator()(const op::Dot& o) { sink_.dot(device(o.at), state_.color); }
    void operator()(const op::Polyline& o) {
        shape(device_points(view_[o.points]), raster::PolylineClosure::Open, stroke());
    }
    void operator()(const op::Polygon& o) { sink_.area(device_points(view_[o.points]), area()); }
    void operator()(const op::Rect& o) {
        const auto v = view_[o.corners];
        const Point corners[4] = {device({v[0], v[1]}), device({v[2], v[1]}), device({v[2], v[3]}),
                                  device({v[0], v[3]})};
        shape(corners, raster::PolylineClosure::Closed, stroke());
    }
    void operator()(const op::Bar& o) {
        // BGI's bar: the interior only, in the fill style.
        const auto v = view_[o.corners];
        const auto paint = fill_paint();
        if (!paint) {
            return;
        }
        if (to_device_.b() == 0.0 && to_device_.d() == 0.0) {
            sink_.box(device({v[0], v[1]}), device({v[2], v[3]}), *paint);
            return;
        }
        const Point corners[4] = {device({v[0], v[1]}), device({v[2], v[1]}), device({v[2], v[3]}),
                                  device({v[0], v[3]})};
        sink_.area(corners, AreaStyle{paint, std::nullopt});
    }
    void operator()(const op::Circle& o) {
        conic(o.center, o.radius, o.radius, ConicPart::Whole, 0, 360, Filled::No);
    }
    void operator()(const op::FillCircle& o) {
        conic(o.center, o.radius, o.radius, ConicPart::Whole, 0, 360, Filled::Yes);
    }
    void operator()(const op::Ellipse& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[3], ConicPart::Whole, 0, 360, Filled::No);
    }
    void operator()(const op::FillEllipse& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[3], ConicPart::Whole, 0, 360, Filled::Yes);
    }
    void operator()(const op::Arc& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[2], ConicPart::Arc, v[3], v[4], Filled::No);
    }
    void operator()(const op::EllipticalArc& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[3], ConicPart::Arc, v[4], v[5], Filled::No);
    }
    void operator()(const op::PieSlice& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[2], ConicPart::Sector, v[3], v[4], Filled::Yes);
    }
    void operator()(const op::Sector& o) {
        const auto v = view_[o.params];
        conic({v[0], v[1]}, v[2], v[3], ConicPart::Sector, v[4], v[5], Filled::Yes);
    }
    // A Bézier or B-spline curve lies in the convex hull of its control points: if their box
    // misses the visible region, so does the curve.
    void operator()(const op::Bezier& o) {
        const auto& control = device_points(view_[o.points]);
        if (!visible(control)) {
            return;
        }
        raster::flatten_bezier(control, flatness, curve_);
        stroke_curve();
    }
    void operator()(const op::BSpline& o) {
        const auto& control = device_points(view_[o.points]);
        if (!visible(control)) {
            return;
        }
        raster::flatten_bspline(static_cast<int>(o.order), control, flatness, curve_);
        stroke_curve();
    }
    void operator()(const op::Hermite& o) {
        // As the cubic Bézier p0, p0 + t0/3, p1 - t1/3, p1 (its hull bounds it).
        const auto v = view_[o.params];
        const Point p0 = device({v[0], v[1]});
        const Point p1 = device({v[2], v[3]});
        const Point t0 = to_device_.apply_vector({v[4], v[5]});
        const Point t1 = to_device_.apply_vector({v[6], v[7]});
        const Point hull[4] = {
            p0, {p0.x + t0.x / 3, p0.y + t0.y / 3}, {p1.x - t1.x / 3, p1.y - t1.y / 3}, p1};
        if (!visible(hull)) {
            return;
        }
        raster::flatten_hermite(p0, p1, t0, t1, flatness, curve_);
        stroke_curve();
    }
    void operator()(const op::Text& o) {
        sink_.text(device(o.at), view_.chars(o.chars), static_cast<int>(state_.text_size),
                   state_.text_direction, state_.color);
    }
    void operator()(const op::Mark& o) { sink_.marker(device(o.at), state_.marker, state_.color); }
    void operator()(const op::FloodFill& o) {
        if (const auto paint = fill_paint()) {
            sink_.flood(device(o.seed), *paint);
        }
    }
    void operator()(const op::BoundaryFill& o) {
        if (const auto paint = fill_paint()) {
            sink_.boundary(device(o.seed), o.border, *paint);
        }
    }

private:
    // The map's terms b y and d x are (signed) zeros for a scale and translation (every
    // coordinate is finite), which add nothing but the sign of a zero result: the same pixels
    // in half the arithmetic (W2: ~12 instructions a line).
    Point device(Point world) const {
        if (axis_aligned_) {
            return {to_device_.a() * world.x + to_device_.c(),
                    to_device_.e() * world.y + to_device_.f()};
        }
        return to_device_.apply(world);
    }

    // A line drawn by its three instructions (colour, move, line) is recognised in one test:
    // W2's walk then takes one predictable branch a line where it took one an instruction.
    // Only for a sink that records such lines (BandedSink): for the others the test and the
    // out-of-line loop cost more than they save (W6: 44 instructions a star).
    void walk_instructions(const Instruction* p, const Instruction* const end) {
        if constexpr (!sink_takes_thin_lines) {
            for (; p != end; ++p) {
                step(*p);
            }
            return;
        }
        constexpr std::size_t color_index = variant_index<op::SetColor>();
        constexpr std::size_t move_index = variant_index<op::Move>();
        constexpr std::size_t line_index = variant_index<op::Line>();
        while (p != end) {
            if (end - p >= 3) {
                // The three indices read first, then one test of all three (clang warns of `&`
                // between comparisons that call functions).
                const std::size_t first = p[0].index();
                const std::size_t second = p[1].index();
                const std::size_t third = p[2].index();
                if ((first == color_index) & (second == move_index) & (third == line_index)) {
                    (*this)(*std::get_if<op::SetColor>(p));
                    (*this)(*std::get_if<op::Move>(p + 1));
                    (*this)(*std::get_if<op::Line>(p + 2));
                    p += 3;
                    continue;
                }
            }
            step(*p);
            ++p;
        }
    }
    template <class Op, std::size_t index = 0>
    static constexpr std::size_t variant_index() {
        if constexpr (std::is_same_v<std::variant_alternative_t<index, Instruction>, Op>) {
            return index;
        } else {
            return variant_index<Op, index + 1>();
        }
    }

    // The instructions of drawings made of lines (colour, move, line) are tested for first and
    // handled inline: a short line costs about as much as std::visit's indirect call of each.
    void step(const Instruction& instruction) {
        if (const auto* line = std::get_if<op::Line>(&instruction)) {
            (*this)(*line);
        } else if (const auto* move = std::get_if<op::Move>(&instruction)) {
            (*this)(*move);
        } else if (const auto* color = std::get_if<op::SetColor>(&instruction)) {
            (*this)(*color);
        } else {
            std::visit(*this, instruction);
        }
    }

    const std::vector<Point>& device_points(std::span<const double> values) {
        // Sized first, so that the loop is plain arithmetic (no capacity check a point).
        const std::size_t count = values.size() / 2;
        points_.resize(count);
        Point* out = points_.data();
        // The full map (g++ vectorises this loop; with the short form chosen per point or per
        // polyline W6 took 14-67 instructions a star more).
        for (std::size_t i = 0; i < count; ++i) {
            out[i] = to_device_.apply({values[2 * i], values[2 * i + 1]});
        }
        return points_;
    }

    // Whether the box of these device points, widened by the line width, meets the visible
    // region (NaN never does).
    //
    // A curve whose control points span more than max_curve_extent pixels is not drawn: its
    // flattening within 0.25 px would need more pieces than the flattener's depth limit
    // allows, so it would be drawn in the wrong place (it is far larger than any frame).
    bool visible(std::span<const Point> points) const {
        if (points.empty()) {
            return false;
        }
        double x0 = points[0].x, x1 = points[0].x, y0 = points[0].y, y1 = points[0].y;
        for (const Point& p : points) {
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
        }
        if (!(x1 - x0 <= max_curve_extent && y1 - y0 <= max_curve_extent)) {
            return false;
        }
        return box_visible(x0, y0, x1, y1);
    }
    bool box_visible(double x0, double y0, double x1, double y1) const {
        const double pad = static_cast<double>(state_.line_width) + 2.0;
        return x1 >= visible_.xmin - pad && x0 <= visible_.xmax + pad &&
               y1 >= visible_.ymin - pad && y0 <= visible_.ymax + pad;
    }

    const raster::Stroke& stroke() const { return stroke_; }
    void update_stroke() {
        stroke_ =
            raster::Stroke{state_.color, line_style_mask(state_.line_style, state_.line_pattern),
                           static_cast<int>(state_.line_width), state_.line_algorithm};
        thin_solid_ = stroke_.mask == 0xFFFF && stroke_.width <= 1;
        thin_opaque_ = raster::thin_opaque_solid(stroke_);
    }

    std::optional<raster::Paint> fill_paint() const {
        return raster::paint_for(state_.fill_style, state_.fill_color, background_,
                                 state_.fill_pattern);
    }

    // Filled in the fill style, outlined with the line attributes unless the fill is solid.
    AreaStyle area() const {
        AreaStyle style{fill_paint(), std::nullopt};
        if (state_.fill_style != FillStyle::Solid) {
            style.outline = stroke();
        }
        return style;
    }

    void stroke_curve() { shape(curve_, raster::PolylineClosure::Open, stroke()); }

    // A polyline whose pattern starts at phase 0 and whose final phase nobody needs: a sink
    // may take a shorter path for it (RasterSink: no pattern bookkeeping for solid strokes).
    void shape(std::span<const Point> points, raster::PolylineClosure closure,
               const raster::Stroke& line) {
        if constexpr (requires { sink_.shape(points, closure, line); }) {
            sink_.shape(points, closure, line);
        } else {
            int phase = 0;
            sink_.polyline(points, closure, line, phase);
        }
    }

    // hypot, without the library call when the map has no rotation (hypot(x, ±0) is |x|).
    static double length(double x, double y) {
        if (y == 0.0) {
            return std::fabs(x);
        }
        if (x == 0.0) {
            return std::fabs(y);
        }
        return std::hypot(x, y);
    }

    // BGI's angle convention: an end before the start goes round through 0.
    static double sweep_of(double start, double end) {
        if (!(end - start < 360.0)) {
            return 360.0;
        }
        double sweep = end - start;
        if (sweep < 0) {
            sweep = std::fmod(sweep, 360.0) + 360.0;
            if (sweep >= 360.0) {
                sweep = 0.0;
            }
        }
        return sweep;
    }

    void conic(Point center, double rx, double ry, ConicPart part, double start, double end,
               Filled filled) {
        const AreaStyle style = filled == Filled::Yes ? area() : AreaStyle{};
        const raster::Stroke line = stroke();
        const double sweep = part == ConicPart::Whole ? 360.0 : sweep_of(start, end);
        // The composed linear map on the conic's axes: columns (a rx, d rx) and (b ry, e ry).
        const Transform2D& m = to_device_;
        const double ax = m.a() * rx, ay = m.d() * rx, bx = m.b() * ry, by = m.e() * ry;
        const double big_rx = length(ax, bx);
        const double big_ry = length(ay, by);
        const Point c = device(center);
        // The device conic's extent is c ± (big_rx, big_ry) whatever its rotation.
        if (!box_visible(c.x - big_rx, c.y - big_ry, c.x + big_rx, c.y + big_ry)) {
            return;
        }
        const double scale = std::max(big_rx, big_ry);
        const bool axis_aligned = std::fabs(ax * ay + bx * by) <= 1e-12 * scale * scale;
        const bool in_range = std::fabs(c.x) < conic_exact_limit &&
                              std::fabs(c.y) < conic_exact_limit && big_rx < conic_exact_limit &&
                              big_ry < conic_exact_limit;
        if (axis_aligned && in_range) {
            DeviceConic d;
            d.cx = static_cast<int>(std::floor(c.x));
            d.cy = static_cast<int>(std::floor(c.y));
            d.rx = static_cast<int>(std::lround(big_rx));
            d.ry = static_cast<int>(std::lround(big_ry));
            d.circle = d.rx == d.ry;
            if (part != ConicPart::Whole) {
                // The device angle of world angle t: the direction of m (rx cos t, ry sin t)
                // measured in the device conic's own (elliptic) parameter. The map is a rotation
                // or reflection of angles, so the sweep keeps its size; a reflection reverses it.
                const auto device_angle = [&](double degrees) {
                    const double t = degrees * std::numbers::pi / 180.0;
                    const double vx = ax * std::cos(t) + bx * std::sin(t);
                    const double vy = ay * std::cos(t) + by * std::sin(t);
                    const double ex = big_rx > 0 ? vx / big_rx : vx;
                    const double ey = big_ry > 0 ? vy / big_ry : vy;
                    return std::atan2(ey, ex) * 180.0 / std::numbers::pi;
                };
                const bool reversed = m.determinant() < 0;
                d.start = device_angle(reversed ? start + sweep : start);
                d.end = d.start + sweep;
            }
            sink_.conic(d, part, style, line, filled);
            return;
        }
        // Flatten: points on the world conic mapped to device space, within 0.25 px. A conic
        // so large that this would take more than max_conic_points is not drawn at all (it is
        // far larger than any frame; drawing it approximately would put it in the wrong place).
        const double steps =
            scale > flatness ? std::numbers::pi / std::acos(1.0 - flatness / scale) : 4.0;
        const double wanted = std::ceil(steps * sweep / 360.0);
        if (!(wanted <= static_cast<double>(max_conic_points))) {
            return;
        }
        const std::size_t n = std::max<std::size_t>(4, static_cast<std::size_t>(wanted));
        points_.clear();
        if (part == ConicPart::Sector) {
            points_.push_back(c);
        }
        const double t0 = start * std::numbers::pi / 180.0;
        const double dt = sweep * std::numbers::pi / 180.0 / static_cast<double>(n);
        const std::size_t count = part == ConicPart::Whole ? n : n + 1;
        for (std::size_t i = 0; i < count; ++i) {
            const double t = t0 + dt * static_cast<double>(i);
            points_.push_back(device({center.x + rx * std::cos(t), center.y + ry * std::sin(t)}));
        }
        if (filled == Filled::Yes) {
            sink_.area(points_, style);
            return;
        }
        shape(points_,
              part == ConicPart::Whole ? raster::PolylineClosure::Closed
                                       : raster::PolylineClosure::Open,
              line);
    }

    WalkBuffers own_buffers_; // used unless the caller lends its own
    const SegmentView& view_;
    Transform2D to_device_;
    bool axis_aligned_; // to_device_.b() and d() are zero
    Color background_;
    clip::ClipRect visible_;
    Sink& sink_;
    std::vector<Point>& points_;
    std::vector<Point>& curve_;
    AttributeState state_{};
    raster::Stroke stroke_;    // of state_, kept up to date by the attribute instructions
    bool thin_solid_ = false;  // stroke_ is solid and 1 pixel wide
    bool thin_opaque_ = false; // raster::thin_opaque_solid(stroke_)
    Point pen_{};
    Point device_pen_; // device(pen_)
    int phase_ = 0;
};

} // namespace df::pipeline
