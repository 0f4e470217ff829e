// Tests of Sutherland-Hodgman polygon clipping (df::clip::clip_polygon and its single-edge step).
#include "clip/sutherland_hodgman.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using df::Point;
using df::clip::ClippedPolygon;
using df::clip::ClipRect;
using df::clip::EdgeCase;
using df::clip::EdgeOrigin;
using df::clip::WindowEdge;

namespace {

constexpr EdgeOrigin O = EdgeOrigin::Original;
constexpr EdgeOrigin B = EdgeOrigin::Boundary;

using Random = df_test::SplitMix64;

double signed_area(const std::vector<Point>& p) {
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Point a = p[i];
        const Point b = p[(i + 1) % p.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return twice / 2.0;
}

// The oracle: ∫ over the window of the polygon's winding number, computed without clipping.
// On a horizontal line y the integral across the window is L(y) = Σ over the edges crossing
// the line of ±(clamp(x_cross) - xmin) (+ for upward edges), because the winding number at x
// is the sum of the signs of the crossings to its right. L is linear between the heights of the
// vertices and of the points where edges cross x = xmin or x = xmax, so the midpoint rule on
// those intervals is exact.
double winding_area_in_window(const std::vector<Point>& polygon, const ClipRect& w) {
    const std::size_t n = polygon.size();
    std::vector<double> heights = {w.ymin, w.ymax};
    for (std::size_t i = 0; i < n; ++i) {
        const Point a = polygon[i];
        const Point b = polygon[(i + 1) % n];
        heights.push_back(a.y);
        for (double x : {w.xmin, w.xmax}) {
            if ((a.x - x) * (b.x - x) < 0) {
                heights.push_back(a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x));
            }
        }
    }
    for (double& h : heights) {
        h = std::clamp(h, w.ymin, w.ymax);
    }
    std::sort(heights.begin(), heights.end());
    double area = 0.0;
    for (std::size_t k = 0; k + 1 < heights.size(); ++k) {
        const double dy = heights[k + 1] - heights[k];
        if (dy <= 0) {
            continue;
        }
        const double y = 0.5 * (heights[k] + heights[k + 1]);
        double length = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Point a = polygon[i];
            const Point b = polygon[(i + 1) % n];
            const bool up = a.y <= y && y < b.y;
            const bool down = b.y <= y && y < a.y;
            if (!up && !down) {
                continue;
            }
            const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            const double inside = std::clamp(x, w.xmin, w.xmax) - w.xmin;
            length += up ? inside : -inside;
        }
        area += dy * length;
    }
    return area;
}

bool in_window(const ClipRect& w, Point p) {
    return p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax;
}

// Distance from p to the line through a and b, relative to the length of a-b.
bool on_segment(Point p, Point a, Point b, double tolerance) {
    const double vx = b.x - a.x;
    const double vy = b.y - a.y;
    const double length = std::hypot(vx, vy);
    if (length == 0) {
        return std::hypot(p.x - a.x, p.y - a.y) <= tolerance;
    }
    const double along = ((p.x - a.x) * vx + (p.y - a.y) * vy) / length;
    const double across = ((p.x - a.x) * vy - (p.y - a.y) * vx) / length;
    return std::fabs(across) <= tolerance && along >= -tolerance && along <= length + tolerance;
}

bool on_window_side(Point a, Point b, const ClipRect& w) {
    return (a.x == w.xmin && b.x == w.xmin) || (a.x == w.xmax && b.x == w.xmax) ||
           (a.y == w.ymin && b.y == w.ymin) || (a.y == w.ymax && b.y == w.ymax);
}

// Every output edge marked Original lies on an edge of the input polygon; every Boundary edge
// lies along one side of the window.
void check_origins(const ClippedPolygon& out, const std::vector<Point>& polygon, const ClipRect& w,
                   double tolerance) {
    REQUIRE(out.points.size() == out.edge_origin.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const Point a = out.points[i];
        const Point b = out.points[(i + 1) % out.size()];
        CAPTURE(i, a.x, a.y, b.x, b.y);
        if (out.edge_origin[i] == EdgeOrigin::Boundary) {
            CHECK(on_window_side(a, b, w));
            continue;
        }
        bool found = false;
        for (std::size_t k = 0; k < polygon.size() && !found; ++k) {
            const Point p = polygon[k];
            const Point q = polygon[(k + 1) % polygon.size()];
            found = on_segment(a, p, q, tolerance) && on_segment(b, p, q, tolerance);
        }
        CHECK(found);
    }
}

} // namespace

