// Tests of curve flattening (df::raster::flatten_bezier, flatten_bspline, flatten_hermite)
// against the curves evaluated by their plain formulas: Bernstein polynomials, Cox-de Boor
// recursion, the Hermite basis.
#include "raster/curves.hpp"

#include <df/transform.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using df::Point;
using df::raster::default_flatness;
using df::raster::flatten_bezier;
using df::raster::flatten_bspline;
using df::raster::flatten_hermite;

namespace {

struct Random : df_test::SplitMix64 {
    Point point(double size) { return {uniform(0, size), uniform(0, size)}; }
};

double binomial(int n, int k) {
    double c = 1.0;
    for (int i = 1; i <= k; ++i) {
        c = c * (n - k + i) / i;
    }
    return c;
}

// B(t) = Σ C(n, i) (1 - t)^(n - i) t^i P_i.
Point bernstein(const std::vector<Point>& control, double t) {
    const int n = static_cast<int>(control.size()) - 1;
    Point sum{0, 0};
    for (int i = 0; i <= n; ++i) {
        const double weight = binomial(n, i) * std::pow(1 - t, n - i) * std::pow(t, i);
        sum.x += weight * control[static_cast<std::size_t>(i)].x;
        sum.y += weight * control[static_cast<std::size_t>(i)].y;
    }
    return sum;
}

// Open uniform knots t_0 .. t_{n+K}: K zeros, then 1, 2, …, then K times n - K + 2.
std::vector<double> open_uniform_knots(int order, int count) {
    const int n = count - 1;
    std::vector<double> knots;
    for (int j = 0; j <= n + order; ++j) {
        knots.push_back(std::clamp(j - order + 1, 0, n - order + 2));
    }
    return knots;
}

// Seed 004: N_{i,1}(t) = 1 on [t_i, t_{i+1}), N_{i,k} = (t - t_i)/(t_{i+k-1} - t_i) N_{i,k-1} +
// (t_{i+k} - t)/(t_{i+k} - t_{i+1}) N_{i+1,k-1}, a term with a zero denominator being zero. At
// the very end of the range the last non-empty interval is taken as closed.
double cox_de_boor(int i, int k, double t, const std::vector<double>& knots) {
    const auto u = [&](int j) {
        return knots[static_cast<std::size_t>(j)];
    };
    if (k == 1) {
        if (u(i) <= t && t < u(i + 1)) {
            return 1.0;
        }
        const double end = knots.back();
        return t == end && u(i) < u(i + 1) && u(i + 1) == end ? 1.0 : 0.0;
    }
    double value = 0.0;
    if (u(i + k - 1) != u(i)) {
        value += (t - u(i)) / (u(i + k - 1) - u(i)) * cox_de_boor(i, k - 1, t, knots);
    }
    if (u(i + k) != u(i + 1)) {
        value += (u(i + k) - t) / (u(i + k) - u(i + 1)) * cox_de_boor(i + 1, k - 1, t, knots);
    }
    return value;
}

// C(s) for s in [0, 1], spread over t in [t_{K-1}, t_{n+1}].
Point bspline(int order, const std::vector<Point>& control, double s) {
    const int count = static_cast<int>(control.size());
    const auto knots = open_uniform_knots(order, count);
    const double t =
        knots[static_cast<std::size_t>(order - 1)] +
        s * (knots[static_cast<std::size_t>(count)] - knots[static_cast<std::size_t>(order - 1)]);
    Point sum{0, 0};
    for (int i = 0; i < count; ++i) {
        const double weight = cox_de_boor(i, order, t, knots);
        sum.x += weight * control[static_cast<std::size_t>(i)].x;
        sum.y += weight * control[static_cast<std::size_t>(i)].y;
    }
    return sum;
}

Point hermite(Point p0, Point p1, Point t0, Point t1, double u) {
    const double h0 = 2 * u * u * u - 3 * u * u + 1;
    const double h1 = -2 * u * u * u + 3 * u * u;
    const double h2 = u * u * u - 2 * u * u + u;
    const double h3 = u * u * u - u * u;
    return {p0.x * h0 + p1.x * h1 + t0.x * h2 + t1.x * h3,
            p0.y * h0 + p1.y * h1 + t0.y * h2 + t1.y * h3};
}

double distance_to_segment(Point p, Point a, Point b) {
    const double vx = b.x - a.x;
    const double vy = b.y - a.y;
    const double length_squared = vx * vx + vy * vy;
    double t = 0;
    if (length_squared > 0) {
        t = std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / length_squared, 0.0, 1.0);
    }
    return std::hypot(p.x - a.x - t * vx, p.y - a.y - t * vy);
}

