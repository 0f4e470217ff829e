// Tests of Cohen-Sutherland line clipping: region codes, the three cases, and agreement with a
// parametric (Liang-Barsky) clipper over random segments.
#include "clip/cohen_sutherland.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

using df::Point;
using df::clip::cohen_sutherland;
using df::clip::Rect;
using df::clip::region_code;
using df::clip::Segment;

namespace {

using SplitMix64 = df_test::SplitMix64;

// The plain parametric clipper: the segment a + t·(b - a), t in [0, 1], cut by the four
// half-planes of the rectangle in turn.
std::optional<Segment> liang_barsky(const Segment& s, const Rect& r) {
    const double dx = s.b.x - s.a.x;
    const double dy = s.b.y - s.a.y;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {s.a.x - r.xmin, r.xmax - s.a.x, s.a.y - r.ymin, r.ymax - s.a.y};
    double t0 = 0.0;
    double t1 = 1.0;
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) {
                return std::nullopt;
            }
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0) {
            t0 = std::max(t0, t);
        } else {
            t1 = std::min(t1, t);
        }
        if (t0 > t1) {
            return std::nullopt;
        }
    }
    return Segment{{s.a.x + t0 * dx, s.a.y + t0 * dy}, {s.a.x + t1 * dx, s.a.y + t1 * dy}};
}

double distance(Point p, Point q) {
    return std::hypot(p.x - q.x, p.y - q.y);
}

} // namespace

TEST_CASE("Region codes of the nine regions read TBRL as in the seed's figure") {
    const Rect r{10.0, 10.0, 100.0, 100.0};
    // Rows top to bottom, columns left to right, as the seed draws them.
    CHECK(region_code({0, 150}, r) == 0b1001);
    CHECK(region_code({50, 150}, r) == 0b1000);
    CHECK(region_code({150, 150}, r) == 0b1010);
    CHECK(region_code({0, 50}, r) == 0b0001);
    CHECK(region_code({50, 50}, r) == 0b0000);
    CHECK(region_code({150, 50}, r) == 0b0010);
    CHECK(region_code({0, 0}, r) == 0b0101);
    CHECK(region_code({50, 0}, r) == 0b0100);
    CHECK(region_code({150, 0}, r) == 0b0110);
}

TEST_CASE("Points on the edges of the clip rectangle are inside") {
    const Rect r{10.0, 10.0, 100.0, 100.0};
    CHECK(region_code({10, 10}, r) == 0);
    CHECK(region_code({100, 100}, r) == 0);
    CHECK(region_code({10, 55}, r) == 0);
    CHECK(region_code({55, 100}, r) == 0);
    CHECK(region_code({std::nextafter(10.0, 0.0), 55}, r) == df::clip::region::left);
}

TEST_CASE("A segment with both end points inside is trivially accepted unchanged") {
    const Segment ab{{20.5, 30.25}, {80.0, 90.0}};
    const auto clipped = cohen_sutherland(ab, {10, 10, 100, 100});
    REQUIRE(clipped);
    CHECK(*clipped == ab);
}

TEST_CASE("A segment whose end codes share a bit is trivially rejected") {
    // Codes 1001 and 1000: both above the window.
    CHECK_FALSE(cohen_sutherland({{0, 120}, {50, 150}}, {10, 10, 100, 100}));
    // Codes 0101 and 0110: both below.
    CHECK_FALSE(cohen_sutherland({{0, 0}, {150, 5}}, {10, 10, 100, 100}));
}

TEST_CASE("A segment passing outside a corner is rejected after an intersection step") {
    // Codes 0001 and 1000 share no bit, but the line crosses x = 10 above the window.
    CHECK_FALSE(cohen_sutherland({{-50, 80}, {20, 160}}, {10, 10, 100, 100}));
}

TEST_CASE("A crossing segment is clipped to the boundary points, keeping its orientation") {
    // a = (0, 0) has code 0101: clipped to x = 10 (y = 5, still below), then to y = 10 (x = 20);
    // b = (110, 55) has code 0010: clipped to x = 100 (y = 50).
    const auto clipped = cohen_sutherland({{0, 0}, {110, 55}}, {10, 10, 100, 100});
    REQUIRE(clipped);
    CHECK(clipped->a.x == Approx(20.0));
    CHECK(clipped->a.y == 10.0);
    CHECK(clipped->b.x == 100.0);
    CHECK(clipped->b.y == Approx(50.0));

    const auto reversed = cohen_sutherland({{110, 55}, {0, 0}}, {10, 10, 100, 100});
    REQUIRE(reversed);
    CHECK(reversed->a.x == 100.0);
    CHECK(reversed->b.y == 10.0);
}

