// Tests of the scan-line polygon fill and fill_rect: pixel art, point-in-polygon oracles,
// meshes that must tile exactly, huge coordinates on a guarded buffer.
#include "raster/scanline_fill.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::Point;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::fill_polygon;
using df::raster::fill_rect;
using df::raster::FillRule;
using df::raster::Paint;

namespace {

constexpr Color ink{0xFFFFFFFFu};
constexpr Color paper{0xFF000000u};

using SplitMix64 = df_test::SplitMix64;

using Contour = std::vector<Point>;
using Contours = std::vector<Contour>;

std::vector<std::span<const Point>> views(const Contours& contours) {
    return {contours.begin(), contours.end()};
}

// The picture as text, top row first: '#' for ink, '.' for anything else.
std::string art(const Framebuffer& fb) {
    std::string text;
    for (int r = 0; r < fb.height(); ++r) {
        for (int x = 0; x < fb.width(); ++x) {
            text += fb.at(x, r) == ink.argb ? '#' : '.';
        }
        text += '\n';
    }
    return text;
}

std::string fill_art(int width, int height, const Contours& contours, FillRule rule) {
    Framebuffer fb(width, height, paper);
    Canvas canvas(fb.view());
    const auto spans = views(contours);
    fill_polygon(canvas, spans, rule, Paint::solid(ink));
    return art(fb);
}

double cross(Point o, Point a, Point b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The oracles. An edge is crossed by the row through p where y_low < p.y <= y_high; the
// crossing counts when it is at or left of p. That is the fill's tie rule: a point on a left
// or top edge is in, on a right or bottom edge out.
bool crossing_at_or_left(Point a, Point b, Point p) {
    const Point low = a.y < b.y ? a : b;
    const Point high = a.y < b.y ? b : a;
    return low.y < p.y && p.y <= high.y && cross(low, high, p) <= 0;
}

bool inside_even_odd(const Contours& contours, Point p) {
    int crossings = 0;
    for (const Contour& c : contours) {
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point a = c[i];
            const Point b = c[(i + 1) % c.size()];
            if (a.y != b.y && crossing_at_or_left(a, b, p)) {
                ++crossings;
            }
        }
    }
    return crossings % 2 == 1;
}

int winding_number(const Contours& contours, Point p) {
    int winding = 0;
    for (const Contour& c : contours) {
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Point a = c[i];
            const Point b = c[(i + 1) % c.size()];
            if (a.y != b.y && crossing_at_or_left(a, b, p)) {
                winding += a.y < b.y ? 1 : -1;
            }
        }
    }
    return winding;
}

bool inside(const Contours& contours, FillRule rule, Point p) {
    return rule == FillRule::EvenOdd ? inside_even_odd(contours, p)
                                     : winding_number(contours, p) != 0;
}

Point centre(int x, int y) {
    return {x + 0.5, y + 0.5};
}

// Counts how often each pixel of a width x height area is emitted.
struct CountingBuffer {
    int width;
    int height;
    std::vector<int> counts = std::vector<int>(static_cast<std::size_t>(width * height), 0);

    DeviceBox box() const { return {0, 0, width - 1, height - 1}; }
    void add(const Contours& contours, FillRule rule) {
        const auto spans = views(contours);
        df::raster::scan_polygon(spans, rule, box(), [&](int y, int x0, int x1) {
            REQUIRE(y >= 0);
            REQUIRE(y < height);
            REQUIRE(x0 >= 0);
            REQUIRE(x1 < width);
            REQUIRE(x0 <= x1);
            for (int x = x0; x <= x1; ++x) {
                ++counts[static_cast<std::size_t>(y * width + x)];
            }
        });
    }
    int at(int x, int y) const { return counts[static_cast<std::size_t>(y * width + x)]; }
};

} // namespace

TEST_CASE("Triangle: a centre on its hypotenuse, a right edge, is out", "[scanline]") {
    const Contours triangle{{{1, 1}, {11, 1}, {1, 11}}};
    const std::string expected = "............\n"
                                 "............\n"
                                 ".#..........\n"
                                 ".##.........\n"
                                 ".###........\n"
                                 ".####.......\n"
                                 ".#####......\n"
                                 ".######.....\n"
                                 ".#######....\n"
                                 ".########...\n"
                                 ".#########..\n"
                                 "............\n";
    CHECK(fill_art(12, 12, triangle, FillRule::EvenOdd) == expected);
    CHECK(fill_art(12, 12, triangle, FillRule::NonZero) == expected);
    const Contours reversed{{{1, 11}, {11, 1}, {1, 1}}};
    CHECK(fill_art(12, 12, reversed, FillRule::NonZero) == expected);
}

