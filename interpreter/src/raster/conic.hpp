// Conics in device space: circles, ellipses, arcs, pie slices and sectors, as plot walkers,
// as rows of quadrant runs (walked, or computed directly for one row) and as Canvas entry points.
//
// Midpoint circle (seeds 001 and 002, Hearn & Baker): first octant from (0, r), integer decision
// parameter p0 = 1 - r (5/4 - r rounded: same signs); if p < 0 then x += 1, p += 2x + 1, else
// x += 1, y -= 1, p += 2(x - y) + 1; while x < y; 8-way symmetry. Midpoint ellipse (seed 002):
// two regions, the seed's decision parameters kept exact by scaling them by 4. Every pixel of an
// outline is emitted once; fill and outline of a shape meet without gap or overlap.
#pragma once

#include "raster/canvas.hpp"

#include <cassert>
#include <cstdint>
#include <optional>

namespace df::raster {

// Radii (and radius + width/2 of thick outlines) above this are clamped to it. Within it every
// computation is exact in 64-bit (circles) or 128-bit (ellipses) integers.
inline constexpr int max_conic_radius = 1 << 30;

// Above this radius the Canvas entry points do not walk a conic: they compute the rows of the
// clip box directly (same pixels, see EllipseQuadrant and circle_quadrant_run).
inline constexpr int walk_radius_limit = 2048;

// BGI's getarccoords: the centre and the first and last pixel of the last arc.
struct ArcCoords {
    int x = 0;
    int y = 0;
    int xstart = 0;
    int ystart = 0;
    int xend = 0;
    int yend = 0;
    friend constexpr bool operator==(const ArcCoords&, const ArcCoords&) = default;
};

// One row of the first quadrant of a conic: pixels (x, y), left <= x <= right, as offsets from
// the centre pixel. Rows go from y = 0 (which holds (r, 0)) to y = top (which holds (0, top)).
struct QuadrantRun {
    std::int64_t y = 0;
    std::int64_t left = 0;
    std::int64_t right = -1;
    friend constexpr bool operator==(const QuadrantRun&, const QuadrantRun&) = default;
};

// The angular range of an arc, BGI style: counter-clockwise from `start`, degrees from +x, y up.
// from_degrees(start, end): end < start adds multiples of 360 to end (300 -> 60 goes through 0);
// end - start >= 360 is the whole conic; end == start (mod 360, sweep 0) is empty: nothing is
// drawn. Non-finite angles give an empty range.
struct ArcRange {
    double start = 0.0; // in [0, 360)
    double end = 0.0;   // start + sweep: in [start, start + 360), start + 360 when full
    bool full = false;