TEST_CASE("Cohen-Sutherland rejects non-finite segments and empty rectangles") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Rect r{0, 0, 10, 10};
    CHECK_FALSE(cohen_sutherland({{nan, 5}, {5, 5}}, r));
    CHECK_FALSE(cohen_sutherland({{5, 5}, {5, nan}}, r));
    CHECK_FALSE(cohen_sutherland({{-inf, 5}, {5, 5}}, r));
    CHECK_FALSE(cohen_sutherland({{1, 1}, {2, 2}}, {5, 0, 4, 10}));
}

TEST_CASE("Cohen-Sutherland clips segments with far end points without overflow") {
    const Rect r{-1.0, -1.0, 1.0, 1.0};
    // One end point near: the intersection is as precise as the near end point.
    const auto far = cohen_sutherland({{0.5, 0.25}, {1e300, 0.25}}, r);
    REQUIRE(far);
    CHECK(far->a == Point{0.5, 0.25});
    CHECK(far->b == Point{1.0, 0.25});
    const auto diagonal = cohen_sutherland({{-3, -3}, {1e300, 1e300}}, r);
    REQUIRE(diagonal);
    CHECK(distance(diagonal->a, {-1, -1}) < 1e-9);
    CHECK(distance(diagonal->b, {1, 1}) < 1e-9);
    // Both near ±DBL_MAX: differences overflow; whatever rounding leaves is finite and inside.
    const double big = std::numeric_limits<double>::max();
    for (const Segment s : {Segment{{-big, -big}, {big, big}}, Segment{{-big, big}, {big, -big}},
                            Segment{{-big, 0.5}, {big, 0.5}}}) {
        const auto clipped = cohen_sutherland(s, r);
        if (clipped) {
            CHECK(region_code(clipped->a, r) == 0);
            CHECK(region_code(clipped->b, r) == 0);
            CHECK(std::isfinite(clipped->a.x + clipped->a.y + clipped->b.x + clipped->b.y));
        }
    }
    const auto horizontal = cohen_sutherland({{-big, 0.5}, {big, 0.5}}, r);
    REQUIRE(horizontal);
    CHECK(*horizontal == Segment{{-1, 0.5}, {1, 0.5}});
}

TEST_CASE("Cohen-Sutherland agrees with parametric clipping on random segments") {
    const std::uint64_t seed = 20240601;
    SplitMix64 random{seed};
    int clipped_count = 0;
    for (int i = 0; i < 100000; ++i) {
        // Half the cases on a coarse integer grid, so that end points on edges, horizontal and
        // vertical segments and corner hits are common; half anywhere.
        const bool grid = i % 2 == 0;
        auto coordinate = [&] {
            return grid ? static_cast<double>(random.range(-4, 14)) : random.uniform(-50, 60);
        };
        double x0 = grid ? static_cast<double>(random.range(0, 6)) : random.uniform(-10, 10);
        double y0 = grid ? static_cast<double>(random.range(0, 6)) : random.uniform(-10, 10);
        const Rect r{x0, y0, x0 + (grid ? random.range(0, 6) : random.uniform(0, 30)),
                     y0 + (grid ? random.range(0, 6) : random.uniform(0, 30))};
        const Segment s{{coordinate(), coordinate()}, {coordinate(), coordinate()}};
        CAPTURE(seed, i, s.a.x, s.a.y, s.b.x, s.b.y, r.xmin, r.ymin, r.xmax, r.ymax);
        const auto actual = cohen_sutherland(s, r);
        const auto expected = liang_barsky(s, r);
        const double tolerance = 1e-9;
        if (!actual || !expected) {
            // Rounding may decide a mere touch of a corner either way.
            const auto& present = actual ? actual : expected;
            if (present) {
                CHECK(distance(present->a, present->b) < tolerance);
            }
            continue;
        }
        ++clipped_count;
        CHECK(distance(actual->a, expected->a) < tolerance);
        CHECK(distance(actual->b, expected->b) < tolerance);
        CHECK(region_code(actual->a, r) == 0);
        CHECK(region_code(actual->b, r) == 0);
        if (region_code(s.a, r) == 0) {
            CHECK(actual->a == s.a);
        }
        if (region_code(s.b, r) == 0) {
            CHECK(actual->b == s.b);
        }
    }
    CHECK(clipped_count > 20000);
}