TEST_CASE("Concave U is filled without its notch", "[scanline]") {
    const Contours u{{{1, 1}, {9, 1}, {9, 8}, {7, 8}, {7, 3}, {3, 3}, {3, 8}, {1, 8}}};
    const std::string expected = "..........\n"
                                 ".##....##.\n"
                                 ".##....##.\n"
                                 ".##....##.\n"
                                 ".##....##.\n"
                                 ".##....##.\n"
                                 ".########.\n"
                                 ".########.\n"
                                 "..........\n";
    CHECK(fill_art(10, 9, u, FillRule::EvenOdd) == expected);
    CHECK(fill_art(10, 9, u, FillRule::NonZero) == expected);
}

TEST_CASE("Centres on edges: left and top edges are in, right and bottom edges out", "[scanline]") {
    // The square's sides pass through pixel centres: x = 1.5 (left, in), x = 4.5 (right, out),
    // y = 1.5 (bottom, out), y = 4.5 (top, in).
    const Contours square{{{1.5, 1.5}, {4.5, 1.5}, {4.5, 4.5}, {1.5, 4.5}}};
    const std::string expected = "......\n"
                                 ".###..\n"
                                 ".###..\n"
                                 ".###..\n"
                                 "......\n"
                                 "......\n";
    CHECK(fill_art(6, 6, square, FillRule::EvenOdd) == expected);
    Framebuffer fb(6, 6, paper);
    Canvas canvas(fb.view());
    fill_rect(canvas, {4.5, 4.5}, {1.5, 1.5}, Paint::solid(ink));
    CHECK(art(fb) == expected);
}

TEST_CASE("Self-intersecting star: even-odd leaves the centre open, nonzero fills it",
          "[scanline]") {
    Contour star;
    for (int k = 0; k < 5; ++k) {
        const double angle = (90.0 + 144.0 * k) * 3.14159265358979323846 / 180.0;
        star.push_back({10.3 + 9.7 * std::cos(angle), 10.1 + 9.7 * std::sin(angle)});
    }
    const Contours contours{star};
    const std::string even_odd = ".....................\n"
                                 ".....................\n"
                                 "..........#..........\n"
                                 "..........#..........\n"
                                 ".........##..........\n"
                                 ".........###.........\n"
                                 ".........###.........\n"
                                 "........####.........\n"
                                 "..######.....######..\n"
                                 "...#####.....####....\n"
                                 ".....##......###.....\n"
                                 "......#.......#......\n"
                                 ".............#.......\n"
                                 "......###...##.......\n"
                                 "......#########......\n"
                                 "......###...###......\n"
                                 ".....###.....##......\n"
                                 ".....#........##.....\n"
                                 ".....................\n"
                                 ".....................\n"
                                 ".....................\n";
    const std::string nonzero = ".....................\n"
                                ".....................\n"
                                "..........#..........\n"
                                "..........#..........\n"
                                ".........##..........\n"
                                ".........###.........\n"
                                ".........###.........\n"
                                "........####.........\n"
                                "..#################..\n"
                                "...##############....\n"
                                ".....###########.....\n"
                                "......#########......\n"
                                ".......#######.......\n"
                                "......########.......\n"
                                "......#########......\n"
                                "......###...###......\n"
                                ".....###.....##......\n"
                                ".....#........##.....\n"
                                ".....................\n"
                                ".....................\n"
                                ".....................\n";
    CHECK(fill_art(21, 21, contours, FillRule::EvenOdd) == even_odd);
    CHECK(fill_art(21, 21, contours, FillRule::NonZero) == nonzero);
}

