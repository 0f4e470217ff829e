// Tests of the conic rasterizers: exact small circles and ellipses, agreement with the seeds'
// decision-parameter loops, rows computed directly against walked rows, fill/outline partition,
// thick rings, arcs, pie slices, sectors, arc end points, and huge inputs on a guarded buffer.
#include "raster/conic.hpp"

#include <df/framebuffer.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::raster::ArcCoords;
using df::raster::ArcRange;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::Paint;
using df::raster::QuadrantRun;
namespace raster = df::raster;

namespace {

constexpr Color black = df::colors::black;

using SplitMix64 = df_test::SplitMix64;

using Pixel = std::pair<int, int>; // (x, y), device space
using PixelSet = std::set<Pixel>;
using PixelCounts = std::map<Pixel, int>;

// ---------------------------------------------------------------------------------------------
// Oracles, written plainly from the seeds.

// Seeds 001/002: x = 0, y = r, p = 1 - r; while x < y: x++, if p < 0 then p += 2x + 1 else
// y--, p += 2(x - y) + 1; plot the 8 symmetric points of every (x, y), the last one included.
PixelSet seed_circle(int cx, int cy, int r) {
    PixelSet pixels;
    if (r < 0) {
        return pixels;
    }
    auto plot8 = [&](int x, int y) {
        for (const Pixel& p : {Pixel{x, y}, Pixel{-x, y}, Pixel{x, -y}, Pixel{-x, -y}, Pixel{y, x},
                               Pixel{-y, x}, Pixel{y, -x}, Pixel{-y, -x}}) {
            pixels.insert({cx + p.first, cy + p.second});
        }
    };
    long long x = 0;
    long long y = r;
    long long p = 1 - r;
    plot8(0, r);
    while (x < y) {
        // The decision parameter is the circle function at the midpoint (x + 1, y - 1/2), less
        // 1/4: 4p = 4(x + 1)^2 + (2y - 1)^2 - 4r^2 - 1.
        REQUIRE(4 * p == 4 * (x + 1) * (x + 1) + (2 * y - 1) * (2 * y - 1) - 4LL * r * r - 1);
        ++x;
        if (p < 0) {
            p += 2 * x + 1;
        } else {
            --y;
            p += 2 * (x - y) + 1;
        }
        plot8(static_cast<int>(x), static_cast<int>(y));
    }
    return pixels;
}

// Seed 002's ellipse with its decision parameters as written (fractions in doubles, exact at
// these sizes), plus the documented completion of row 0 for flat ellipses.
std::vector<Pixel> seed_ellipse_quadrant(int rx, int ry) {
    std::vector<Pixel> points;
    const double rx2 = static_cast<double>(rx) * rx;
    const double ry2 = static_cast<double>(ry) * ry;
    int x = 0;
    int y = ry;
    double px = 0.0;
    double py = 2.0 * rx2 * y;
    points.push_back({x, y});
    double p1 = ry2 - rx2 * ry + 0.25 * rx2;
    while (px < py) {
        ++x;
        px += 2.0 * ry2;
        if (p1 < 0.0) {
            p1 += ry2 + px;
        } else {
            --y;
            py -= 2.0 * rx2;
            p1 += ry2 + px - py;
        }
        points.push_back({x, y});
    }
    if (y == 0) {
        while (x < rx) {
            points.push_back({++x, 0});
        }
        return points;
    }
    double p2 = ry2 * (x + 0.5) * (x + 0.5) + rx2 * (y - 1.0) * (y - 1.0) - rx2 * ry2;
    while (y > 0) {
        --y;
        py -= 2.0 * rx2;
        if (p2 > 0.0) {
            p2 += rx2 - py;
        } else {
            ++x;
            px += 2.0 * ry2;
            p2 += rx2 - py + px;
        }
        points.push_back({x, y});
    }
    return points;
}

PixelSet seed_ellipse(int cx, int cy, int rx, int ry) {
    PixelSet pixels;
    for (const auto& [x, y] : seed_ellipse_quadrant(rx, ry)) {
        for (const Pixel& p : {Pixel{x, y}, Pixel{-x, y}, Pixel{x, -y}, Pixel{-x, -y}}) {
            pixels.insert({cx + p.first, cy + p.second});
        }
    }
    return pixels;
}

// Classic Bresenham from (0, 0) to (dx, dy): e = 2m - n, step the minor axis when e > 0.
PixelSet bresenham(int cx, int cy, long long dx, long long dy) {
    PixelSet pixels;
    const long long adx = std::llabs(dx);
    const long long ady = std::llabs(dy);
    const long long n = std::max(adx, ady);
    const long long m = std::min(adx, ady);
    const int sx = dx < 0 ? -1 : 1;
    const int sy = dy < 0 ? -1 : 1;
    long long e = 2 * m - n;
    long long minor = 0;
    for (long long i = 0; i <= n; ++i) {
        const long long x = adx >= ady ? i : minor;
        const long long y = adx >= ady ? minor : i;
        pixels.insert({cx + sx * static_cast<int>(x), cy + sy * static_cast<int>(y)});
        if (e > 0) {
            ++minor;
            e -= 2 * n;
        }
        e += 2 * m;
    }
    return pixels;
}

// The rows of a pixel set: leftmost … rightmost in each row, filled (within a box).
PixelSet hull_rows(const PixelSet& outline,
                   const DeviceBox& box = {INT_MIN / 2, INT_MIN / 2, INT_MAX / 2, INT_MAX / 2}) {
    std::map<int, std::pair<int, int>> rows;
    for (const auto& [x, y] : outline) {
        auto [it, inserted] = rows.try_emplace(y, x, x);
        it->second.first = std::min(it->second.first, x);
        it->second.second = std::max(it->second.second, x);
    }
    PixelSet filled;
    for (const auto& [y, span] : rows) {
        if (y >= box.y0 && y <= box.y1) {
            for (int x = std::max(span.first, box.x0); x <= std::min(span.second, box.x1); ++x) {
                filled.insert({x, y});
            }
        }
    }
    return filled;
}

PixelSet set_minus(const PixelSet& a, const PixelSet& b) {
    PixelSet out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::inserter(out, out.end()));
    return out;
}