double distance_to_polyline(Point p, const std::vector<Point>& polyline) {
    if (polyline.size() == 1) {
        return std::hypot(p.x - polyline[0].x, p.y - polyline[0].y);
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        best = std::min(best, distance_to_segment(p, polyline[i], polyline[i + 1]));
    }
    return best;
}

// The distance both ways between the curve, sampled densely, and the polyline: every curve
// sample is near the polyline, and every polyline vertex near the dense curve.
template <typename Curve>
double flattening_error(Curve curve, const std::vector<Point>& polyline, int samples = 3000) {
    std::vector<Point> dense;
    for (int i = 0; i <= samples; ++i) {
        dense.push_back(curve(static_cast<double>(i) / samples));
    }
    double error = 0.0;
    for (Point p : dense) {
        error = std::max(error, distance_to_polyline(p, polyline));
    }
    for (Point p : polyline) {
        error = std::max(error, distance_to_polyline(p, dense));
    }
    return error;
}

constexpr double rounding = 1e-9;

} // namespace

TEST_CASE("A degree-1 Bézier curve flattens to its segment") {
    std::vector<Point> out;
    flatten_bezier(std::vector<Point>{{1.5, 2.5}, {100.25, -30}}, default_flatness, out);
    CHECK(out == std::vector<Point>{{1.5, 2.5}, {100.25, -30}});
}

TEST_CASE("A degree-0 Bézier curve is its one point; no control points, nothing") {
    std::vector<Point> out{{9, 9}};
    flatten_bezier(std::vector<Point>{{3, 4}}, default_flatness, out);
    CHECK(out == std::vector<Point>{{3, 4}});
    flatten_bezier(std::vector<Point>{}, default_flatness, out);
    CHECK(out.empty());
}

TEST_CASE("A Bézier curve with collinear control points flattens to its chord") {
    std::vector<Point> out;
    flatten_bezier(std::vector<Point>{{0, 0}, {10, 10}, {20, 20}, {30, 30}}, default_flatness, out);
    CHECK(out == std::vector<Point>{{0, 0}, {30, 30}});
}

TEST_CASE("Flattened Bézier curves start and end at the end control points and stay within a "
          "quarter pixel of the Bernstein form") {
    const std::uint64_t seed = 20240601;
    Random random{seed};
    std::vector<Point> out;
    for (int trial = 0; trial < 60; ++trial) {
        CAPTURE(seed, trial);
        const std::size_t count = 2 + random.next() % 7; // degree 1 .. 7
        std::vector<Point> control(count);
        for (Point& p : control) {
            p = random.point(trial % 3 == 0 ? 1500.0 : 200.0);
        }
        flatten_bezier(control, default_flatness, out);
        REQUIRE(out.size() >= 2);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
        const double error = flattening_error([&](double t) { return bernstein(control, t); }, out);
        CAPTURE(count, out.size(), error);
        CHECK(error <= 0.25 + rounding);
    }
}

TEST_CASE("A smaller tolerance gives a closer polyline with more points") {
    const std::vector<Point> control = {{0, 0}, {300, 800}, {700, -400}, {1000, 300}};
    std::vector<Point> coarse;
    std::vector<Point> fine;
    flatten_bezier(control, 4.0, coarse);
    flatten_bezier(control, 0.05, fine);
    CHECK(fine.size() > coarse.size());
    const auto curve = [&](double t) {
        return bernstein(control, t);
    };
    CHECK(flattening_error(curve, coarse) <= 4.0 + rounding);
    CHECK(flattening_error(curve, fine) <= 0.05 + rounding);
}

TEST_CASE("A B-spline of order 2 is its control polygon") {
    const std::vector<Point> control = {{0, 0}, {10, 5}, {3, 20}, {40, 7}, {41, 8}};
    std::vector<Point> out;
    flatten_bspline(2, control, default_flatness, out);
    CHECK(out == control);
}

TEST_CASE("A B-spline whose order is the number of control points is their Bézier curve") {
    const std::vector<Point> control = {{0, 0}, {100, 300}, {400, 350}, {500, 20}, {250, -90}};
    std::vector<Point> spline;
    std::vector<Point> bezier;
    flatten_bspline(5, control, default_flatness, spline);
    flatten_bezier(control, default_flatness, bezier);
    CHECK(spline == bezier);
}