TEST_CASE("Scan-line fill equals point-in-polygon at pixel centres for random polygons",
          "[scanline][property]") {
    constexpr int width = 37;
    constexpr int height = 29;
    for (std::uint64_t seed = 1; seed <= 600; ++seed) {
        CAPTURE(seed);
        SplitMix64 random{seed};
        // Odd seeds: vertices on a quarter-pixel grid, so that many centres lie exactly on
        // edges and vertices (exact in double for both the fill and the oracle). Even seeds:
        // arbitrary doubles.
        const bool dyadic = seed % 2 == 1;
        const FillRule rule = random.range(0, 1) == 0 ? FillRule::EvenOdd : FillRule::NonZero;
        Contours contours(static_cast<std::size_t>(random.range(1, 3)));
        for (Contour& contour : contours) {
            const int n = random.range(3, 12);
            for (int i = 0; i < n; ++i) {
                if (dyadic) {
                    contour.push_back({random.range(-20, 4 * width + 20) / 4.0,
                                       random.range(-20, 4 * height + 20) / 4.0});
                } else {
                    contour.push_back(
                        {random.uniform(-5.0, width + 5.0), random.uniform(-5.0, height + 5.0)});
                }
            }
        }
        DeviceBox clip{0, 0, width - 1, height - 1};
        if (random.range(0, 2) == 0) {
            clip = {random.range(0, 10), random.range(0, 10), random.range(20, 36),
                    random.range(15, 28)};
        }
        Framebuffer fb(width, height, paper);
        Canvas canvas(fb.view(), clip);
        const auto spans = views(contours);
        fill_polygon(canvas, spans, rule, Paint::solid(ink));
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                CAPTURE(x, y);
                const bool expected = clip.contains(x, y) && inside(contours, rule, centre(x, y));
                REQUIRE((fb.at(x, height - 1 - y) == ink.argb) == expected);
            }
        }
    }
}

TEST_CASE("Triangles of a jittered grid cover their union exactly once", "[scanline][property]") {
    constexpr int width = 48;
    constexpr int height = 40;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        CAPTURE(seed);
        SplitMix64 random{seed};
        const int kind = static_cast<int>(seed % 3); // doubles, quarter grid, pixel centres
        constexpr int columns = 9;
        constexpr int rows = 8;
        constexpr double cell = 6.0;
        std::vector<Point> grid;
        for (int j = 0; j <= rows; ++j) {
            for (int i = 0; i <= columns; ++i) {
                Point p{-4.0 + cell * i, -3.0 + cell * j};
                if (kind == 0) {
                    p.x += random.uniform(-1.4, 1.4);
                    p.y += random.uniform(-1.4, 1.4);
                } else if (kind == 1) {
                    p.x += random.range(-5, 5) / 4.0;
                    p.y += random.range(-5, 5) / 4.0;
                } else {
                    p.x = std::floor(p.x + random.range(-1, 1)) + 0.5;
                    p.y = std::floor(p.y + random.range(-1, 1)) + 0.5;
                }
                grid.push_back(p);
            }
        }
        const auto at = [&](int i, int j) {
            return grid[static_cast<std::size_t>(j * (columns + 1) + i)];
        };
        CountingBuffer counts{width, height};
        for (int j = 0; j < rows; ++j) {
            for (int i = 0; i < columns; ++i) {
                const Point a = at(i, j);
                const Point b = at(i + 1, j);
                const Point c = at(i + 1, j + 1);
                const Point d = at(i, j + 1);
                Contours first{{a, b, c}};
                Contours second{{a, c, d}};
                if (random.range(0, 1) == 0) {
                    first = {{a, b, d}};
                    second = {{b, c, d}};
                }
                if (random.range(0, 1) == 0) {
                    std::swap(first[0][0], first[0][2]); // the other orientation
                }
                const FillRule rule =
                    random.range(0, 1) == 0 ? FillRule::EvenOdd : FillRule::NonZero;
                counts.add(first, rule);
                counts.add(second, rule);
            }
        }
        Contour outline;
        for (int i = 0; i <= columns; ++i) {
            outline.push_back(at(i, 0));
        }
        for (int j = 1; j <= rows; ++j) {
            outline.push_back(at(columns, j));
        }
        for (int i = columns - 1; i >= 0; --i) {
            outline.push_back(at(i, rows));
        }
        for (int j = rows - 1; j >= 1; --j) {
            outline.push_back(at(0, j));
        }
        const Contours union_outline{outline};
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                CAPTURE(x, y);
                REQUIRE(counts.at(x, y) == (inside_even_odd(union_outline, centre(x, y)) ? 1 : 0));
            }
        }
    }
}

