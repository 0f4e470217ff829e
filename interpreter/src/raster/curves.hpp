// Curve flattening: Bézier (any degree), uniform B-spline (order K) and Hermite curves turned
// into polylines in device space whose distance from the true curve is at most a tolerance.
#pragma once

#include <df/geometry.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace df::raster {

// The interpreter's flatness: every point of the curve is within a quarter of a pixel of the
// polyline, and every point of the polyline within a quarter of a pixel of the curve.
inline constexpr double default_flatness = 0.25;

// Bounds on the work done for one curve, whatever its control points (they may come from a
// hostile file). A Bézier piece is halved at most max_subdivision_depth times (so it becomes at
// most 2^16 segments). Once max_flattened_points points are out, the remaining pieces are not
// subdivided: each adds its end point only, so that the polyline still ends where the curve
// does. One call does at most about max_flatten_work point interpolations: a split that would
// exceed it is not made (the piece is drawn as its chord), and a B-spline whose conversion to
// Bézier pieces alone would exceed half of it gives no output. Where a bound cuts in, the
// tolerance is no longer met.
inline constexpr int max_subdivision_depth = 16;
inline constexpr std::size_t max_flattened_points = std::size_t{1} << 18;
inline constexpr std::size_t max_flatten_work = std::size_t{1} << 26;

// All three replace `out` with the polyline: it starts at the curve's start point and ends at
// its end point. `out` is left empty when a control point (or tangent) is not finite, when the
// tolerance is not a positive number, or when the input is invalid as said for each.

// Bézier curve of degree n = control.size() - 1, by de Casteljau subdivision at t = 1/2 until
// the control polygon of a piece lies within the tolerance of its chord (the piece then lies
// in the convex hull of its control points, hence within the tolerance of the chord).
// Degree 0 gives its one point; degree 1 the segment; no control points, nothing.
void flatten_bezier(std::span<const Point> control, double tolerance, std::vector<Point>& out);

// Uniform B-spline of order K (degree K - 1) over the n + 1 control points: C(t) = Σ P_i
// N_{i,K}(t) with the Cox-de Boor blending functions of seed 004, on the open uniform knot
// vector t_0 = … = t_{K-1} = 0, t_j = j - K + 1 for K <= j <= n, t_{n+1} = … = t_{n+K} = n - K + 2,
// for t in [t_{K-1}, t_{n+1}]. The curve starts at P_0 and ends at P_n (tangent to the first
// and last legs of the control polygon); K = 2 gives the control polygon itself and K = n + 1
// the Bézier curve of the control points (seed 003: "a b-spline curve degenerates into a
// Bezier curve when the order … is exactly equal to the number of control points").
// Invalid, so no output: K < 2 or K > n + 1 (order 1 would be isolated points).
void flatten_bspline(int order, std::span<const Point> control, double tolerance,
                     std::vector<Point>& out);

// Hermite curve P(u) = P0 H0(u) + P1 H1(u) + T0 H2(u) + T1 H3(u), u in [0, 1], with
// H0 = 2u³ - 3u² + 1, H1 = -2u³ + 3u², H2 = u³ - 2u² + u, H3 = u³ - u² (seed 004): from P0 to
// P1 with derivative T0 at P0 and T1 at P1. It is the cubic Bézier P0, P0 + T0/3, P1 - T1/3,
// P1. Tangents map under an affine map as vectors (the linear part only).
void flatten_hermite(Point p0, Point p1, Point t0, Point t1, double tolerance,
                     std::vector<Point>& out);

} // namespace df::raster