TEST_CASE("Sutherland-Hodgman's four cases against the left edge output 0, 1 or 2 points") {
    const ClipRect window{0, 0, 10, 10};
    std::array<Point, 2> out{};
    // out -> in: the intersection, then the second (inside) vertex.
    CHECK(df::clip::classify(WindowEdge::Left, window, {-2, 2}, {2, 6}) == EdgeCase::OutToIn);
    REQUIRE(df::clip::clip_edge_step(WindowEdge::Left, window, {-2, 2}, {2, 6}, out) == 2);
    CHECK(out[0] == Point{0, 4});
    CHECK(out[1] == Point{2, 6});
    // in -> in: the second vertex.
    CHECK(df::clip::classify(WindowEdge::Left, window, {1, 1}, {5, 20}) == EdgeCase::InToIn);
    REQUIRE(df::clip::clip_edge_step(WindowEdge::Left, window, {1, 1}, {5, 20}, out) == 1);
    CHECK(out[0] == Point{5, 20});
    // in -> out: the intersection only.
    CHECK(df::clip::classify(WindowEdge::Left, window, {2, 6}, {-2, 2}) == EdgeCase::InToOut);
    REQUIRE(df::clip::clip_edge_step(WindowEdge::Left, window, {2, 6}, {-2, 2}, out) == 1);
    CHECK(out[0] == Point{0, 4});
    // out -> out: nothing.
    CHECK(df::clip::classify(WindowEdge::Left, window, {-1, 0}, {-5, 50}) == EdgeCase::OutToOut);
    CHECK(df::clip::clip_edge_step(WindowEdge::Left, window, {-1, 0}, {-5, 50}, out) == 0);
}

TEST_CASE("Sutherland-Hodgman's inside test per window edge counts the boundary as inside") {
    const ClipRect window{0, 0, 10, 10};
    using df::clip::inside;
    CHECK(inside(WindowEdge::Left, window, {0, 50}));
    CHECK_FALSE(inside(WindowEdge::Left, window, {-0.5, 5}));
    CHECK(inside(WindowEdge::Right, window, {10, -50}));
    CHECK_FALSE(inside(WindowEdge::Right, window, {10.5, 5}));
    CHECK(inside(WindowEdge::Bottom, window, {50, 0}));
    CHECK_FALSE(inside(WindowEdge::Bottom, window, {5, -0.5}));
    CHECK(inside(WindowEdge::Top, window, {-50, 10}));
    CHECK_FALSE(inside(WindowEdge::Top, window, {5, 10.5}));
    CHECK_FALSE(inside(WindowEdge::Left, window, {std::numeric_limits<double>::quiet_NaN(), 5}));
}

TEST_CASE("Sutherland-Hodgman intersections are the seed's formulas, on the boundary exactly, "
          "and the same in both directions") {
    const ClipRect window{0, 0, 10, 10};
    using df::clip::intersection;
    // Seed 002: left IY = slope (xmin - x1) + y1; top IX = x1 + (ymax - y1) / slope.
    CHECK(intersection(WindowEdge::Left, window, {-2, 2}, {2, 6}) == Point{0, 4});
    CHECK(intersection(WindowEdge::Right, window, {8, 0}, {12, 2}) == Point{10, 1});
    CHECK(intersection(WindowEdge::Top, window, {2, 8}, {6, 12}) == Point{4, 10});
    CHECK(intersection(WindowEdge::Bottom, window, {3, 1}, {5, -3}) == Point{3.5, 0});
    const std::uint64_t seed = 7;
    Random random{seed};
    for (int trial = 0; trial < 2000; ++trial) {
        CAPTURE(seed, trial);
        const Point a{random.uniform(0, 4), random.uniform(-1e6, 1e6)};
        const Point b{random.uniform(-1e9, 0) - 1e-3, random.uniform(-1e6, 1e6)};
        const Point i = intersection(WindowEdge::Left, window, a, b);
        CHECK(i.x == 0.0);
        CHECK(i.y >= std::min(a.y, b.y));
        CHECK(i.y <= std::max(a.y, b.y));
        CHECK(intersection(WindowEdge::Left, window, b, a) == i);
    }
}