TEST_CASE("Flattened B-splines start at P0, end at Pn and stay within a quarter pixel of the "
          "Cox-de Boor form") {
    const std::uint64_t seed = 424242;
    Random random{seed};
    std::vector<Point> out;
    for (int trial = 0; trial < 60; ++trial) {
        CAPTURE(seed, trial);
        const int order = 2 + static_cast<int>(random.next() % 5); // 2 .. 6
        const std::size_t count =
            static_cast<std::size_t>(order) + random.next() % 8; // order .. order + 7
        std::vector<Point> control(count);
        for (Point& p : control) {
            p = random.point(trial % 3 == 0 ? 1500.0 : 300.0);
        }
        flatten_bspline(order, control, default_flatness, out);
        REQUIRE(out.size() >= 2);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
        // The samples include the knots, where an order-2 spline has its corners.
        const int spans = static_cast<int>(count) - order + 1;
        const double error = flattening_error([&](double s) { return bspline(order, control, s); },
                                              out, 200 * spans);
        CAPTURE(order, count, out.size(), error);
        CHECK(error <= 0.25 + rounding);
    }
}

TEST_CASE("A B-spline of invalid order gives nothing") {
    const std::vector<Point> control = {{0, 0}, {1, 1}, {2, 0}};
    std::vector<Point> out{{1, 1}};
    flatten_bspline(1, control, default_flatness, out); // order 1: isolated points
    CHECK(out.empty());
    flatten_bspline(0, control, default_flatness, out);
    CHECK(out.empty());
    flatten_bspline(-3, control, default_flatness, out);
    CHECK(out.empty());
    flatten_bspline(4, control, default_flatness, out); // K > n + 1
    CHECK(out.empty());
    flatten_bspline(3, control, default_flatness, out); // K = n + 1 is fine
    CHECK(out.size() >= 2);
}

TEST_CASE("A flattened Hermite curve goes from P0 to P1 within a quarter pixel of the Hermite "
          "basis form") {
    const std::uint64_t seed = 99;
    Random random{seed};
    std::vector<Point> out;
    for (int trial = 0; trial < 60; ++trial) {
        CAPTURE(seed, trial);
        const Point p0 = random.point(800);
        const Point p1 = random.point(800);
        const Point t0{random.uniform(-2000, 2000), random.uniform(-2000, 2000)};
        const Point t1{random.uniform(-2000, 2000), random.uniform(-2000, 2000)};
        flatten_hermite(p0, p1, t0, t1, default_flatness, out);
        REQUIRE(out.size() >= 2);
        CHECK(out.front() == p0);
        CHECK(out.back() == p1);
        const double error =
            flattening_error([&](double u) { return hermite(p0, p1, t0, t1, u); }, out);
        CHECK(error <= 0.25 + rounding);
    }
}

TEST_CASE("A Hermite curve with tangents P1 - P0 at both ends is the segment") {
    std::vector<Point> out;
    flatten_hermite({0, 0}, {30, 60}, {30, 60}, {30, 60}, default_flatness, out);
    CHECK(out == std::vector<Point>{{0, 0}, {30, 60}});
}

TEST_CASE("Flattening after an affine map stays within tolerance of the mapped curve") {
    // The interpreter maps control points (and Hermite tangents, as vectors) to device space
    // and flattens there; that is right because affine maps commute with these curves.
    const auto map = df::Transform2D::rotate(30)
                         .then(df::Transform2D::shear(0.4, 0.1))
                         .then(df::Transform2D::scale(2.5, -1.5))
                         .then(df::Transform2D::translate(300, 900));
    const std::vector<Point> control = {{0, 0}, {100, 300}, {250, -100}, {400, 120}, {500, 0}};
    std::vector<Point> mapped;
    for (Point p : control) {
        mapped.push_back(map.apply(p));
    }
    std::vector<Point> out;
    flatten_bezier(mapped, default_flatness, out);
    CHECK(flattening_error([&](double t) { return map.apply(bernstein(control, t)); }, out) <=
          0.25 + rounding);
    flatten_bspline(4, mapped, default_flatness, out);
    CHECK(flattening_error([&](double s) { return map.apply(bspline(4, control, s)); }, out,
                           1000) <= 0.25 + rounding);
    const Point p0{10, 20};
    const Point p1{200, -50};
    const Point t0{300, 400};
    const Point t1{-100, 250};
    flatten_hermite(map.apply(p0), map.apply(p1), map.apply_vector(t0), map.apply_vector(t1),
                    default_flatness, out);
    CHECK(flattening_error([&](double u) { return map.apply(hermite(p0, p1, t0, t1, u)); }, out) <=
          0.25 + rounding);
}