TEST_CASE("Fan triangulations of convex polygons cover the polygon exactly once",
          "[scanline][property]") {
    constexpr int width = 40;
    constexpr int height = 40;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        CAPTURE(seed);
        SplitMix64 random{seed};
        const int n = random.range(3, 24);
        std::vector<double> angles;
        for (int i = 0; i < n; ++i) {
            angles.push_back(random.uniform(0.0, 2.0 * 3.14159265358979323846));
        }
        std::sort(angles.begin(), angles.end());
        const Point c{random.uniform(10.0, 30.0), random.uniform(10.0, 30.0)};
        const double rx = random.uniform(3.0, 25.0);
        const double ry = random.uniform(3.0, 25.0);
        // Even seeds snap the vertices to the quarter grid, which puts centres on edges and
        // may make the polygon a little concave.
        const bool snapped = seed % 2 == 0;
        Contour polygon;
        for (const double a : angles) {
            Point p{c.x + rx * std::cos(a), c.y + ry * std::sin(a)};
            if (snapped) {
                p = {std::round(p.x * 4.0) / 4.0, std::round(p.y * 4.0) / 4.0};
            }
            polygon.push_back(p);
        }
        const Contours outline{polygon};
        if (!snapped) { // convex: fan from vertex 0, every pixel inside exactly once
            CountingBuffer counts{width, height};
            for (int i = 1; i + 1 < n; ++i) {
                counts.add({{polygon[0], polygon[static_cast<std::size_t>(i)],
                             polygon[static_cast<std::size_t>(i + 1)]}},
                           FillRule::NonZero);
            }
            for (int y = 0; y < height; ++y) {
                for (int x = 0; x < width; ++x) {
                    CAPTURE(x, y);
                    REQUIRE(counts.at(x, y) == (inside_even_odd(outline, centre(x, y)) ? 1 : 0));
                }
            }
            continue;
        }
        // Fan from a hub on the half grid: the triangles' windings, each counted with its
        // orientation, add up to the outline's winding number at every centre, whether or
        // not the triangles overlap.
        const Point hub{std::round(c.x * 2.0) / 2.0, std::round(c.y * 2.0) / 2.0};
        std::vector<int> signed_counts(width * height, 0);
        for (int i = 0; i < n; ++i) {
            const Point a = polygon[static_cast<std::size_t>(i)];
            const Point b = polygon[static_cast<std::size_t>((i + 1) % n)];
            if (cross(hub, a, b) == 0.0) {
                continue;
            }
            const Contours triangle{{hub, a, b}};
            const Point centroid{(hub.x + a.x + b.x) / 3.0, (hub.y + a.y + b.y) / 3.0};
            const int weight = winding_number(triangle, centroid);
            const auto spans = views(triangle);
            df::raster::scan_polygon(spans, FillRule::EvenOdd, {0, 0, width - 1, height - 1},
                                     [&](int y, int x0, int x1) {
                                         for (int x = x0; x <= x1; ++x) {
                                             signed_counts[y * width + x] += weight;
                                         }
                                     });
        }
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                CAPTURE(x, y);
                REQUIRE(signed_counts[y * width + x] == winding_number(outline, centre(x, y)));
            }
        }
    }
}

TEST_CASE("A pixel inside several contours is painted once: translucent paint blends once",
          "[scanline]") {
    const Contour square{{2, 2}, {10, 2}, {10, 10}, {2, 10}};
    const Contour inner{{4, 4}, {8, 4}, {8, 8}, {4, 8}};
    const Contours twice{square, square, inner};
    constexpr Color background{0xFF204060u};
    constexpr Color glaze{0x80FF8000u};
    Framebuffer fb(12, 12, background);
    Canvas canvas(fb.view());
    const auto spans = views(twice);
    fill_polygon(canvas, spans, FillRule::NonZero, Paint::solid(glaze));
    const std::uint32_t once = df::raster::blend_over(background.argb, glaze.argb);
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 12; ++x) {
            CAPTURE(x, y);
            const bool in = x >= 2 && x < 10 && y >= 2 && y < 10;
            CHECK(fb.at(x, 11 - y) == (in ? once : background.argb));
        }
    }
}

