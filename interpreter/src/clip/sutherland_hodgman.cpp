// Sutherland-Hodgman polygon clipping (seeds 002, 003, 004): the polygon is clipped against
// each window edge in turn (left, top, right, bottom, as in seed 002); each pass walks the
// edges S -> P once and applies the four cases (out->in: intersection and P; in->in: P;
// in->out: intersection; out->out: nothing). Invariants: after the pass for an edge every
// point is inside it, exactly (intersections are put on the boundary line and kept within the
// cut segment's bounding box), so the final points lie in the closed window; each output edge
// remembers whether it is a piece of an input edge or was made along the boundary.
#include "clip/sutherland_hodgman.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace df::clip {

namespace {

// The coordinate an edge constrains (x for left/right, y for top/bottom) and its bound.
constexpr bool is_vertical(WindowEdge edge) {
    return edge == WindowEdge::Left || edge == WindowEdge::Right;
}

double bound(WindowEdge edge, const ClipRect& window) {
    switch (edge) {
    case WindowEdge::Left:
        return window.xmin;
    case WindowEdge::Top:
        return window.ymax;
    case WindowEdge::Right:
        return window.xmax;
    case WindowEdge::Bottom:
        return window.ymin;
    }
    return 0.0;
}

// a + t (b - a) for t in [0, 1], kept within [min(a, b), max(a, b)]; without overflow to NaN
// when b - a is not representable.
double interpolate(double a, double b, double t) {
    const double difference = b - a;
    double v = std::isfinite(difference) ? a + t * difference : a * (1.0 - t) + b * t;
    const double lo = std::min(a, b);
    const double hi = std::max(a, b);
    if (!(v >= lo)) {
        v = lo;
    }
    if (v > hi) {
        v = hi;
    }
    return v;
}

// Appends points with the origin of the edge that ends at each, and stores it as the origin
// of the edge that starts at the point before: the edge leaving a point is only known when the
// next point is output. Equal consecutive points are merged (the zero-length edge between them
// goes away).
class Emitter {
public:
    explicit Emitter(ClippedPolygon& output) : output_(output) {}

    void emit(Point p, EdgeOrigin incoming) {
        if (output_.points.empty()) {
            first_incoming_ = incoming;
        } else {
            if (output_.points.back() == p) {
                return;
            }
            output_.edge_origin.back() = incoming;
        }
        output_.points.push_back(p);
        output_.edge_origin.push_back(EdgeOrigin::Original);
    }

    // The closing edge, from the last point to the first.
    void close() {
        if (output_.points.empty()) {
            return;
        }
        if (output_.points.size() > 1 && output_.points.back() == output_.points.front()) {
            // The edge into the dropped last point now ends at the first point; its origin is
            // already stored at the point before.
            output_.points.pop_back();
            output_.edge_origin.pop_back();
            return;
        }
        output_.edge_origin.back() = first_incoming_;
    }

private:
    ClippedPolygon& output_;
    EdgeOrigin first_incoming_ = EdgeOrigin::Original;
};

// One pass over n points; origin_of(i) is the origin of the edge from point i to point i + 1.
template <WindowEdge edge, typename OriginOf>
void clip_pass(std::span<const Point> points, OriginOf origin_of, const ClipRect& window,
               ClippedPolygon& output) {
    output.clear();
    const std::size_t n = points.size();
    if (n == 0) {
        return;
    }
    output.points.reserve(n + n / 2 + 2);
    output.edge_origin.reserve(n + n / 2 + 2);
    Emitter emitter(output);
    Point s = points[n - 1];
    EdgeOrigin s_origin = origin_of(n - 1);
    bool s_inside = inside(edge, window, s);
    for (std::size_t i = 0; i < n; ++i) {
        const Point p = points[i];
        const bool p_inside = inside(edge, window, p);
        if (p_inside) {
            if (!s_inside) {
                emitter.emit(intersection(edge, window, s, p), EdgeOrigin::Boundary);
            }
            emitter.emit(p, s_origin);
        } else if (s_inside) {
            emitter.emit(intersection(edge, window, s, p), s_origin);
        }
        s = p;
        s_inside = p_inside;
        s_origin = origin_of(i);
    }
    emitter.close();
}

template <typename OriginOf>
void clip_pass(WindowEdge edge, std::span<const Point> points, OriginOf origin_of,
               const ClipRect& window, ClippedPolygon& output) {
    switch (edge) {
    case WindowEdge::Left:
        clip_pass<WindowEdge::Left>(points, origin_of, window, output);
        return;
    case WindowEdge::Top:
        clip_pass<WindowEdge::Top>(points, origin_of, window, output);
        return;
    case WindowEdge::Right:
        clip_pass<WindowEdge::Right>(points, origin_of, window, output);
        return;
    case WindowEdge::Bottom:
        clip_pass<WindowEdge::Bottom>(points, origin_of, window, output);
        return;
    }
}

bool is_finite(const ClipRect& window) {
    return std::isfinite(window.xmin) && std::isfinite(window.ymin) && std::isfinite(window.xmax) &&
           std::isfinite(window.ymax);
}

} // namespace