PixelSet set_union(const PixelSet& a, const PixelSet& b) {
    PixelSet out = a;
    out.insert(b.begin(), b.end());
    return out;
}

// ---------------------------------------------------------------------------------------------
// Pictures

std::string ascii(const PixelSet& pixels, int x0, int y0, int x1, int y1) {
    std::string text;
    for (int y = y1; y >= y0; --y) {
        for (int x = x0; x <= x1; ++x) {
            text += pixels.count({x, y}) != 0 ? '#' : '.';
        }
        text += '\n';
    }
    return text;
}

PixelCounts circle_counts(int cx, int cy, int r) {
    PixelCounts counts;
    raster::for_each_circle_pixel(cx, cy, r, [&](int x, int y) { ++counts[{x, y}]; });
    return counts;
}

PixelCounts ellipse_counts(int cx, int cy, int rx, int ry) {
    PixelCounts counts;
    raster::for_each_ellipse_pixel(cx, cy, rx, ry, [&](int x, int y) { ++counts[{x, y}]; });
    return counts;
}

PixelSet keys(const PixelCounts& counts) {
    PixelSet out;
    for (const auto& entry : counts) {
        out.insert(entry.first);
    }
    return out;
}

bool all_once(const PixelCounts& counts) {
    return std::all_of(counts.begin(), counts.end(), [](const auto& e) { return e.second == 1; });
}

// Translucent colors: a pixel written twice differs from a pixel written once.
constexpr Color edge_color = Color::rgba(255, 0, 0, 128);
constexpr Color fill_color = Color::rgba(0, 255, 0, 128);
const std::uint32_t edge_once = raster::blend_over(black.argb, edge_color.argb);
const std::uint32_t fill_once = raster::blend_over(black.argb, fill_color.argb);

struct Image {
    Framebuffer framebuffer;
    Image(int width, int height) : framebuffer(width, height, black) {}
    Canvas canvas() { return Canvas(framebuffer.view()); }
    std::uint32_t at(int x, int y) const { return framebuffer.at(x, framebuffer.height() - 1 - y); }
    PixelSet with(std::uint32_t value) const {
        PixelSet out;
        for (int y = 0; y < framebuffer.height(); ++y) {
            for (int x = 0; x < framebuffer.width(); ++x) {
                if (at(x, y) == value) {
                    out.insert({x, y});
                }
            }
        }
        return out;
    }
    PixelSet touched() const {
        PixelSet out;
        for (int y = 0; y < framebuffer.height(); ++y) {
            for (int x = 0; x < framebuffer.width(); ++x) {
                if (at(x, y) != black.argb) {
                    out.insert({x, y});
                }
            }
        }
        return out;
    }
    // Every touched pixel holds a single blend of one of the translucent colors.
    bool written_once() const {
        const PixelSet all = touched();
        return std::all_of(all.begin(), all.end(), [&](const Pixel& p) {
            const std::uint32_t v = at(p.first, p.second);
            return v == edge_once || v == fill_once;
        });
    }
};