    static ArcRange from_degrees(double start_degrees, double end_degrees);
    bool empty() const { return !full && !(end > start); }
    // Whether an angle in [0, 360) lies in the range (both bounds included).
    bool contains(double angle) const {
        return full || (angle >= start && angle <= end) || angle <= end - 360.0;
    }
};

// Angle in degrees, in [0, 360), of the pixel centre at offset (dx, dy) from the centre pixel:
// atan2(dy, dx) * 180 / pi (+360 if negative). Exact at multiples of 45 degrees.
double polar_angle(std::int64_t dx, std::int64_t dy);

// The parametric (eccentric) angle BGI uses for ellipses: t with (dx, dy) on the ray through
// (rx cos t, ry sin t), i.e. atan2(dy * rx, dx * ry) in degrees. For rx == ry, and for a
// degenerate ellipse (rx or ry zero), the polar angle.
double elliptic_angle(std::int64_t dx, std::int64_t dy, std::int64_t rx, std::int64_t ry);

// ---------------------------------------------------------------------------------------------
// Walkers (pure, templates): the seeds' algorithms, pixel offsets or pixels through a callable.

// The seed's midpoint circle: visit(x, y) for each point of the first octant (0 <= x <= y), from
// (0, r) on. The seed's loop also plots the step that crosses the diagonal; that point is the
// mirror of the one before it and is not visited. Radius 0 visits (0, 0); negative: nothing.
template <class Visit>
void walk_circle_octant(int radius, Visit&& visit) {
    if (radius < 0) {
        return;
    }
    std::int64_t x = 0;
    std::int64_t y = radius;
    std::int64_t p = 1 - y;
    visit(0, radius);
    while (x < y) {
        ++x;
        if (p < 0) {
            p += 2 * x + 1;
        } else {
            --y;
            p += 2 * (x - y) + 1;
        }
        if (x <= y) {
            visit(static_cast<int>(x), static_cast<int>(y));
        }
    }
}

// Every pixel of the midpoint circle, each once (the 8 reflections coincide on the axes and the
// diagonals). Radius 0 plots the centre pixel only; a negative radius nothing. The caller keeps
// cx +- radius and cy +- radius within int.
template <class Plot>
void for_each_circle_pixel(int cx, int cy, int radius, Plot&& plot) {
    if (radius <= 0) {
        if (radius == 0) {
            plot(cx, cy);
        }
        return;
    }
    walk_circle_octant(radius, [&](int x, int y) {
        if (x == 0) {
            plot(cx, cy + y);
            plot(cx, cy - y);
            plot(cx + y, cy);
            plot(cx - y, cy);
        } else if (x == y) {
            plot(cx + x, cy + y);
            plot(cx - x, cy + y);
            plot(cx + x, cy - y);
            plot(cx - x, cy - y);
        } else {
            plot(cx + x, cy + y);
            plot(cx - x, cy + y);
            plot(cx + x, cy - y);
            plot(cx - x, cy - y);
            plot(cx + y, cy + x);
            plot(cx - y, cy + x);
            plot(cx + y, cy - x);
            plot(cx - y, cy - x);
        }
    });
}

namespace detail {
__extension__ typedef __int128 int128;

// The seed's two-region ellipse in integer type T (int64 while the scaled decision parameters
// fit, int128 beyond).
template <class T, class Visit>
void walk_ellipse_quadrant_in(int rx, int ry, Visit& visit) {
    const T rx2 = T{rx} * rx;
    const T ry2 = T{ry} * ry;
    int x = 0;
    int y = ry;
    T px = 0;
    T py = 2 * rx2 * y;
    // Region 1: p = 4 (ry^2 - rx^2 ry + rx^2 / 4) = 4 f(x + 1, y - 1/2), f = ry^2 x^2 + rx^2 y^2
    // - rx^2 ry^2.
    T p = 4 * ry2 - 4 * rx2 * ry + rx2;
    visit(x, y);
    while (px < py) {
        ++x;
        px += 2 * ry2;
        if (p < 0) {
            p += 4 * (ry2 + px);
        } else {
            --y;
            py -= 2 * rx2;
            p += 4 * (ry2 + px - py);
        }
        visit(x, y);
    }
    if (y == 0) {
        // Flat ellipses (ry small against rx) reach row 0 in region 1 and the seed stops short
        // of (rx, 0); the rest of row 0 is what the midpoint test would choose there.
        while (x < rx) {
            ++x;
            visit(x, 0);
        }
        return;
    }
    // Region 2: p = 4 f(x + 1/2, y - 1) = ry^2 (2x + 1)^2 + 4 rx^2 (y - 1)^2 - 4 rx^2 ry^2.
    p = ry2 * (2 * T{x} + 1) * (2 * T{x} + 1) + 4 * rx2 * (T{y} - 1) * (T{y} - 1) - 4 * rx2 * ry2;
    while (y > 0) {
        --y;
        py -= 2 * rx2;
        if (p > 0) {
            p += 4 * (rx2 - py);
        } else {
            ++x;
            px += 2 * ry2;
            p += 4 * (rx2 - py + px);
        }
        visit(x, y);
    }
}
} // namespace detail

// The seed's two-region midpoint ellipse, first quadrant: visit(x, y) for each point from (0, ry)
// to (rx, 0), in that order (y never increases, x never decreases). Region 1 steps x while
// 2 ry^2 x < 2 rx^2 y (p < 0 keeps y); region 2 steps y down to 0 (p > 0 keeps x). When region
// 1 reaches row 0 (flat ellipses) the row is completed out to rx, where the seed stops short.
// rx = 0 or ry = 0 give the vertical or horizontal half line, both 0 the point; negative:
// nothing.
template <class Visit>
void walk_ellipse_quadrant(int rx, int ry, Visit&& visit) {
    if (rx < 0 || ry < 0) {
        return;
    }
    if (rx <= 16384 && ry <= 16384) {
        detail::walk_ellipse_quadrant_in<std::int64_t>(rx, ry, visit);
    } else {
        detail::walk_ellipse_quadrant_in<detail::int128>(rx, ry, visit);
    }
}

// Every pixel of the midpoint ellipse, each once (4-way symmetry; the reflections coincide on
// the axes). The caller keeps cx +- rx and cy +- ry within int.
template <class Plot>
void for_each_ellipse_pixel(int cx, int cy, int rx, int ry, Plot&& plot) {
    walk_ellipse_quadrant(rx, ry, [&](int x, int y) {
        plot(cx + x, cy + y);
        if (x != 0) {
            plot(cx - x, cy + y);
        }
        if (y != 0) {
            plot(cx + x, cy - y);
            if (x != 0) {
                plot(cx - x, cy - y);
            }
        }
    });
}

// Rows of the midpoint circle's first quadrant, walked: emit(QuadrantRun) once for each row
// 0 … r, in walk order (not sorted). Row x of each octant point with x < y
// holds the single pixel (y, x) of the second octant; the octant's own points fill the rows
// above the diagonal.
template <class Emit>
void circle_quadrant_runs(int radius, Emit&& emit) {
    if (radius < 0) {
        return;
    }
    QuadrantRun run{radius, 0, 0};
    walk_circle_octant(radius, [&](int x, int y) {
        if (y != run.y) {
            emit(run);
            run = {y, x, x};
        }
        run.right = x;
        if (x < y) {
            emit(QuadrantRun{x, y, y});
        }
    });
    emit(run);
}

// Rows of the midpoint ellipse's first quadrant, walked: emit(QuadrantRun) once for each row
// 0 … ry, from the top row down. The runs of a quadrant form an 8-connected staircase.
template <class Emit>
void ellipse_quadrant_runs(int rx, int ry, Emit&& emit) {
    if (rx < 0 || ry < 0) {
        return;
    }
    QuadrantRun run{ry, 0, 0};
    walk_ellipse_quadrant(rx, ry, [&](int x, int y) {
        if (y != run.y) {
            emit(run);
            run = {y, x, x};
        }
        run.right = x;
    });
    emit(run);
}

// ---------------------------------------------------------------------------------------------
// Rows computed directly (O(1) per row): what the entry points use for large conics.

// Row y (0 <= y <= radius <= 2^30) of the midpoint circle's first quadrant. With
// Y(x) = round(sqrt(r^2 - x^2)), the seed's first octant is exactly {(x, Y(x)) : x <= Y(x)}.
QuadrantRun circle_quadrant_run(std::int64_t radius, std::int64_t y);

// The midpoint ellipse's first quadrant in closed form, for 0 <= rx, ry <= 2^30: region 1 rounds
// the curve's height in each column (ties down), region 2 follows the curve's width row by row
// (ties out) at most one column per row, from where region 1 ended. Construction finds that end
// by bisection (O(log rx)); run(y) is O(1). Equal to ellipse_quadrant_runs row for row.
class EllipseQuadrant {
public:
    EllipseQuadrant(std::int64_t rx, std::int64_t ry);
    std::int64_t top() const { return ry_; }
    QuadrantRun run(std::int64_t y) const;

private:
    std::int64_t region1_height(std::int64_t x) const;
    std::int64_t region2_target(std::int64_t y) const;
    std::int64_t region1_left(std::int64_t y) const;
    std::int64_t region1_right(std::int64_t y) const;