TEST_CASE("Sutherland-Hodgman keeps a polygon inside the window as it is") {
    const std::vector<Point> polygon = {{1, 1}, {9, 2}, {5, 9}, {2, 6}};
    const auto out = df::clip::clip_polygon(polygon, {0, 0, 10, 10});
    CHECK(out.points == polygon);
    CHECK(out.edge_origin == std::vector<EdgeOrigin>(4, O));
}

TEST_CASE("Sutherland-Hodgman gives nothing for a polygon outside the window") {
    CHECK(df::clip::clip_polygon(std::vector<Point>{{11, 1}, {19, 2}, {15, 9}}, {0, 0, 10, 10})
              .points.empty());
    // Around a corner: its bounding box overlaps the window, the left pass keeps a piece, the
    // top pass removes it.
    CHECK(df::clip::clip_polygon(std::vector<Point>{{-6, 5}, {5, 16}, {-6, 16}}, {0, 0, 10, 10})
              .points.empty());
}

TEST_CASE("Sutherland-Hodgman cuts a triangle crossing the right edge into a quadrilateral") {
    // (2,2) -> (18,2) leaves at (10,2); (18,2) -> (2,10) comes back at (10,6). The output
    // starts where the pass starts: the edge from the last vertex to the first, (2,10) -> (2,2).
    const std::vector<Point> triangle = {{2, 2}, {18, 2}, {2, 10}};
    const auto out = df::clip::clip_polygon(triangle, {0, 0, 10, 10});
    CHECK(out.points == std::vector<Point>{{2, 2}, {10, 2}, {10, 6}, {2, 10}});
    CHECK(out.edge_origin == std::vector<EdgeOrigin>{O, B, O, O});
}

TEST_CASE("Sutherland-Hodgman clips a concave polygon into one polygon joined along the window") {
    // An arch: two legs x in [1,3] and [7,9] from y = 5 up to a bar at y in [12,15], above the
    // window's top (y = 10). Clipped, it is the two legs, output as one polygon whose pieces
    // are joined by two Boundary edges along y = 10 that run over each other between x = 3
    // and x = 7.
    const std::vector<Point> arch = {{1, 5}, {3, 5}, {3, 12}, {7, 12},
                                     {7, 5}, {9, 5}, {9, 15}, {1, 15}};
    const ClipRect window{0, 0, 10, 10};
    const auto out = df::clip::clip_polygon(arch, window);
    CHECK(out.points ==
          std::vector<Point>{{1, 10}, {1, 5}, {3, 5}, {3, 10}, {7, 10}, {7, 5}, {9, 5}, {9, 10}});
    CHECK(out.edge_origin == std::vector<EdgeOrigin>{O, O, O, B, O, O, O, B});
    CHECK(signed_area(out.points) == 20.0); // 2 × (2 × 5)
    check_origins(out, arch, window, 1e-12);
}

TEST_CASE("Sutherland-Hodgman clips a polygon around the window to the window, all Boundary") {
    const std::vector<Point> square = {{-10, -10}, {20, -10}, {20, 20}, {-10, 20}};
    const ClipRect window{0, 0, 10, 10};
    const auto out = df::clip::clip_polygon(square, window);
    REQUIRE(out.size() == 4);
    CHECK(out.edge_origin == std::vector<EdgeOrigin>(4, B));
    CHECK(signed_area(out.points) == 100.0);
    for (Point p : out.points) {
        CHECK((p.x == 0 || p.x == 10));
        CHECK((p.y == 0 || p.y == 10));
    }
}