TEST_CASE("fill_rect paints what fill_polygon paints for the box's corners", "[scanline]") {
    SplitMix64 random{7};
    for (int trial = 0; trial < 300; ++trial) {
        CAPTURE(trial);
        const Point a{random.range(-12, 100) / 4.0, random.range(-12, 90) / 4.0};
        const Point b{random.range(-12, 100) / 4.0, random.range(-12, 90) / 4.0};
        const DeviceBox clip{random.range(0, 6), random.range(0, 6), random.range(10, 23),
                             random.range(10, 19)};
        const Paint paint = Paint::with_pattern(ink, Color{0xFF123456u}, 0x8142241818244281u);
        Framebuffer by_rect(24, 20, paper);
        Framebuffer by_polygon(24, 20, paper);
        Canvas rect_canvas(by_rect.view(), clip);
        Canvas polygon_canvas(by_polygon.view(), clip);
        fill_rect(rect_canvas, a, b, paint);
        const Contour corners{a, {b.x, a.y}, b, {a.x, b.y}};
        fill_polygon(polygon_canvas, corners, FillRule::EvenOdd, paint);
        REQUIRE(by_rect == by_polygon);
    }
}

TEST_CASE("A 100,000-vertex comb fills its teeth and base", "[scanline][large]") {
    constexpr int teeth = 25'000;
    Contour comb{{0, 0}, {2.0 * teeth - 1, 0}};
    for (int k = teeth - 1; k >= 0; --k) {
        comb.push_back({2.0 * k + 1, 1});
        comb.push_back({2.0 * k + 1, 9});
        comb.push_back({2.0 * k, 9});
        comb.push_back({2.0 * k, 1});
    }
    REQUIRE(comb.size() == 100'002);
    constexpr int width = 64;
    constexpr int height = 12;
    for (const FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
        Framebuffer fb(width, height, paper);
        Canvas canvas(fb.view());
        fill_polygon(canvas, comb, rule, Paint::solid(ink));
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                CAPTURE(x, y);
                const bool expected = y == 0 || (y < 9 && x % 2 == 0);
                REQUIRE((fb.at(x, height - 1 - y) == ink.argb) == expected);
            }
        }
    }
}

TEST_CASE("A 100,000-vertex spiky circle agrees with the oracle", "[scanline][large]") {
    constexpr int size = 400;
    constexpr int n = 100'000;
    SplitMix64 random{100'000};
    Contour spiky;
    for (int i = 0; i < n; ++i) {
        const double angle = 2.0 * 3.14159265358979323846 * i / n;
        const double radius = (i % 2 == 0 ? 150.0 : 170.0) + random.uniform(-0.5, 0.5);
        spiky.push_back({200.0 + radius * std::cos(angle), 200.0 + radius * std::sin(angle)});
    }
    const Contours contours{spiky};
    Framebuffer fb(size, size, paper);
    Canvas canvas(fb.view());
    fill_polygon(canvas, spiky, FillRule::EvenOdd, Paint::solid(ink));
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const double r = std::hypot(x + 0.5 - 200.0, y + 0.5 - 200.0);
            if (r < 149.0 || r > 171.0) {
                CAPTURE(x, y);
                REQUIRE((fb.at(x, size - 1 - y) == ink.argb) == (r < 149.0));
            }
        }
    }
    for (int sample = 0; sample < 200; ++sample) {
        const int x = random.range(25, 375);
        const int y = random.range(25, 375);
        CAPTURE(x, y);
        REQUIRE((fb.at(x, size - 1 - y) == ink.argb) == inside_even_odd(contours, centre(x, y)));
    }
}