    std::int64_t rx_;
    std::int64_t ry_;
    std::int64_t end_x_ = 0; // last point of region 1: (end_x_, end_y_)
    std::int64_t end_y_ = 0;
    std::int64_t before_end_y_ = 0; // y of the point before it, at end_x_ - 1
    std::int64_t follow_y_ = 0;     // from this row down, region 2 has a closed form
    std::int64_t follow_x_ = 0;
    bool follow_ahead_ = false; // region 2's x is at or beyond its target at follow_y_
};

// The local radius line of pie slices and sectors: Bresenham from the centre pixel (0, 0) to
// (dx, dy), i.e. for the major axis step i in 0 … n = max(|dx|, |dy|) the minor offset is
// i * m / n rounded half towards the centre (the classic error test "e > 0 steps").
struct RadiusLine {
    std::int64_t dx = 0;
    std::int64_t dy = 0;
    // The pixels of the line in row y as offsets left … right; left > right if none.
    QuadrantRun row(std::int64_t y) const;
};

// The first and last outline pixel of an arc, as offsets: the outline pixel whose angle comes
// first counter-clockwise from range.start, and the one that comes last before range.end
// (for a full range: the last one before coming round to start again). For a non-empty arc they
// are its end pixels. Absolute coordinates, saturated to int.
ArcCoords circle_arc_coords(int cx, int cy, int radius, const ArcRange& range);
ArcCoords ellipse_arc_coords(int cx, int cy, int rx, int ry, const ArcRange& range);

// ---------------------------------------------------------------------------------------------
// Canvas entry points. Centres are pixels, radii whole pixels (negative: nothing drawn, larger
// than max_conic_radius: clamped). Everything is clipped by the canvas, each pixel written once.

// Outline; width >= 2 draws the ring fill(r + width/2) minus fill(r + width/2 - width).
void stroke_circle(Canvas& canvas, int cx, int cy, int radius, Color color, int width = 1);
// Rows y of [cy - r, cy + r] from the leftmost to the rightmost outline pixel of that row. With an
// outline color, the outline pixels take it and the fill stops just inside them.
void fill_circle(Canvas& canvas, int cx, int cy, int radius, const Paint& fill,
                 std::optional<Color> outline = std::nullopt);
void stroke_ellipse(Canvas& canvas, int cx, int cy, int rx, int ry, Color color, int width = 1);
void fill_ellipse(Canvas& canvas, int cx, int cy, int rx, int ry, const Paint& fill,
                  std::optional<Color> outline = std::nullopt);

// The outline pixels whose polar angle (elliptic angle for ellipses) lies in the range; the
// centre pixel of a radius-0 or degenerate conic belongs to every non-empty arc.
ArcCoords stroke_arc(Canvas& canvas, int cx, int cy, int radius, double start_degrees,
                     double end_degrees, Color color, int width = 1);
ArcCoords stroke_elliptical_arc(Canvas& canvas, int cx, int cy, int rx, int ry,
                                double start_degrees, double end_degrees, Color color,
                                int width = 1);

// The fill pixels (as fill_circle / fill_ellipse) whose centre angle lies in the range, the
// centre pixel always; with an outline color also the arc and the two radius lines to the arc's
// end pixels, in that color, and the fill stops at them.
ArcCoords fill_pie_slice(Canvas& canvas, int cx, int cy, int radius, double start_degrees,
                         double end_degrees, const Paint& fill, std::optional<Color> outline);
ArcCoords fill_sector(Canvas& canvas, int cx, int cy, int rx, int ry, double start_degrees,
                      double end_degrees, const Paint& fill, std::optional<Color> outline);

} // namespace df::raster