PixelSet filter(const PixelSet& pixels, auto&& keep) {
    PixelSet out;
    for (const Pixel& p : pixels) {
        if (keep(p)) {
            out.insert(p);
        }
    }
    return out;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Tier 1: tiny exact cases

TEST_CASE("Midpoint circles of radius 0, 1, 2, 3 and 5 are the seed's pixels") {
    auto art = [](int r) {
        return ascii(keys(circle_counts(0, 0, r)), -r, -r, r, r);
    };
    CHECK(art(0) == "#\n");
    CHECK(art(1) == ".#.\n"
                    "#.#\n"
                    ".#.\n");
    CHECK(art(2) == ".###.\n"
                    "#...#\n"
                    "#...#\n"
                    "#...#\n"
                    ".###.\n");
    CHECK(art(3) == "..###..\n"
                    ".#...#.\n"
                    "#.....#\n"
                    "#.....#\n"
                    "#.....#\n"
                    ".#...#.\n"
                    "..###..\n");
    CHECK(art(5) == "...#####...\n"
                    "..#.....#..\n"
                    ".#.......#.\n"
                    "#.........#\n"
                    "#.........#\n"
                    "#.........#\n"
                    "#.........#\n"
                    "#.........#\n"
                    ".#.......#.\n"
                    "..#.....#..\n"
                    "...#####...\n");
    CHECK(circle_counts(0, 0, -1).empty());
}

TEST_CASE("Midpoint ellipses, flat, tall, degenerate, are the seed's pixels") {
    auto art = [](int rx, int ry) {
        return ascii(keys(ellipse_counts(0, 0, rx, ry)), -rx, -ry, rx, ry);
    };
    CHECK(art(4, 2) == "..#####..\n"
                       ".#.....#.\n"
                       "#.......#\n"
                       ".#.....#.\n"
                       "..#####..\n");
    CHECK(art(2, 4) == "..#..\n"
                       ".#.#.\n"
                       "#...#\n"
                       "#...#\n"
                       "#...#\n"
                       "#...#\n"
                       "#...#\n"
                       ".#.#.\n"
                       "..#..\n");
    // Region 1 reaches row 0 at x = 9; the row is completed out to rx = 10.
    CHECK(art(10, 1) == "..#################..\n"
                        "##.................##\n"
                        "..#################..\n");
    CHECK(art(3, 0) == "#######\n");
    CHECK(art(0, 2) == "#\n#\n#\n#\n#\n");
    CHECK(art(0, 0) == "#\n");
    CHECK(ellipse_counts(0, 0, -1, 3).empty());
}

TEST_CASE("A filled circle with an outline: outline pixels, then the fill just inside them") {
    Image image(11, 11);
    Canvas canvas = image.canvas();
    raster::fill_circle(canvas, 5, 5, 5, Paint::solid(fill_color), edge_color);
    CHECK(ascii(image.with(edge_once), 0, 0, 10, 10) == ascii(seed_circle(5, 5, 5), 0, 0, 10, 10));
    CHECK(ascii(image.with(fill_once), 0, 0, 10, 10) == "...........\n"
                                                        "...#####...\n"
                                                        "..#######..\n"
                                                        ".#########.\n"
                                                        ".#########.\n"
                                                        ".#########.\n"
                                                        ".#########.\n"
                                                        ".#########.\n"
                                                        "..#######..\n"
                                                        "...#####...\n"
                                                        "...........\n");
}

TEST_CASE("A pie slice from 0 to 90 degrees with its outline") {
    Image image(12, 12);
    Canvas canvas = image.canvas();
    const ArcCoords coords =
        raster::fill_pie_slice(canvas, 2, 2, 8, 0.0, 90.0, Paint::solid(fill_color), edge_color);
    CHECK(coords == ArcCoords{2, 2, 10, 2, 2, 10});
    CHECK(image.written_once());
    CHECK(ascii(image.touched(), 0, 0, 11, 11) == "............\n"
                                                  "..###.......\n"
                                                  "..#####.....\n"
                                                  "..######....\n"
                                                  "..#######...\n"
                                                  "..########..\n"
                                                  "..########..\n"
                                                  "..#########.\n"
                                                  "..#########.\n"
                                                  "..#########.\n"
                                                  "............\n"
                                                  "............\n");
    // The outline: the quarter of the circle and the radii along the axes.
    PixelSet edge =
        filter(seed_circle(2, 2, 8), [](const Pixel& p) { return p.first >= 2 && p.second >= 2; });
    for (int i = 0; i <= 8; ++i) {
        edge.insert({2 + i, 2});
        edge.insert({2, 2 + i});
    }
    CHECK(image.with(edge_once) == edge);
}

TEST_CASE("Arc ranges follow BGI: wrap through 0, full at 360 or more, empty at start == end") {
    const ArcRange wrap = ArcRange::from_degrees(300.0, 60.0);
    CHECK(wrap.start == 300.0);
    CHECK(wrap.end == 420.0);
    CHECK(wrap.contains(0.0));
    CHECK(wrap.contains(60.0));
    CHECK(wrap.contains(300.0));
    CHECK_FALSE(wrap.contains(180.0));
    CHECK(ArcRange::from_degrees(0.0, 360.0).full);
    CHECK(ArcRange::from_degrees(90.0, 720.0).full);
    CHECK(ArcRange::from_degrees(10.0, 10.0).empty());
    CHECK(ArcRange::from_degrees(10.0, 370.0).full);
    CHECK(ArcRange::from_degrees(370.0, 10.0).empty());
    const ArcRange negative = ArcRange::from_degrees(-90.0, 0.0);
    CHECK(negative.start == 270.0);
    CHECK(negative.end == 360.0);
    CHECK(negative.contains(0.0));
    CHECK(ArcRange::from_degrees(std::nan(""), 10.0).empty());
    CHECK(ArcRange::from_degrees(0.0, INFINITY).empty());
    CHECK(raster::polar_angle(5, 0) == 0.0);
    CHECK(raster::polar_angle(7, 7) == 45.0);
    CHECK(raster::polar_angle(0, 3) == 90.0);
    CHECK(raster::polar_angle(-9, 0) == 180.0);
    CHECK(raster::polar_angle(-4, -4) == 225.0);
    CHECK(raster::polar_angle(0, -1) == 270.0);
    CHECK(raster::polar_angle(2, -2) == 315.0);
    CHECK(raster::elliptic_angle(0, 5, 10, 5) == 90.0);
    CHECK(raster::elliptic_angle(10, 5, 10, 5) == 45.0);
}

// ---------------------------------------------------------------------------------------------
// Tier 2: properties against the seeds' loops and brute force

TEST_CASE("Circle pixels equal the seed's decision-parameter loop for every radius to 200, once") {
    for (int r = 0; r <= 200; ++r) {
        CAPTURE(r);
        const PixelCounts counts = circle_counts(3, -7, r);
        REQUIRE(all_once(counts));
        REQUIRE(keys(counts) == seed_circle(3, -7, r));
    }
}

TEST_CASE("Ellipse pixels equal the seed's two-region formulas, once") {
    auto check = [](int rx, int ry) {
        CAPTURE(rx, ry);
        const PixelCounts counts = ellipse_counts(-4, 9, rx, ry);
        REQUIRE(all_once(counts));
        REQUIRE(keys(counts) == seed_ellipse(-4, 9, rx, ry));
    };
    for (int rx = 0; rx <= 30; ++rx) {
        for (int ry = 0; ry <= 30; ++ry) {
            check(rx, ry);
        }
    }
    const std::uint64_t seed = 20240601;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 400; ++i) {
        check(random.range(0, 300), random.range(0, 300));
    }
    // Circles as ellipses go through the ellipse's int128 path beyond 16384.
    check(20000, 3);
}