TEST_CASE("Non-finite control points or a bad tolerance give no output") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Point> out{{1, 1}};
    flatten_bezier(std::vector<Point>{{0, 0}, {nan, 1}, {2, 2}}, default_flatness, out);
    CHECK(out.empty());
    flatten_bezier(std::vector<Point>{{0, 0}, {1, inf}, {2, 2}}, default_flatness, out);
    CHECK(out.empty());
    flatten_bspline(3, std::vector<Point>{{0, 0}, {1, 1}, {-inf, 2}, {3, 3}}, default_flatness,
                    out);
    CHECK(out.empty());
    flatten_hermite({0, 0}, {1, 1}, {nan, 0}, {0, 0}, default_flatness, out);
    CHECK(out.empty());
    flatten_hermite({0, 0}, {inf, 1}, {0, 0}, {0, 0}, default_flatness, out);
    CHECK(out.empty());
    // Finite input whose Bézier control point P0 + T0/3 overflows to infinity.
    flatten_hermite({1.5e308, 0}, {0, 0}, {1.7e308, 0}, {0, 0}, default_flatness, out);
    CHECK(out.empty());
    const std::vector<Point> control = {{0, 0}, {5, 9}, {9, 0}};
    for (double tolerance : {0.0, -1.0, nan}) {
        flatten_bezier(control, tolerance, out);
        CHECK(out.empty());
        flatten_bspline(3, control, tolerance, out);
        CHECK(out.empty());
    }
    flatten_bezier(control, inf, out); // any polyline is close enough: the chord
    CHECK(out == std::vector<Point>{{0, 0}, {9, 0}});
}

TEST_CASE("Flattening hostile curves does bounded work and still ends at the end point") {
    using df::raster::max_flattened_points;
    using df::raster::max_subdivision_depth;
    std::vector<Point> out;
    SECTION("a cubic spanning 1e12 pixels stops at the depth limit") {
        const std::vector<Point> control = {{-1e12, 0}, {0, 1e12}, {1e12, -1e12}, {2e12, 0}};
        flatten_bezier(control, default_flatness, out);
        CHECK(out.size() <= (std::size_t{1} << max_subdivision_depth) + 1);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
    }
    SECTION("control points near the largest double do not overflow into NaN") {
        const double big = std::numeric_limits<double>::max();
        const std::vector<Point> control = {{-big, -big}, {big, big}, {-big, big}, {big, -big}};
        flatten_bezier(control, default_flatness, out);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
        for (Point p : out) {
            REQUIRE(std::isfinite(p.x));
            REQUIRE(std::isfinite(p.y));
        }
    }
    SECTION("a Bézier curve of degree 20,000 is too costly to split: its chord") {
        std::vector<Point> control(20001);
        for (std::size_t i = 0; i < control.size(); ++i) {
            control[i] = {static_cast<double>(i), i % 2 == 0 ? 0.0 : 100.0};
        }
        flatten_bezier(control, default_flatness, out);
        CHECK(out == std::vector<Point>{control.front(), control.back()});
    }
    SECTION("a Bézier curve of degree 2,000 is split as far as the work budget allows") {
        std::vector<Point> control(2001);
        for (std::size_t i = 0; i < control.size(); ++i) {
            control[i] = {static_cast<double>(i), i % 2 == 0 ? 0.0 : 100.0};
        }
        flatten_bezier(control, default_flatness, out);
        CHECK(out.size() > 2);
        CHECK(out.size() < 100);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
    }
    SECTION("a B-spline of order 20,001 costs too much to convert: nothing") {
        std::vector<Point> control(20001);
        for (std::size_t i = 0; i < control.size(); ++i) {
            control[i] = {static_cast<double>(i), 0.0};
        }
        flatten_bspline(20001, control, default_flatness, out);
        CHECK(out.empty());
    }
    SECTION("a cubic B-spline over 100,000 wild control points hits the output cap") {
        const std::size_t count = 100000;
        std::vector<Point> control(count);
        for (std::size_t i = 0; i < count; ++i) {
            control[i] = {static_cast<double>(i) * 1e4, i % 2 == 0 ? -1e7 : 1e7};
        }
        flatten_bspline(4, control, default_flatness, out);
        const std::size_t spans = count - 4 + 1;
        CHECK(out.size() >= max_flattened_points);
        CHECK(out.size() <= max_flattened_points + spans + max_subdivision_depth + 1);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
    }
    SECTION("a tame cubic B-spline over 100,000 control points is flattened whole") {
        const std::size_t count = 100000;
        std::vector<Point> control(count);
        for (std::size_t i = 0; i < count; ++i) {
            control[i] = {static_cast<double>(i) * 0.05, i % 2 == 0 ? 0.0 : 0.5};
        }
        flatten_bspline(4, control, default_flatness, out);
        CHECK(out.size() < max_flattened_points);
        CHECK(out.front() == control.front());
        CHECK(out.back() == control.back());
    }
}
