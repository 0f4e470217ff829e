// Tests of point clipping (df::clip::point_inside) and the normalised clip rectangle.
#include "clip/point_clip.hpp"

#include <catch2/catch.hpp>

#include <limits>

using df::clip::ClipRect;
using df::clip::point_inside;

TEST_CASE("Point clipping keeps a point that satisfies the seed's four inequalities") {
    const ClipRect window{10, 20, 30, 40};
    CHECK(point_inside(window, {15, 25}));
    CHECK(point_inside(window, {10, 20})); // the boundary is inside
    CHECK(point_inside(window, {30, 40}));
    CHECK(point_inside(window, {10, 40}));
    CHECK(point_inside(window, {30, 30}));
}

TEST_CASE("Point clipping rejects a point that fails any one inequality") {
    const ClipRect window{10, 20, 30, 40};
    CHECK_FALSE(point_inside(window, {30.000001, 30})); // x <= xmax fails
    CHECK_FALSE(point_inside(window, {9.999999, 30}));  // x >= xmin fails
    CHECK_FALSE(point_inside(window, {20, 40.000001})); // y <= ymax fails
    CHECK_FALSE(point_inside(window, {20, 19.999999})); // y >= ymin fails
    CHECK_FALSE(point_inside(window, {-1e300, -1e300}));
}

TEST_CASE("Point clipping rejects NaN and infinite coordinates") {
    const ClipRect window{0, 0, 1, 1};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    CHECK_FALSE(point_inside(window, {nan, 0.5}));
    CHECK_FALSE(point_inside(window, {0.5, nan}));
    CHECK_FALSE(point_inside(window, {inf, 0.5}));
    CHECK_FALSE(point_inside(window, {0.5, -inf}));
}

TEST_CASE("A flipped window clips like the unflipped one once normalised") {
    const ClipRect flipped = ClipRect::normalised({30, 40, 10, 20});
    CHECK(flipped == ClipRect{10, 20, 30, 40});
    CHECK(ClipRect::normalised({0, 600, 800, 0}) == ClipRect{0, 0, 800, 600});
    CHECK(point_inside(flipped, {15, 25}));
    CHECK_FALSE(point_inside(flipped, {5, 25}));
}

TEST_CASE("A zero-size window keeps only its one point") {
    const ClipRect window{3, 4, 3, 4};
    CHECK(point_inside(window, {3, 4}));
    CHECK_FALSE(point_inside(window, {3, 4.0000001}));
}
