// Cohen-Sutherland line clipping (see cohen_sutherland.hpp).
#include "clip/cohen_sutherland.hpp"

#include <cmath>
#include <utility>

namespace df::clip {

namespace {

// q - p, halved when the full difference would overflow (|p|, |q| near DBL_MAX); `scale`
// says which.
double difference(double p, double q, double& scale) {
    const double d = q - p;
    if (std::isfinite(d)) {
        scale = 1.0;
        return d;
    }
    scale = 0.5;
    return 0.5 * q - 0.5 * p;
}

// The coordinate `other` of the point where the line through p and q reaches `value` in
// coordinate `along` (p and q on different sides of value, or one of them on it). It is
// interpolated from the end point nearer to the crossing, so the result is precise to rounding
// relative to that end point (a far end point then costs no precision), and cannot overflow.
double crossing(Point p, Point q, double value, double Point::*along, double Point::*other) {
    if (std::fabs(q.*along - value) < std::fabs(p.*along - value)) {
        std::swap(p, q);
    }
    double scale_along = 1.0;
    double scale_other = 1.0;
    const double span_along = difference(p.*along, q.*along, scale_along);
    const double span_other = difference(p.*other, q.*other, scale_other);
    // t in [0, 1/2] of the way from p to q
    const double t = (scale_along * value - scale_along * p.*along) / span_along;
    return p.*other + t * span_other / scale_other;
}

bool finite(Point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

// Moves the outside end point `from` (code `code`) along the line through from and to onto the
// boundary that the lowest set bit of `code` names, in the seed's order L, R, B, T.
Point clip_to_boundary(Point from, Point to, RegionCode code, const Rect& r) {
    if (code & region::left) {
        return {r.xmin, crossing(from, to, r.xmin, &Point::x, &Point::y)};
    }
    if (code & region::right) {
        return {r.xmax, crossing(from, to, r.xmax, &Point::x, &Point::y)};
    }
    if (code & region::bottom) {
        return {crossing(from, to, r.ymin, &Point::y, &Point::x), r.ymin};
    }
    return {crossing(from, to, r.ymax, &Point::y, &Point::x), r.ymax};
}

} // namespace

std::optional<Segment> cohen_sutherland(const Segment& segment, const Rect& rect) {
    if (!finite(segment.a) || !finite(segment.b) || rect.xmin > rect.xmax ||
        rect.ymin > rect.ymax) {
        return std::nullopt;
    }
    Point a = segment.a;
    Point b = segment.b;
    RegionCode code_a = region_code(a, rect);
    RegionCode code_b = region_code(b, rect);
    // In exact arithmetic each end point needs at most two boundary steps. Rounding can make a
    // segment through a corner bounce between the two edges of that corner; after eight steps
    // what is left is a rounding-sized piece at the corner, and it is rejected.
    for (int iteration = 0; iteration < 8; ++iteration) {
        if ((code_a | code_b) == region::inside) {
            return Segment{a, b};
        }
        if ((code_a & code_b) != region::inside) {
            return std::nullopt;
        }
        // Intersections are always taken on the line through the original end points, so the
        // errors of successive steps do not add up.
        if (code_a != region::inside) {
            a = clip_to_boundary(segment.a, segment.b, code_a, rect);
            code_a = region_code(a, rect);
        } else {
            b = clip_to_boundary(segment.b, segment.a, code_b, rect);
            code_b = region_code(b, rect);
        }
    }
    return std::nullopt;
}

} // namespace df::clip