TEST_CASE("Walked quadrant runs give every row once and the quadrant's pixels exactly") {
    auto check = [](const std::vector<QuadrantRun>& runs, int top, const PixelSet& full) {
        std::map<std::int64_t, int> rows;
        PixelSet quadrant;
        for (const QuadrantRun& run : runs) {
            ++rows[run.y];
            REQUIRE(run.left <= run.right);
            for (auto x = run.left; x <= run.right; ++x) {
                quadrant.insert({static_cast<int>(x), static_cast<int>(run.y)});
            }
        }
        REQUIRE(static_cast<int>(rows.size()) == top + 1);
        REQUIRE(std::all_of(rows.begin(), rows.end(), [](const auto& e) { return e.second == 1; }));
        REQUIRE(quadrant ==
                filter(full, [](const Pixel& p) { return p.first >= 0 && p.second >= 0; }));
    };
    for (int r = 0; r <= 200; ++r) {
        CAPTURE(r);
        std::vector<QuadrantRun> runs;
        raster::circle_quadrant_runs(r, [&](const QuadrantRun& run) { runs.push_back(run); });
        check(runs, r, seed_circle(0, 0, r));
    }
    SplitMix64 random{7};
    for (int i = 0; i < 300; ++i) {
        const int rx = random.range(0, 200);
        const int ry = random.range(0, 200);
        CAPTURE(rx, ry);
        std::vector<QuadrantRun> runs;
        raster::ellipse_quadrant_runs(rx, ry, [&](const QuadrantRun& run) { runs.push_back(run); });
        check(runs, ry, seed_ellipse(0, 0, rx, ry));
    }
}

TEST_CASE("Circle rows computed directly equal the walked rows") {
    auto check = [](int r, int stride) {
        CAPTURE(r);
        raster::circle_quadrant_runs(r, [&](const QuadrantRun& run) {
            if (run.y % stride == 0 || run.y < 4 || run.y > r - 4) {
                REQUIRE(raster::circle_quadrant_run(r, run.y) == run);
            }
        });
    };
    for (int r = 0; r <= 700; ++r) {
        check(r, 1);
    }
    const std::uint64_t seed = 99;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 12; ++i) {
        check(random.range(700, 1 << 20), 37);
    }
}

TEST_CASE("Ellipse rows computed directly equal the walked rows") {
    auto check = [](int rx, int ry, int stride) {
        CAPTURE(rx, ry);
        const raster::EllipseQuadrant quadrant(rx, ry);
        REQUIRE(quadrant.top() == ry);
        raster::ellipse_quadrant_runs(rx, ry, [&](const QuadrantRun& run) {
            if (run.y % stride == 0 || run.y < 4 || run.y > ry - 4) {
                REQUIRE(quadrant.run(run.y) == run);
            }
        });
    };
    for (int rx = 0; rx <= 45; ++rx) {
        for (int ry = 0; ry <= 45; ++ry) {
            check(rx, ry, 1);
        }
    }
    const std::uint64_t seed = 4242;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 300; ++i) {
        check(random.range(1, 3000), random.range(1, 3000), 1);
    }
    for (int i = 0; i < 40; ++i) {
        // Thin and huge: the shapes where region 2 lags behind or waits for its target.
        const int a = random.range(1, 6);
        const int b = random.range(1000, 1 << 18);
        check(a, b, 13);
        check(b, a, 1);
        check(random.range(1, 1 << 19), random.range(1, 1 << 19), 97);
    }
}

TEST_CASE("Radius lines equal the classic Bresenham loop, row by row") {
    const std::uint64_t seed = 5;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 2000; ++i) {
        const int limit = i < 1000 ? 12 : 300;
        const long long dx = random.range(-limit, limit);
        const long long dy = random.range(-limit, limit);
        CAPTURE(dx, dy);
        const raster::RadiusLine line{dx, dy};
        PixelSet rows;
        for (long long y = -limit - 1; y <= limit + 1; ++y) {
            const QuadrantRun run = line.row(y);
            for (auto x = run.left; x <= run.right; ++x) {
                rows.insert({static_cast<int>(x), static_cast<int>(y)});
            }
        }
        REQUIRE(rows == bresenham(0, 0, dx, dy));
    }
}