TEST_CASE("Sutherland-Hodgman keeps an input edge lying on the window boundary Original") {
    const std::vector<Point> polygon = {{0, 2}, {0, 8}, {-5, 5}};
    const auto out = df::clip::clip_polygon(polygon, {0, 0, 10, 10});
    // Only the edge on x = 0 survives: a degenerate polygon with no area.
    REQUIRE(out.size() == 2);
    CHECK(out.edge_origin[0] == O);
    CHECK(signed_area(out.points) == 0.0);
}

TEST_CASE("Sutherland-Hodgman merges repeated points and handles degenerate polygons") {
    const ClipRect window{0, 0, 10, 10};
    CHECK(df::clip::clip_polygon(std::vector<Point>{}, window).points.empty());
    const auto one = df::clip::clip_polygon(std::vector<Point>{{5, 5}}, window);
    CHECK(one.points == std::vector<Point>{{5, 5}});
    CHECK(one.edge_origin.size() == 1);
    const auto repeated =
        df::clip::clip_polygon(std::vector<Point>{{1, 1}, {1, 1}, {5, 1}, {5, 5}, {1, 1}}, window);
    CHECK(repeated.points == std::vector<Point>{{1, 1}, {5, 1}, {5, 5}});
    // Collinear points crossing the window: a segment along y = x, clipped to the window.
    const std::vector<Point> line = {{-5, -5}, {0, 0}, {15, 15}};
    const auto cut = df::clip::clip_polygon(line, window);
    CHECK(signed_area(cut.points) == 0.0);
    for (Point p : cut.points) {
        CHECK(p.x == p.y);
        CHECK(in_window(window, p));
    }
}

TEST_CASE("Sutherland-Hodgman gives nothing for non-finite vertices or window") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const ClipRect window{0, 0, 10, 10};
    CHECK(df::clip::clip_polygon(std::vector<Point>{{1, 1}, {nan, 5}, {5, 5}}, window)
              .points.empty());
    CHECK(df::clip::clip_polygon(std::vector<Point>{{1, 1}, {inf, 5}, {5, 5}}, window)
              .points.empty());
    CHECK(df::clip::clip_polygon(std::vector<Point>{{1, 1}, {9, 5}, {5, 5}}, {0, 0, inf, 10})
              .points.empty());
}

TEST_CASE("Sutherland-Hodgman clips polygons with huge coordinates exactly onto the window") {
    const ClipRect window{-960, -540, 960, 540};
    const std::vector<Point> triangle = {{-1e12, -1e12}, {1e12, -1e12}, {0, 1e12}};
    const auto out = df::clip::clip_polygon(triangle, window);
    REQUIRE(out.size() == 4);
    CHECK(signed_area(out.points) == Approx(1920.0 * 1080.0).epsilon(1e-12));
    CHECK(out.edge_origin == std::vector<EdgeOrigin>(4, B));
    // A thin sliver from far away: its cut points are within the window.
    const std::vector<Point> sliver = {{-1e12, 0}, {1e12, 1}, {1e12, 3}};
    const auto cut = df::clip::clip_polygon(sliver, window);
    CHECK(cut.size() >= 3);
    for (Point p : cut.points) {
        CHECK(in_window(window, p));
    }
    CHECK(signed_area(cut.points) == Approx(winding_area_in_window(sliver, window)).epsilon(1e-5));
}