bool inside(WindowEdge edge, const ClipRect& window, Point p) {
    switch (edge) {
    case WindowEdge::Left:
        return p.x >= window.xmin;
    case WindowEdge::Top:
        return p.y <= window.ymax;
    case WindowEdge::Right:
        return p.x <= window.xmax;
    case WindowEdge::Bottom:
        return p.y >= window.ymin;
    }
    return false;
}

EdgeCase classify(WindowEdge edge, const ClipRect& window, Point from, Point to) {
    const bool from_inside = inside(edge, window, from);
    const bool to_inside = inside(edge, window, to);
    if (from_inside) {
        return to_inside ? EdgeCase::InToIn : EdgeCase::InToOut;
    }
    return to_inside ? EdgeCase::OutToIn : EdgeCase::OutToOut;
}

Point intersection(WindowEdge edge, const ClipRect& window, Point a, Point b) {
    // Always measured from the inside point, so that the result does not depend on the
    // direction in which the edge is walked.
    const Point in = inside(edge, window, a) ? a : b;
    const Point out = inside(edge, window, a) ? b : a;
    const double line = bound(edge, window);
    if (is_vertical(edge)) {
        double t = (line - in.x) / (out.x - in.x);
        t = t >= 0.0 ? std::min(t, 1.0) : 0.0; // also NaN -> 0
        return {line, interpolate(in.y, out.y, t)};
    }
    double t = (line - in.y) / (out.y - in.y);
    t = t >= 0.0 ? std::min(t, 1.0) : 0.0;
    return {interpolate(in.x, out.x, t), line};
}

int clip_edge_step(WindowEdge edge, const ClipRect& window, Point from, Point to,
                   std::array<Point, 2>& emitted) {
    switch (classify(edge, window, from, to)) {
    case EdgeCase::OutToIn:
        emitted[0] = intersection(edge, window, from, to);
        emitted[1] = to;
        return 2;
    case EdgeCase::InToIn:
        emitted[0] = to;
        return 1;
    case EdgeCase::InToOut:
        emitted[0] = intersection(edge, window, from, to);
        return 1;
    case EdgeCase::OutToOut:
        return 0;
    }
    return 0;
}

void clip_against_edge(const ClippedPolygon& input, WindowEdge edge, const ClipRect& window,
                       ClippedPolygon& output) {
    assert(&input != &output);
    assert(input.points.size() == input.edge_origin.size());
    const auto& origins = input.edge_origin;
    clip_pass(
        edge, input.points, [&origins](std::size_t i) { return origins[i]; }, window, output);
}

void clip_polygon(std::span<const Point> polygon, const ClipRect& window, ClippedPolygon& output,
                  ClippedPolygon& scratch) {
    output.clear();
    scratch.clear();
    if (polygon.empty() || !is_finite(window)) {
        return;
    }
    double xmin = polygon[0].x;
    double xmax = polygon[0].x;
    double ymin = polygon[0].y;
    double ymax = polygon[0].y;
    for (const Point& p : polygon) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
            return;
        }
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
    }
    if (xmax < window.xmin || xmin > window.xmax || ymax < window.ymin || ymin > window.ymax) {
        return;
    }
    // Clipping only shrinks the polygon, so an edge that the bounding box does not cross now
    // is never crossed by a later pass either: its pass would be a copy.
    std::array<WindowEdge, 4> needed{};
    std::size_t count = 0;
    for (WindowEdge edge : window_edges) {
        const bool crossed = (edge == WindowEdge::Left && xmin < window.xmin) ||
                             (edge == WindowEdge::Top && ymax > window.ymax) ||
                             (edge == WindowEdge::Right && xmax > window.xmax) ||
                             (edge == WindowEdge::Bottom && ymin < window.ymin);
        if (crossed) {
            needed[count++] = edge;
        }
    }
    // The first pass reads the caller's points (every edge Original); with no edge crossed it
    // is the copy that also merges repeated points.
    const WindowEdge first = count > 0 ? needed[0] : WindowEdge::Left;
    clip_pass(
        first, polygon, [](std::size_t) { return EdgeOrigin::Original; }, window, output);
    for (std::size_t k = 1; k < count; ++k) {
        clip_against_edge(output, needed[k], window, scratch);
        std::swap(output.points, scratch.points);
        std::swap(output.edge_origin, scratch.edge_origin);
    }
}

ClippedPolygon clip_polygon(std::span<const Point> polygon, const ClipRect& window) {
    ClippedPolygon output;
    ClippedPolygon scratch;
    clip_polygon(polygon, window, output, scratch);
    return output;
}

} // namespace df::clip