TEST_CASE("Fill and outline of a circle partition the rows between the outline, no pixel twice") {
    for (int r = 0; r <= 60; ++r) {
        CAPTURE(r);
        const int size = 2 * r + 5;
        const int c = r + 2;
        const PixelSet outline = seed_circle(c, c, r);
        const PixelSet rows = hull_rows(outline);

        Image both(size, size);
        Canvas both_canvas = both.canvas();
        raster::fill_circle(both_canvas, c, c, r, Paint::solid(fill_color), edge_color);
        REQUIRE(both.written_once());
        REQUIRE(both.with(edge_once) == outline);
        REQUIRE(both.touched() == rows);

        Image fill_only(size, size);
        Canvas fill_canvas = fill_only.canvas();
        raster::fill_circle(fill_canvas, c, c, r, Paint::solid(fill_color));
        REQUIRE(fill_only.written_once());
        REQUIRE(fill_only.touched() == rows);
        // Every pixel whose centre is within the radius is filled.
        for (int y = -r; y <= r; ++y) {
            for (int x = -r; x <= r; ++x) {
                if (x * x + y * y <= r * r) {
                    REQUIRE(rows.count({c + x, c + y}) == 1);
                }
            }
        }

        Image stroke(size, size);
        Canvas stroke_canvas = stroke.canvas();
        raster::stroke_circle(stroke_canvas, c, c, r, edge_color);
        REQUIRE(stroke.written_once());
        REQUIRE(stroke.touched() == outline);
    }
}

TEST_CASE("Fill and outline of an ellipse partition the rows between the outline, no pixel twice") {
    const std::uint64_t seed = 11;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 150; ++i) {
        const int rx = i < 20 ? i % 5 : random.range(0, 70);
        const int ry = i < 20 ? i / 5 : random.range(0, 70);
        CAPTURE(rx, ry);
        const int w = 2 * rx + 5;
        const int h = 2 * ry + 5;
        const PixelSet outline = seed_ellipse(rx + 2, ry + 2, rx, ry);
        const PixelSet rows = hull_rows(outline);

        Image both(w, h);
        Canvas both_canvas = both.canvas();
        raster::fill_ellipse(both_canvas, rx + 2, ry + 2, rx, ry, Paint::solid(fill_color),
                             edge_color);
        REQUIRE(both.written_once());
        REQUIRE(both.with(edge_once) == outline);
        REQUIRE(both.touched() == rows);

        Image fill_only(w, h);
        Canvas fill_canvas = fill_only.canvas();
        raster::fill_ellipse(fill_canvas, rx + 2, ry + 2, rx, ry, Paint::solid(fill_color));
        REQUIRE(fill_only.touched() == rows);

        Image stroke(w, h);
        Canvas stroke_canvas = stroke.canvas();
        raster::stroke_ellipse(stroke_canvas, rx + 2, ry + 2, rx, ry, edge_color);
        REQUIRE(stroke.written_once());
        REQUIRE(stroke.touched() == outline);
    }
}

TEST_CASE("A thick outline is the ring between two filled conics, each pixel once") {
    for (int width = 2; width <= 7; ++width) {
        for (int r = 0; r <= 30; r += 3) {
            CAPTURE(width, r);
            const int outer = r + width / 2;
            const int inner = outer - width;
            const int size = 2 * outer + 5;
            const int c = outer + 2;
            const PixelSet ring =
                set_minus(hull_rows(seed_circle(c, c, outer)),
                          inner >= 0 ? hull_rows(seed_circle(c, c, inner)) : PixelSet{});
            Image image(size, size);
            Canvas canvas = image.canvas();
            raster::stroke_circle(canvas, c, c, r, edge_color, width);
            REQUIRE(image.written_once());
            REQUIRE(image.touched() == ring);

            const int ry = r / 2 + 1;
            const int outer_y = ry + width / 2;
            const int inner_y = outer_y - width;
            const PixelSet ellipse_ring =
                set_minus(hull_rows(seed_ellipse(c, c, outer, outer_y)),
                          inner >= 1 && inner_y >= 1 ? hull_rows(seed_ellipse(c, c, inner, inner_y))
                                                     : PixelSet{});
            Image ellipse_image(size, size);
            Canvas ellipse_canvas = ellipse_image.canvas();
            raster::stroke_ellipse(ellipse_canvas, c, c, r, ry, edge_color, width);
            REQUIRE(ellipse_image.written_once());
            REQUIRE(ellipse_image.touched() == ellipse_ring);
        }
    }
}

namespace {

double angle_of(const Pixel& p, int cx, int cy, int rx, int ry) {
    return raster::elliptic_angle(p.first - cx, p.second - cy, rx, ry);
}

// The arc as the brute-force filter of the full outline.
PixelSet arc_oracle(const PixelSet& outline, int cx, int cy, int rx, int ry,
                    const ArcRange& range) {
    if (range.empty()) {
        return {};
    }
    return filter(outline, [&](const Pixel& p) {
        return (p.first == cx && p.second == cy) || range.contains(angle_of(p, cx, cy, rx, ry));
    });
}

// Which outline pixels may be the end points: the smallest angle at or after start (else the
// smallest), the largest at or before end (else the largest).
std::pair<PixelSet, PixelSet> end_point_oracle(const PixelSet& outline, int cx, int cy, int rx,
                                               int ry, const ArcRange& range) {
    const double end = range.end >= 360.0 ? range.end - 360.0 : range.end;
    double best_start = INFINITY;
    double smallest = INFINITY;
    double best_end = -INFINITY;
    double largest = -INFINITY;
    for (const Pixel& p : outline) {
        const double t = angle_of(p, cx, cy, rx, ry);
        smallest = std::min(smallest, t);
        largest = std::max(largest, t);
        if (t >= range.start) {
            best_start = std::min(best_start, t);
        }
        if (t <= end) {
            best_end = std::max(best_end, t);
        }
    }
    const double start_angle = std::isinf(best_start) ? smallest : best_start;
    const double end_angle = std::isinf(best_end) ? largest : best_end;
    return {
        filter(outline, [&](const Pixel& p) { return angle_of(p, cx, cy, rx, ry) == start_angle; }),
        filter(outline, [&](const Pixel& p) { return angle_of(p, cx, cy, rx, ry) == end_angle; })};
}

ArcRange random_range(SplitMix64& random) {
    switch (random.range(0, 5)) {
    case 0: // whole degrees, as BGI scripts give them
        return ArcRange::from_degrees(random.range(-360, 720), random.range(-360, 720));
    case 1:
        return ArcRange::from_degrees(45.0 * random.range(0, 8), 45.0 * random.range(0, 8));
    default:
        return ArcRange::from_degrees(random.uniform(-400.0, 400.0), random.uniform(-400.0, 400.0));
    }
}

} // namespace

