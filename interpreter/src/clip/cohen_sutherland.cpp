// Cohen-Sutherland line clipping (see cohen_sutherland.hpp).
#include "clip/cohen_sutherland.hpp"

#include <cmath>

namespace df::clip {

namespace {

// The fraction of the way from p to q at which coordinate value v is reached, with p and q
// on different sides of v (or q on it). Halving before subtracting keeps differences of
// coordinates near ±DBL_MAX finite; the division is then exact to rounding either way.
double crossing_fraction(double p, double q, double v) {
    const double span = q - p;
    if (std::isfinite(span)) {
        return (v - p) / span;
    }
    return (0.5 * v - 0.5 * p) / (0.5 * q - 0.5 * p);
}

// p + t·(q - p) for t in [0, 1], written so that it cannot overflow when q - p would.
double interpolate(double p, double q, double t) {
    const double span = q - p;
    if (std::isfinite(span)) {
        return p + t * span;
    }
    return p * (1.0 - t) + q * t;
}

bool finite(Point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

// Moves the outside end point `from` (code `code`) along the line towards `to` onto the
// boundary that the lowest set bit of `code` names, in the seed's order L, R, B, T.
Point clip_to_boundary(Point from, Point to, RegionCode code, const Rect& r) {
    if (code & region::left) {
        return {r.xmin, interpolate(from.y, to.y, crossing_fraction(from.x, to.x, r.xmin))};
    }
    if (code & region::right) {
        return {r.xmax, interpolate(from.y, to.y, crossing_fraction(from.x, to.x, r.xmax))};
    }
    if (code & region::bottom) {
        return {interpolate(from.x, to.x, crossing_fraction(from.y, to.y, r.ymin)), r.ymin};
    }
    return {interpolate(from.x, to.x, crossing_fraction(from.y, to.y, r.ymax)), r.ymax};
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