TEST_CASE("Sutherland-Hodgman of random polygons: the signed area is the window integral of the "
          "winding number, the points lie in the window, the edges keep their origin") {
    const std::uint64_t seed = 20240601;
    Random random{seed};
    ClippedPolygon out;
    ClippedPolygon scratch;
    for (int trial = 0; trial < 3000; ++trial) {
        CAPTURE(seed, trial);
        const ClipRect window{random.uniform(-50, 50), random.uniform(-50, 50),
                              random.uniform(60, 150), random.uniform(60, 150)};
        const std::size_t n = 3 + random.next() % 12;
        std::vector<Point> polygon(n);
        if (trial % 2 == 0) {
            // Self-intersecting, as in workload W3.
            for (Point& p : polygon) {
                p = {random.uniform(-100, 200), random.uniform(-100, 200)};
            }
        } else {
            // Simple and usually concave: a star-shaped polygon around a centre.
            const Point centre{random.uniform(-50, 150), random.uniform(-50, 150)};
            for (std::size_t i = 0; i < n; ++i) {
                const double angle =
                    6.283185307179586 * static_cast<double>(i) / static_cast<double>(n);
                const double radius = random.uniform(5, 150);
                polygon[i] = {centre.x + radius * std::cos(angle),
                              centre.y + radius * std::sin(angle)};
            }
        }
        if (trial % 7 == 0) {
            // Vertices on the window's sides and corners.
            polygon[0] = {window.xmin, polygon[0].y};
            polygon[1] = {window.xmax, window.ymin};
        }
        df::clip::clip_polygon(polygon, window, out, scratch);
        REQUIRE(out.points.size() == out.edge_origin.size());
        for (Point p : out.points) {
            REQUIRE(in_window(window, p));
        }
        const double expected = winding_area_in_window(polygon, window);
        CHECK(signed_area(out.points) == Approx(expected).margin(1e-9 * 300 * 300));
        check_origins(out, polygon, window, 1e-9);
    }
}

TEST_CASE("Sutherland-Hodgman clips 100,000-vertex polygons") {
    const std::size_t n = 100000;
    const double two_pi = 6.283185307179586;
    SECTION("a star with 50,000 spikes centred on a corner of the window") {
        std::vector<Point> star(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double angle = two_pi * static_cast<double>(i) / static_cast<double>(n);
            const double radius = i % 2 == 0 ? 100.0 : 30.0;
            star[i] = {radius * std::cos(angle), radius * std::sin(angle)};
        }
        const ClipRect window{0, 0, 50, 50};
        const auto out = df::clip::clip_polygon(star, window);
        // A quarter of the spikes cross the window, each cut twice.
        CHECK(out.size() > n / 4);
        CHECK(out.size() < n / 2);
        for (Point p : out.points) {
            REQUIRE(in_window(window, p));
        }
    }
    SECTION("a regular polygon (nearly a circle) cut by all four edges") {
        const double r = 1000.0;
        std::vector<Point> circle(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double angle = two_pi * static_cast<double>(i) / static_cast<double>(n);
            circle[i] = {r * std::cos(angle), r * std::sin(angle)};
        }
        const ClipRect window{-0.8 * r, -0.8 * r, 0.8 * r, 0.8 * r};
        const auto out = df::clip::clip_polygon(circle, window);
        // The circle minus four segments cut off by chords at distance 0.8 r from the centre.
        const double segment = r * r * std::acos(0.8) - 0.8 * r * r * 0.6;
        const double expected = 3.141592653589793 * r * r - 4 * segment;
        // The polygon's area differs from the circle's by a relative (2π/n)²/6.
        CHECK(signed_area(out.points) == Approx(expected).epsilon(1e-8));
        for (Point p : out.points) {
            REQUIRE(in_window(window, p));
        }
        const auto boundary_edges = std::count(out.edge_origin.begin(), out.edge_origin.end(), B);
        CHECK(boundary_edges == 4);
    }
}

TEST_CASE("One Sutherland-Hodgman pass carries the edge origins through") {
    ClippedPolygon input;
    input.points = {{2, 2}, {8, 2}, {8, 8}, {2, 8}};
    input.edge_origin = {O, B, O, O};
    ClippedPolygon out;
    // Against the right edge x <= 5: (8,2)->(8,8) (Boundary) is dropped, the cuts close it.
    df::clip::clip_against_edge(input, WindowEdge::Right, {0, 0, 5, 10}, out);
    CHECK(out.points == std::vector<Point>{{2, 2}, {5, 2}, {5, 8}, {2, 8}});
    CHECK(out.edge_origin == std::vector<EdgeOrigin>{O, B, O, O});
    // Against the left edge x >= 5: the kept part of the Boundary edge stays Boundary.
    df::clip::clip_against_edge(input, WindowEdge::Left, {5, 0, 10, 10}, out);
    CHECK(out.points == std::vector<Point>{{5, 2}, {8, 2}, {8, 8}, {5, 8}});
    CHECK(out.edge_origin == std::vector<EdgeOrigin>{O, B, O, B});
}