TEST_CASE("Arcs are the outline pixels whose angle lies in the range, each once") {
    const std::uint64_t seed = 31337;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 400; ++i) {
        const bool circle = i % 2 == 0;
        const int rx = random.range(0, i < 40 ? 6 : 60);
        const int ry = circle ? rx : random.range(0, 60);
        const ArcRange range = random_range(random);
        CAPTURE(circle, rx, ry, range.start, range.end, range.full);
        const int w = 2 * rx + 5;
        const int h = 2 * ry + 5;
        const int cx = rx + 2;
        const int cy = ry + 2;
        const PixelSet outline = circle ? seed_circle(cx, cy, rx) : seed_ellipse(cx, cy, rx, ry);
        Image image(w, h);
        Canvas canvas = image.canvas();
        const ArcCoords coords =
            circle ? raster::stroke_arc(canvas, cx, cy, rx, range.start, range.end, edge_color)
                   : raster::stroke_elliptical_arc(canvas, cx, cy, rx, ry, range.start, range.end,
                                                   edge_color);
        REQUIRE(image.written_once());
        const PixelSet arc = image.touched();
        REQUIRE(arc == arc_oracle(outline, cx, cy, rx, ry, range));
        REQUIRE(std::includes(outline.begin(), outline.end(), arc.begin(), arc.end()));

        const auto [starts, ends] = end_point_oracle(outline, cx, cy, rx, ry, range);
        const Pixel start{coords.xstart, coords.ystart};
        const Pixel end{coords.xend, coords.yend};
        CHECK(coords.x == cx);
        CHECK(coords.y == cy);
        if ((rx == 0 || ry == 0) && rx + ry > 0) {
            // Degenerate: BGI's parametric point, on the line.
            CHECK(outline.count(start) == 1);
            CHECK(outline.count(end) == 1);
        } else {
            CHECK(starts.count(start) == 1);
            CHECK(ends.count(end) == 1);
            if (!arc.empty() && !range.full) {
                CHECK(arc.count(start) == 1);
                CHECK(arc.count(end) == 1);
            }
        }
    }
}

TEST_CASE("Arcs covering 360 degrees, or two halves, give the full outline; 300 to 60 passes 0") {
    for (int r = 1; r <= 40; ++r) {
        CAPTURE(r);
        const int size = 2 * r + 5;
        const int c = r + 2;
        const PixelSet outline = seed_circle(c, c, r);
        Image full(size, size);
        Canvas full_canvas = full.canvas();
        const ArcCoords coords = raster::stroke_arc(full_canvas, c, c, r, 0.0, 360.0, edge_color);
        REQUIRE(full.touched() == outline);
        REQUIRE(coords == ArcCoords{c, c, c + r, c, c + r, c});

        Image halves(size, size);
        Canvas halves_canvas = halves.canvas();
        raster::stroke_arc(halves_canvas, c, c, r, 0.0, 180.0, df::colors::white);
        raster::stroke_arc(halves_canvas, c, c, r, 180.0, 360.0, df::colors::white);
        REQUIRE(halves.touched() == outline);

        Image wrap(size, size);
        Canvas wrap_canvas = wrap.canvas();
        raster::stroke_arc(wrap_canvas, c, c, r, 300.0, 60.0, edge_color);
        REQUIRE(wrap.touched().count({c + r, c}) == 1);
        REQUIRE(wrap.touched().count({c - r, c}) == 0);

        Image none(size, size);
        Canvas none_canvas = none.canvas();
        raster::stroke_arc(none_canvas, c, c, r, 45.0, 45.0, edge_color);
        raster::fill_pie_slice(none_canvas, c, c, r, 45.0, 45.0, Paint::solid(fill_color),
                               edge_color);
        REQUIRE(none.touched().empty());
    }
}

