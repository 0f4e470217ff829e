// Tests of the window-to-viewport transformation (df::window_to_viewport).
#include <df/viewing.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using Random = df_test::SplitMix64;

} // namespace

// The seeds give the method but no numbers (seed 004: VT = T·S·T1; seed 003: xv = xvmin +
// (xw - xwmin) sx, yv = yvmin + (yw - ywmin) sy). An example whose numbers are exact in binary:
// window (10, 20)-(50, 60), viewport (100, 200)-(300, 300): sx = 200/40 = 5, sy = 100/40 = 2.5.
TEST_CASE("Window to viewport: the seeds' T·S·T1 with sx = 5, sy = 2.5 gives the exact matrix") {
    const auto vt = df::window_to_viewport({10, 20, 50, 60}, {100, 200, 300, 300});
    REQUIRE(vt);
    // x' = 5 x + (100 - 5·10), y' = 2.5 y + (200 - 2.5·20)
    CHECK(*vt == df::Transform2D::matrix(5, 0, 50, 0, 2.5, 150));
    // The same product built from the seed's three matrices in the order they apply.
    const auto t = df::Transform2D::translate(-10, -20);
    const auto s = df::Transform2D::scale(5, 2.5);
    const auto t1 = df::Transform2D::translate(100, 200);
    CHECK(*vt == t.then(s).then(t1));
    // Seed 003, equations (3) and (4): xv = 100 + (30 - 10)·5 = 200, yv = 200 + (40 - 20)·2.5 =
    // 250.
    CHECK(vt->apply({30, 40}) == df::Point{200, 250});
    CHECK(vt->apply({10, 20}) == df::Point{100, 200});
    CHECK(vt->apply({50, 60}) == df::Point{300, 300});
    CHECK(vt->apply({10, 60}) == df::Point{100, 300});
}

TEST_CASE("Window to viewport: the default window and viewport (the frame) give the identity") {
    const df::View view;
    const auto vt = df::window_to_viewport(view.window_or_frame(), view.viewport_or_frame());
    REQUIRE(vt);
    CHECK(vt->is_identity());
}

TEST_CASE("Window to viewport: a window with ymin > ymax flips y (y-down screen coordinates)") {
    // World y = 0 is the top of an 800x600 frame, y = 600 its bottom.
    const auto vt = df::window_to_viewport({0, 600, 800, 0}, {0, 0, 800, 600});
    REQUIRE(vt);
    CHECK(*vt == df::Transform2D::matrix(1, 0, 0, 0, -1, 600));
    CHECK(vt->apply({0, 0}) == df::Point{0, 600});
    CHECK(vt->apply({800, 600}) == df::Point{800, 0});
    CHECK(vt->apply({100, 50}) == df::Point{100, 550});
}

TEST_CASE("Window to viewport: a window with xmin > xmax flips x") {
    const auto vt = df::window_to_viewport({4, 0, 0, 2}, {0, 0, 8, 4});
    REQUIRE(vt);
    CHECK(*vt == df::Transform2D::matrix(-2, 0, 8, 0, 2, 0));
    CHECK(vt->apply({4, 0}) == df::Point{0, 0});
    CHECK(vt->apply({0, 2}) == df::Point{8, 4});
    CHECK(vt->determinant() < 0);
}

TEST_CASE("Window to viewport: a degenerate or non-finite window gives nothing") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const df::Box viewport{0, 0, 100, 100};
    CHECK_FALSE(df::window_to_viewport({1, 1, 1, 5}, viewport)); // zero width
    CHECK_FALSE(df::window_to_viewport({1, 5, 3, 5}, viewport)); // zero height
    CHECK_FALSE(df::window_to_viewport({0, 0, 0, 0}, viewport));
    CHECK_FALSE(df::window_to_viewport({nan, 0, 1, 1}, viewport));
    CHECK_FALSE(df::window_to_viewport({0, 0, inf, 1}, viewport));
    CHECK_FALSE(df::window_to_viewport({0, 0, 1, 1}, {0, nan, 1, 1}));
    CHECK_FALSE(df::window_to_viewport({0, 0, 1, 1}, {0, 0, -inf, 1}));
    // Finite but the scale overflows.
    CHECK_FALSE(df::window_to_viewport({0, 0, 1e-300, 1}, {0, 0, 1e300, 1}));
}

TEST_CASE("Window to viewport: a viewport of zero size is a (singular) map onto its corner") {
    const auto vt = df::window_to_viewport({0, 0, 10, 10}, {5, 7, 5, 7});
    REQUIRE(vt);
    CHECK(vt->apply({3, 9}) == df::Point{5, 7});
    CHECK_FALSE(vt->inverse());
}

TEST_CASE("Window to viewport: random windows agree with the seed's formula and the inverse "
          "maps the viewport back onto the window") {
    const std::uint64_t seed = 20240601;
    Random random{seed};
    for (int trial = 0; trial < 1000; ++trial) {
        CAPTURE(seed, trial);
        df::Box window{random.uniform(-1e4, 1e4), random.uniform(-1e4, 1e4),
                       random.uniform(-1e4, 1e4), random.uniform(-1e4, 1e4)};
        const df::Box viewport{random.uniform(0, 2000), random.uniform(0, 2000),
                               random.uniform(0, 2000), random.uniform(0, 2000)};
        const auto vt = df::window_to_viewport(window, viewport);
        REQUIRE(vt);
        const auto back = vt->inverse();
        REQUIRE(back);
        const double sx = (viewport.xmax - viewport.xmin) / (window.xmax - window.xmin);
        const double sy = (viewport.ymax - viewport.ymin) / (window.ymax - window.ymin);
        for (int k = 0; k < 10; ++k) {
            const df::Point w{random.uniform(-2e4, 2e4), random.uniform(-2e4, 2e4)};
            const df::Point v = vt->apply(w);
            const double scale = 1e-9 * (1.0 + std::fabs(sx) + std::fabs(sy)) * 4e4;
            CHECK(v.x == Approx(viewport.xmin + (w.x - window.xmin) * sx).margin(scale));
            CHECK(v.y == Approx(viewport.ymin + (w.y - window.ymin) * sy).margin(scale));
            const df::Point round_trip = back->apply(v);
            CHECK(round_trip.x == Approx(w.x).margin(1e-6));
            CHECK(round_trip.y == Approx(w.y).margin(1e-6));
        }
        const df::Point corner = vt->apply({window.xmax, window.ymax});
        CHECK(corner.x == Approx(viewport.xmax).margin(1e-9));
        CHECK(corner.y == Approx(viewport.ymax).margin(1e-9));
    }
}
