// Cohen-Sutherland line clipping against an axis-aligned rectangle, in double.
// Each end point gets a 4-bit region code (TBRL: top 8, bottom 4, right 2, left 1); both 0000:
// trivial accept; a common bit: trivial reject; otherwise an outside end point is moved to the
// boundary its lowest set bit names, and the test repeats. Seeds 001 (lab manual), 003 and 004
// (the nine codes 1001 1000 1010 / 0001 0000 0010 / 0101 0100 0110).
#pragma once

#include "clip/rect.hpp"

#include <df/geometry.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>

namespace df::clip {

// The clip rectangle is closed (points on its edges are inside); one with xmin > xmax or
// ymin > ymax is empty and rejects everything. ClipRect::normalised(box) orders a Box's corners.
using Rect = ClipRect;

// A region code: an OR of the bits below; 0000 is inside.
using RegionCode = std::uint8_t;

namespace region {
inline constexpr RegionCode inside = 0b0000;
inline constexpr RegionCode left = 0b0001;
inline constexpr RegionCode right = 0b0010;
inline constexpr RegionCode bottom = 0b0100;
inline constexpr RegionCode top = 0b1000;
} // namespace region

// Where p lies relative to r. A NaN coordinate sets no bit (cohen_sutherland rejects NaN
// before it looks at codes).
constexpr RegionCode region_code(Point p, const Rect& r) {
    RegionCode code = region::inside;
    if (p.x < r.xmin) {
        code |= region::left;
    } else if (p.x > r.xmax) {
        code |= region::right;
    }
    if (p.y < r.ymin) {
        code |= region::bottom;
    } else if (p.y > r.ymax) {
        code |= region::top;
    }
    return code;
}

struct Segment {
    Point a;
    Point b;

    friend bool operator==(const Segment&, const Segment&) = default;
};

// The part of `segment` inside `rect`, oriented like `segment` (the clipped a is on the a
// side), or nullopt when nothing of it is inside. An end point inside is returned bit for bit;
// a clipped end point lies exactly on the boundary it was clipped to. Any non-finite coordinate
// (NaN, ±inf) rejects the segment. Any finite input is handled without overflow; each
// intersection is interpolated from the end point nearer to it, so one far end point (1e300)
// costs no precision, but a segment between two astronomically far points is only as well
// placed as double rounding at their magnitude allows. A segment that only grazes a corner
// within rounding may be rejected.
std::optional<Segment> cohen_sutherland(const Segment& segment, const Rect& rect);

} // namespace df::clip