TEST_CASE("Pie slices and sectors: the wedge of the fill, outlined by the arc and two radii") {
    const std::uint64_t seed = 777;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 300; ++i) {
        const bool circle = i % 2 == 0;
        const int rx = random.range(0, i < 30 ? 5 : 50);
        const int ry = circle ? rx : random.range(0, 50);
        const ArcRange range = random_range(random);
        CAPTURE(circle, rx, ry, range.start, range.end, range.full);
        const int w = 2 * rx + 5;
        const int h = 2 * ry + 5;
        const int cx = rx + 2;
        const int cy = ry + 2;
        const PixelSet outline = circle ? seed_circle(cx, cy, rx) : seed_ellipse(cx, cy, rx, ry);
        const PixelSet wedge =
            range.empty() ? PixelSet{} : filter(hull_rows(outline), [&](const Pixel& p) {
                return (p.first == cx && p.second == cy) ||
                       range.contains(angle_of(p, cx, cy, rx, ry));
            });
        auto draw = [&](Canvas& canvas, std::optional<Color> edge) {
            return circle ? raster::fill_pie_slice(canvas, cx, cy, rx, range.start, range.end,
                                                   Paint::solid(fill_color), edge)
                          : raster::fill_sector(canvas, cx, cy, rx, ry, range.start, range.end,
                                                Paint::solid(fill_color), edge);
        };
        Image plain(w, h);
        Canvas plain_canvas = plain.canvas();
        draw(plain_canvas, std::nullopt);
        REQUIRE(plain.written_once());
        REQUIRE(plain.touched() == wedge);

        Image outlined(w, h);
        Canvas outlined_canvas = outlined.canvas();
        const ArcCoords coords = draw(outlined_canvas, edge_color);
        REQUIRE(outlined.written_once());
        PixelSet edge;
        if (!range.empty()) {
            edge = set_union(arc_oracle(outline, cx, cy, rx, ry, range),
                             set_union(bresenham(cx, cy, coords.xstart - cx, coords.ystart - cy),
                                       bresenham(cx, cy, coords.xend - cx, coords.yend - cy)));
        }
        REQUIRE(outlined.with(edge_once) == edge);
        REQUIRE(outlined.with(fill_once) == set_minus(wedge, edge));
    }
}

TEST_CASE("Opaque outlines, the fast path, equal the seed's pixels whole and clipped") {
    const std::uint64_t seed = 2024;
    CAPTURE(seed);
    SplitMix64 random{seed};
    for (int i = 0; i < 200; ++i) {
        const bool circle = i % 2 == 0;
        const int rx = random.range(0, 40);
        const int ry = circle ? rx : random.range(0, 40);
        // Centres inside and near the edges of a 60x50 canvas: whole and clipped conics.
        const int cx = random.range(-10, 70);
        const int cy = random.range(-10, 60);
        CAPTURE(circle, rx, ry, cx, cy);
        Image image(60, 50);
        Canvas canvas = image.canvas();
        circle ? raster::stroke_circle(canvas, cx, cy, rx, df::colors::white)
               : raster::stroke_ellipse(canvas, cx, cy, rx, ry, df::colors::white);
        const PixelSet expected = filter(
            circle ? seed_circle(cx, cy, rx) : seed_ellipse(cx, cy, rx, ry), [](const Pixel& p) {
                return p.first >= 0 && p.first < 60 && p.second >= 0 && p.second < 50;
            });
        REQUIRE(image.touched() == expected);
    }
}

TEST_CASE("Patterned fills keep the framebuffer-anchored pattern") {
    Image image(16, 16);
    Canvas canvas = image.canvas();
    // Vertical stripes: bit 7 - (x & 7) set for even x.
    const Paint stripes =
        Paint::with_pattern(df::colors::white, df::colors::blue, 0xAAAAAAAAAAAAAAAAull);
    raster::fill_circle(canvas, 8, 8, 6, stripes);
    for (const Pixel& p : hull_rows(seed_circle(8, 8, 6))) {
        const Color expected = p.first % 2 == 0 ? df::colors::white : df::colors::blue;
        REQUIRE(image.at(p.first, p.second) == expected.argb);
    }
    Image outlined(16, 16);
    Canvas outlined_canvas = outlined.canvas();
    raster::fill_ellipse(outlined_canvas, 8, 8, 7, 4, stripes, df::colors::red);
    const PixelSet outline = seed_ellipse(8, 8, 7, 4);
    for (const Pixel& p : hull_rows(outline)) {
        const Color expected = outline.count(p) != 0 ? df::colors::red
                               : p.first % 2 == 0    ? df::colors::white
                                                     : df::colors::blue;
        REQUIRE(outlined.at(p.first, p.second) == expected.argb);
    }
}

// ---------------------------------------------------------------------------------------------
// Large, huge and degenerate inputs