TEST_CASE("Huge, non-finite and degenerate coordinates never write outside the clip box",
          "[scanline][robust]") {
    constexpr double big = 1e12;
    constexpr double inf = std::numeric_limits<double>::infinity();
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double dmax = std::numeric_limits<double>::max();
    constexpr double imin = std::numeric_limits<int>::min();
    constexpr double imax = std::numeric_limits<int>::max();
    constexpr Color guard{0xFF00FF00u};
    // The canvas sees a 32x24 window at (8, 8) of a 48x40 buffer; its clip box is smaller.
    constexpr int inner_width = 32;
    constexpr int inner_height = 24;
    const DeviceBox clip{2, 3, 29, 20};
    struct Case {
        const char* name;
        Contours contours;
        bool covers_clip; // every clip pixel painted (else: what is painted is not checked)
        bool paints_nothing;
    };
    const std::vector<Case> cases{
        {"triangle of 1e12 around everything",
         {{{-big, -big}, {big, -big}, {0, big}}},
         true,
         false},
        {"band of width 2e15",
         {{{-1e15, -1e15}, {1e15, -1e15}, {1e15, 1e15}, {-1e15, 1e15}}},
         true,
         false},
        {"int range corners",
         {{{imin, imin}, {imax, imin}, {imax, imax}, {imin, imax}}},
         true,
         false},
        {"1e150, the largest accepted",
         {{{-1e150, -1e150}, {1e150, -1e150}, {0, 1e150}}},
         true,
         false},
        {"slanted sliver of 1e12",
         {{{-big, -big}, {big, big + 3}, {-big, -big + 0.5}}},
         false,
         false},
        {"1e151 is refused", {{{-1e151, -1e151}, {1e151, -1e151}, {0, 1e151}}}, false, true},
        {"DBL_MAX", {{{-dmax, -dmax}, {dmax, -dmax}, {dmax, dmax}}}, false, true},
        {"infinity", {{{-inf, 0}, {inf, 0}, {0, inf}}}, false, true},
        {"NaN", {{{nan, 1}, {20, 1}, {10, 10}}}, false, true},
        {"NaN in a second contour",
         {{{1, 1}, {20, 1}, {10, 10}}, {{{5, nan}, {1, 1}, {2, 2}}}},
         false,
         true},
        {"far away", {{{big, big}, {big + 5, big}, {big, big + 5}}}, false, true},
        {"collinear diagonal", {{{0, 0}, {10, 10}, {20, 20}, {5, 5}}}, false, true},
        {"collinear horizontal", {{{0, 5.5}, {30, 5.5}, {10, 5.5}}}, false, true},
        {"two points", {{{0, 0}, {30, 20}}}, false, true},
        {"one point", {{{5, 5}}}, false, true},
        {"empty contour", {{}}, false, true},
        {"no contours", {}, false, true},
        {"repeated vertex", {{{3, 3}, {3, 3}, {3, 3}}}, false, true},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        for (const FillRule rule : {FillRule::EvenOdd, FillRule::NonZero}) {
            Framebuffer fb(48, 40, guard);
            df::PixelView window{fb.data() + 8 * 48 + 8, inner_width, inner_height, 48};
            for (int r = 0; r < inner_height; ++r) {
                for (int x = 0; x < inner_width; ++x) {
                    window.at(x, r) = paper.argb;
                }
            }
            Canvas canvas(window, clip);
            const auto spans = views(c.contours);
            fill_polygon(canvas, spans, rule, Paint::solid(ink));
            for (int r = 0; r < 40; ++r) {
                for (int x = 0; x < 48; ++x) {
                    CAPTURE(x, r);
                    const int dx = x - 8;
                    const int dy = inner_height - 1 - (r - 8); // device row in the window
                    const bool in_window =
                        dx >= 0 && dx < inner_width && r >= 8 && r < 8 + inner_height;
                    const std::uint32_t pixel = fb.at(x, r);
                    if (!in_window) {
                        REQUIRE(pixel == guard.argb);
                    } else if (!clip.contains(dx, dy) || c.paints_nothing) {
                        REQUIRE(pixel == paper.argb);
                    } else if (c.covers_clip) {
                        REQUIRE(pixel == ink.argb);
                    }
                }
            }
        }
    }
}

TEST_CASE("fill_rect with huge or non-finite corners stays in the clip box", "[scanline][robust]") {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Framebuffer fb(16, 12, paper);
    Canvas canvas(fb.view(), {2, 2, 9, 7});
    fill_rect(canvas, {-1e300, -1e300}, {1e300, 1e300}, Paint::solid(ink));
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 16; ++x) {
            CAPTURE(x, y);
            CHECK((fb.at(x, 11 - y) == ink.argb) == (x >= 2 && x <= 9 && y >= 2 && y <= 7));
        }
    }
    Framebuffer untouched(16, 12, paper);
    Canvas other(untouched.view());
    fill_rect(other, {nan, 0}, {5, 5}, Paint::solid(ink));
    fill_rect(other, {1e30, 1e30}, {2e30, 2e30}, Paint::solid(ink));
    fill_rect(other, {3, 3}, {3, 9}, Paint::solid(ink)); // zero width
    CHECK(untouched == Framebuffer(16, 12, paper));
}