TEST_CASE("Conics above the walk limit draw exactly the walked pixels inside the clip box") {
    Image image(120, 90);
    const DeviceBox clip{10, 5, 109, 79};
    struct Case {
        int cx, cy, rx, ry;
    };
    const Case cases[] = {{60, -2960, 3000, 3000}, {-2950, 40, 3000, 3000}, {60, 40, 3000, 3000},
                          {3100, 40, 3050, 2500},  {60, -2400, 5000, 2450}, {60, 45, 2600, 40},
                          {-2040, 30, 2100, 2100}};
    for (const Case& k : cases) {
        CAPTURE(k.cx, k.cy, k.rx, k.ry);
        const bool circle = k.rx == k.ry;
        const PixelSet full =
            circle ? seed_circle(k.cx, k.cy, k.rx) : seed_ellipse(k.cx, k.cy, k.rx, k.ry);
        auto visible = [&](const PixelSet& pixels) {
            return filter(pixels, [&](const Pixel& p) { return clip.contains(p.first, p.second); });
        };
        Image stroke(120, 90);
        Canvas stroke_canvas(stroke.framebuffer.view(), clip);
        circle ? raster::stroke_circle(stroke_canvas, k.cx, k.cy, k.rx, edge_color)
               : raster::stroke_ellipse(stroke_canvas, k.cx, k.cy, k.rx, k.ry, edge_color);
        REQUIRE(stroke.written_once());
        REQUIRE(stroke.touched() == visible(full));

        Image fill(120, 90);
        Canvas fill_canvas(fill.framebuffer.view(), clip);
        circle ? raster::fill_circle(fill_canvas, k.cx, k.cy, k.rx, Paint::solid(fill_color),
                                     edge_color)
               : raster::fill_ellipse(fill_canvas, k.cx, k.cy, k.rx, k.ry, Paint::solid(fill_color),
                                      edge_color);
        REQUIRE(fill.written_once());
        REQUIRE(fill.with(edge_once) == visible(full));
        // Rows of the fill: between the outline's extreme pixels in the whole row.
        REQUIRE(fill.touched() == hull_rows(full, clip));

        const ArcRange range = ArcRange::from_degrees(20.0, 250.0);
        Image arc(120, 90);
        Canvas arc_canvas(arc.framebuffer.view(), clip);
        circle ? (void)raster::stroke_arc(arc_canvas, k.cx, k.cy, k.rx, 20.0, 250.0, edge_color)
               : (void)raster::stroke_elliptical_arc(arc_canvas, k.cx, k.cy, k.rx, k.ry, 20.0,
                                                     250.0, edge_color);
        REQUIRE(arc.written_once());
        REQUIRE(arc.touched() == visible(arc_oracle(full, k.cx, k.cy, k.rx, k.ry, range)));
    }
}

TEST_CASE("Huge, far and degenerate conics stay inside the canvas and finish") {
    // A 32x24 canvas inside a 48x40 framebuffer: the 8-pixel border must stay untouched.
    constexpr std::uint32_t guard = 0xFF123456u;
    Framebuffer framebuffer(48, 40, Color{guard});
    const df::PixelView inner{framebuffer.data() + 8 * 48 + 8, 32, 24, 48};
    Canvas canvas(inner);
    const Paint paint = Paint::solid(df::colors::white);
    const int big = 1'000'000'000;
    const int values[] = {INT_MIN, -big, -5, 0, 16, 31, big, INT_MAX};
    const int radii[] = {-1, 0, 1, 40, 3000, big, INT_MAX};
    for (const int cx : values) {
        for (const int cy : values) {
            for (const int r : radii) {
                CAPTURE(cx, cy, r);
                raster::stroke_circle(canvas, cx, cy, r, df::colors::red);
                raster::stroke_circle(canvas, cx, cy, r, df::colors::red, 5);
                raster::fill_circle(canvas, cx, cy, r, paint, df::colors::red);
                raster::stroke_ellipse(canvas, cx, cy, r, 7, df::colors::red);
                raster::stroke_ellipse(canvas, cx, cy, 3, r, df::colors::red, 3);
                raster::fill_ellipse(canvas, cx, cy, r, r / 3, paint);
                raster::stroke_arc(canvas, cx, cy, r, 10.0, 300.0, df::colors::red, 2);
                raster::stroke_elliptical_arc(canvas, cx, cy, r, 20, 200.0, 100.0, df::colors::red);
                raster::fill_pie_slice(canvas, cx, cy, r, 30.0, 200.0, paint, df::colors::red);
                raster::fill_sector(canvas, cx, cy, 9, r, -1e300, 1e300, paint, df::colors::red);
                raster::fill_sector(canvas, cx, cy, r, 0, 0.0, 90.0, paint, df::colors::red);
            }
        }
    }
    for (int r = 0; r < 40; ++r) {
        for (int x = 0; x < 48; ++x) {
            if (r < 8 || r >= 32 || x < 8 || x >= 40) {
                REQUIRE(framebuffer.at(x, r) == guard);
            }
        }
    }
}

TEST_CASE("A huge circle fills the canvas, and its visible edge is where the equation says") {
    Framebuffer framebuffer(32, 24, black);
    Canvas canvas(framebuffer.view());
    raster::fill_circle(canvas, 16, 12, 1'000'000'000, Paint::solid(df::colors::white));
    for (int r = 0; r < 24; ++r) {
        for (int x = 0; x < 32; ++x) {
            REQUIRE(framebuffer.at(x, r) == df::colors::white.argb);
        }
    }
    // Centre a radius to the left: the rightmost pixel (cx + r, cy) lands on x = 20, and the
    // rows nearby are within a pixel of it (the circle is almost vertical there).
    Framebuffer edge(32, 24, black);
    Canvas edge_canvas(edge.view());
    const int r = 1'000'000'000;
    raster::stroke_circle(edge_canvas, 20 - r, 12, r, df::colors::white);
    const int bottom_row = 23; // memory row of device row 0
    CHECK(edge.at(20, bottom_row - 12) == df::colors::white.argb);
    for (int y = 0; y < 24; ++y) {
        int count = 0;
        for (int x = 0; x < 32; ++x) {
            count += edge.at(x, bottom_row - y) == df::colors::white.argb ? 1 : 0;
        }
        CHECK(count == 1);
        CHECK(edge.at(20, bottom_row - y) == df::colors::white.argb);
    }
    const ArcCoords coords =
        raster::circle_arc_coords(0, 0, r, ArcRange::from_degrees(90.0, 180.0));
    CHECK(coords == ArcCoords{0, 0, 0, r, -r, 0});
}
