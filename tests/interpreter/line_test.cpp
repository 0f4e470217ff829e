// Tests of the line rasterizers: exact pixel art, agreement with textbook Bresenham and DDA,
// direction symmetry, clipping that keeps pixels and pattern phases, wide lines and polylines,
// translucency, and safety against huge and non-finite coordinates.
#include "raster/line.hpp"

#include <df/framebuffer.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::LineAlgorithm;
using df::Point;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::PolylineClosure;
using df::raster::Stroke;

namespace {

constexpr Color black = df::colors::black;
constexpr Color white = df::colors::white;

using SplitMix64 = df_test::SplitMix64;

using Pixel = std::pair<int, int>;
using Pixels = std::vector<Pixel>;

// The picture as text, top row first: '#' where the pixel is not the background.
std::string ascii(const Framebuffer& fb, Color background = black) {
    std::string text;
    for (int r = 0; r < fb.height(); ++r) {
        for (int x = 0; x < fb.width(); ++x) {
            text += fb.at(x, r) == background.argb ? '.' : '#';
        }
        text += '\n';
    }
    return text;
}

// Pixels plotted by a walker, drawn as text on a width x height grid (device y up).
template <class Walk>
std::string ascii_walk(int width, int height, Walk&& walk) {
    std::vector<std::string> rows(static_cast<std::size_t>(height), std::string(width, '.'));
    walk([&](int x, int y) {
        rows.at(static_cast<std::size_t>(height - 1 - y)).at(static_cast<std::size_t>(x)) = '#';
    });
    std::string text;
    for (const auto& row : rows) {
        text += row + '\n';
    }
    return text;
}

// The textbook Bresenham of the seeds: store the end point with the lower major coordinate
// first, then step the major axis, p = 2·dminor - dmajor, "if p < 0 keep the minor coordinate,
// otherwise step it".
Pixels textbook_bresenham(int x1, int y1, int x2, int y2) {
    const bool steep = std::abs(y2 - y1) > std::abs(x2 - x1);
    if (steep) {
        std::swap(x1, y1);
        std::swap(x2, y2);
    }
    if (x1 > x2) {
        std::swap(x1, x2);
        std::swap(y1, y2);
    }
    const int dx = x2 - x1;
    const int dy = std::abs(y2 - y1);
    const int sy = y2 >= y1 ? 1 : -1;
    int p = 2 * dy - dx;
    int y = y1;
    Pixels pixels;
    for (int x = x1; x <= x2; ++x) {
        pixels.push_back(steep ? Pixel{y, x} : Pixel{x, y});
        if (p >= 0) {
            y += sy;
            p -= 2 * dx;
        }
        p += 2 * dy;
    }
    return pixels;
}

// The textbook DDA of the seeds: steps = max(|dx|, |dy|), pixel k at (x1 + k·dx/steps,
// y1 + k·dy/steps) rounded half up. Each position is computed with one division rather than by
// accumulating the increment, so no rounding error decides a tie.
Pixels textbook_dda(int x1, int y1, int x2, int y2) {
    const int dx = x2 - x1;
    const int dy = y2 - y1;
    const int steps = std::max(std::abs(dx), std::abs(dy));
    Pixels pixels;
    for (int k = 0; k <= steps; ++k) {
        const double x = steps == 0 ? x1 : x1 + static_cast<double>(k * dx) / steps;
        const double y = steps == 0 ? y1 : y1 + static_cast<double>(k * dy) / steps;
        pixels.emplace_back(static_cast<int>(std::floor(x + 0.5)),
                            static_cast<int>(std::floor(y + 0.5)));
    }
    return pixels;
}

Pixels walked(LineAlgorithm algorithm, int x0, int y0, int x1, int y1) {
    Pixels pixels;
    auto plot = [&](int x, int y) {
        pixels.emplace_back(x, y);
    };
    if (algorithm == LineAlgorithm::Bresenham) {
        df::raster::bresenham_line(x0, y0, x1, y1, plot);
    } else {
        df::raster::dda_line(x0, y0, x1, y1, plot);
    }
    return pixels;
}

Pixels sorted(Pixels pixels) {
    std::sort(pixels.begin(), pixels.end());
    return pixels;
}

// A framebuffer with the stroke drawn, with a clip box (default: all of it).
Framebuffer drawn(int width, int height, Point a, Point b, const Stroke& stroke, int phase = 0,
                  const DeviceBox* clip = nullptr) {
    Framebuffer fb(width, height, black);
    Canvas canvas = clip ? Canvas(fb.view(), *clip) : Canvas(fb.view());
    df::raster::stroke_line(canvas, a, b, stroke, phase);
    return fb;
}

// The reference stroke of one line, plainly: the textbook walk from a's pixel, bit
// 15 - (phase + k) mod 16 of the mask for step k, a run of `width` pixels across the major
// axis from centre - (width-1)/2, kept where it falls inside the box.
void reference_stroke(Framebuffer& fb, Point a, Point b, const Stroke& stroke, int phase,
                      const DeviceBox& box) {
    const int x0 = static_cast<int>(std::floor(a.x));
    const int y0 = static_cast<int>(std::floor(a.y));
    const int x1 = static_cast<int>(std::floor(b.x));
    const int y1 = static_cast<int>(std::floor(b.y));
    Pixels pixels = stroke.algorithm == LineAlgorithm::Bresenham
                        ? textbook_bresenham(x0, y0, x1, y1)
                        : textbook_dda(x0, y0, x1, y1);
    if (pixels.front() != Pixel{x0, y0}) {
        std::reverse(pixels.begin(), pixels.end());
    }
    const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        const int bit = 15 - static_cast<int>((static_cast<std::size_t>(phase) + k) % 16);
        if (!((stroke.mask >> bit) & 1)) {
            continue;
        }
        for (int i = -(stroke.width - 1) / 2; i <= stroke.width / 2; ++i) {
            const int x = pixels[k].first + (x_major ? 0 : i);
            const int y = pixels[k].second + (x_major ? i : 0);
            if (box.contains(x, y)) {
                fb.view().at(x, fb.height() - 1 - y) = stroke.color.argb;
            }
        }
    }
}

// Equal pictures; on a difference both are printed as text (then the exact values differ
// where the text agrees).
void require_same(const Framebuffer& actual, const Framebuffer& expected) {
    if (actual != expected) {
        const std::string actual_text = ascii(actual);
        const std::string expected_text = ascii(expected);
        CHECK(actual_text == expected_text);
        REQUIRE(actual == expected);
    }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Tier 1: exact pixel art.

TEST_CASE("Bresenham lines in each octant, drawn from the origin pixel") {
    auto art = [](int x0, int y0, int x1, int y1) {
        return ascii_walk(7, 7,
                          [&](auto plot) { df::raster::bresenham_line(x0, y0, x1, y1, plot); });
    };
    // Octant 1 (0 < slope < 1): offset k·2/6 rounded, k = 3 exactly 1.
    CHECK(art(0, 0, 6, 2) == ".......\n"
                             ".......\n"
                             ".......\n"
                             ".......\n"
                             ".....##\n"
                             "..###..\n"
                             "##.....\n");
    // Octant 2 (slope > 1).
    CHECK(art(0, 0, 2, 6) == "..#....\n"
                             "..#....\n"
                             ".#.....\n"
                             ".#.....\n"
                             ".#.....\n"
                             "#......\n"
                             "#......\n");
    // Octants 3 and 4, from (6, 0) leftwards.
    CHECK(art(6, 0, 4, 6) == "....#..\n"
                             "....#..\n"
                             ".....#.\n"
                             ".....#.\n"
                             ".....#.\n"
                             "......#\n"
                             "......#\n");
    CHECK(art(6, 0, 0, 2) == ".......\n"
                             ".......\n"
                             ".......\n"
                             ".......\n"
                             "##.....\n"
                             "..###..\n"
                             ".....##\n");
    // Octants 5 and 6, from (6, 6) down-left.
    CHECK(art(6, 6, 0, 4) == ".....##\n"
                             "..###..\n"
                             "##.....\n"
                             ".......\n"
                             ".......\n"
                             ".......\n"
                             ".......\n");
    CHECK(art(6, 6, 4, 0) == "......#\n"
                             "......#\n"
                             ".....#.\n"
                             ".....#.\n"
                             ".....#.\n"
                             "....#..\n"
                             "....#..\n");
    // Octants 7 and 8, from (0, 6) down-right.
    CHECK(art(0, 6, 2, 0) == "#......\n"
                             "#......\n"
                             ".#.....\n"
                             ".#.....\n"
                             ".#.....\n"
                             "..#....\n"
                             "..#....\n");
    CHECK(art(0, 6, 6, 4) == "##.....\n"
                             "..###..\n"
                             ".....##\n"
                             ".......\n"
                             ".......\n"
                             ".......\n"
                             ".......\n");
}

TEST_CASE("Bresenham breaks a tie towards the end point with the larger major coordinate, DDA "
          "towards the larger minor coordinate") {
    // (0, 1) to (4, 0): at x = 2 the line is at y = 0.5 exactly.
    const auto bresenham =
        ascii_walk(5, 2, [](auto plot) { df::raster::bresenham_line(0, 1, 4, 0, plot); });
    const auto bresenham_reversed =
        ascii_walk(5, 2, [](auto plot) { df::raster::bresenham_line(4, 0, 0, 1, plot); });
    CHECK(bresenham == "##...\n"
                       "..###\n");
    CHECK(bresenham_reversed == bresenham);
    const auto dda = ascii_walk(5, 2, [](auto plot) { df::raster::dda_line(0, 1, 4, 0, plot); });
    const auto dda_reversed =
        ascii_walk(5, 2, [](auto plot) { df::raster::dda_line(4, 0, 0, 1, plot); });
    CHECK(dda == "###..\n"
                 "...##\n");
    CHECK(dda_reversed == dda);
}

TEST_CASE("A dotted and a dashed line follow the BGI masks bit 15 first") {
    Stroke stroke;
    stroke.mask = df::line_style_mask(df::LineStyle::Dotted, 0); // 0xCCCC
    CHECK(ascii(drawn(20, 1, {0, 0}, {19.9, 0.5}, stroke)) == "##..##..##..##..##..\n");
    stroke.mask = df::line_style_mask(df::LineStyle::Dashed, 0); // 0xF8F8
    CHECK(ascii(drawn(20, 1, {0, 0}, {19, 0}, stroke)) == "#####...#####...####\n");
    // The phase says where in the mask the first pixel is.
    CHECK(ascii(drawn(20, 1, {0, 0}, {19, 0}, stroke, 6)) == "..#####...#####...##\n");
}

TEST_CASE("A width-3 line is a vertical run of three pixels centred on each Bresenham pixel") {
    Stroke stroke;
    stroke.width = 3;
    // Centres: x 1-2 at y 1, x 3-6 at y 2, x 7-8 at y 3.
    CHECK(ascii(drawn(10, 6, {1, 1}, {8, 3}, stroke)) == "..........\n"
                                                         ".......##.\n"
                                                         "...######.\n"
                                                         ".########.\n"
                                                         ".######...\n"
                                                         ".##.......\n");
}

TEST_CASE("An even width puts the extra pixel above an x-major line and right of a y-major one") {
    Stroke stroke;
    stroke.width = 2;
    CHECK(ascii(drawn(6, 4, {1, 1}, {4, 1}, stroke)) == "......\n"
                                                        ".####.\n"
                                                        ".####.\n"
                                                        "......\n");
    CHECK(ascii(drawn(4, 5, {1, 1}, {1, 3}, stroke)) == "....\n"
                                                        ".##.\n"
                                                        ".##.\n"
                                                        ".##.\n"
                                                        "....\n");
}

TEST_CASE("A wide polyline corner is closed by the round join") {
    Framebuffer fb(9, 8, black);
    Canvas canvas(fb.view());
    Stroke stroke;
    stroke.width = 3;
    const Point corner[] = {{1.5, 1.5}, {6.5, 1.5}, {6.5, 6.5}};
    int phase = 0;
    df::raster::stroke_polyline(canvas, corner, PolylineClosure::Open, stroke, phase);
    // Without the join the two pixels right of the corner, (7, 0) and (7, 1), would be missing.
    CHECK(ascii(fb) == ".........\n"
                       ".....###.\n"
                       ".....###.\n"
                       ".....###.\n"
                       ".....###.\n"
                       ".#######.\n"
                       ".#######.\n"
                       ".#######.\n");
    CHECK(phase == 11); // 6 + 5 pixels
}

TEST_CASE("A dotted polyline runs its pattern on around the corner, drawing the vertex once") {
    Framebuffer fb(6, 6, black);
    Canvas canvas(fb.view());
    Stroke stroke;
    stroke.mask = 0xAAAA; // every other pixel
    const Point corner[] = {{0, 0}, {4, 0}, {4, 5}};
    int phase = 0;
    df::raster::stroke_polyline(canvas, corner, PolylineClosure::Open, stroke, phase);
    // Pixels 0…4 along the bottom, then 5…9 up the side: even ones are set.
    CHECK(ascii(fb) == "......\n"
                       "....#.\n"
                       "......\n"
                       "....#.\n"
                       "......\n"
                       "#.#.#.\n");
    CHECK(phase == 10);
}

TEST_CASE("A closed polyline leaves out the repeated first vertex") {
    Framebuffer fb(5, 4, black);
    Canvas canvas(fb.view());
    Stroke stroke;
    stroke.mask = 0xAAAA;
    const Point square[] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
    int phase = 0;
    df::raster::stroke_polyline(canvas, square, PolylineClosure::Closed, stroke, phase);
    // 12 pixels around the square, the first vertex once: indices 0…11, even ones set.
    CHECK(ascii(fb) == ".#.#.\n"
                       "#....\n"
                       "...#.\n"
                       "#.#..\n");
    CHECK(phase == 12);
}

// ---------------------------------------------------------------------------------------------
// Tier 2: properties against plain oracles.

TEST_CASE(
    "Bresenham and DDA walkers cover the textbook pixels, in order from the first end point") {
    const std::uint64_t seed = 20240601;
    SplitMix64 random{seed};
    for (int i = 0; i < 100000; ++i) {
        // Mostly short lines in all octants; every 64th one long.
        const int reach = i % 64 == 0 ? 500 : 40;
        const int x0 = random.range(-reach, reach);
        const int y0 = random.range(-reach, reach);
        const int x1 = random.range(-reach, reach);
        const int y1 = random.range(-reach, reach);
        for (const auto algorithm : {LineAlgorithm::Bresenham, LineAlgorithm::Dda}) {
            const Pixels pixels = walked(algorithm, x0, y0, x1, y1);
            Pixels textbook = algorithm == LineAlgorithm::Bresenham
                                  ? textbook_bresenham(x0, y0, x1, y1)
                                  : textbook_dda(x0, y0, x1, y1);
            if (textbook.front() != Pixel{x0, y0}) {
                std::reverse(textbook.begin(), textbook.end()); // the textbook walks from the left
            }
            if (pixels != textbook) {
                CAPTURE(seed, i, x0, y0, x1, y1, static_cast<int>(algorithm));
                REQUIRE(sorted(pixels) == sorted(textbook));
                REQUIRE(pixels == textbook); // same pixels, but not in order from (x0, y0)
            }
        }
    }
}

TEST_CASE("Bresenham and DDA lines from B to A cover the same pixels as from A to B") {
    const std::uint64_t seed = 7;
    SplitMix64 random{seed};
    for (int i = 0; i < 100000; ++i) {
        const int x0 = random.range(-30, 30);
        const int y0 = random.range(-30, 30);
        const int x1 = random.range(-30, 30);
        const int y1 = random.range(-30, 30);
        for (const auto algorithm : {LineAlgorithm::Bresenham, LineAlgorithm::Dda}) {
            const Pixels forward = walked(algorithm, x0, y0, x1, y1);
            Pixels backward = walked(algorithm, x1, y1, x0, y0);
            std::reverse(backward.begin(), backward.end());
            if (forward != backward) {
                CAPTURE(seed, i, x0, y0, x1, y1, static_cast<int>(algorithm));
                REQUIRE(forward == backward);
            }
        }
    }
}

TEST_CASE("stroke_line draws the textbook pixels with the pattern, width and phase") {
    const std::uint64_t seed = 99;
    SplitMix64 random{seed};
    const DeviceBox all{0, 0, 63, 47};
    for (int i = 0; i < 3000; ++i) {
        const Point a{random.uniform(0, 64), random.uniform(0, 48)};
        const Point b{random.uniform(0, 64), random.uniform(0, 48)};
        Stroke stroke;
        stroke.color = white;
        stroke.mask = static_cast<std::uint16_t>(random.next());
        stroke.width = random.range(1, 5);
        stroke.algorithm = random.range(0, 1) ? LineAlgorithm::Dda : LineAlgorithm::Bresenham;
        const int phase = random.range(0, 15);
        Framebuffer expected(64, 48, black);
        reference_stroke(expected, a, b, stroke, phase, all);
        Framebuffer actual(64, 48, black);
        Canvas canvas(actual.view());
        int next_phase = phase;
        df::raster::stroke_line(canvas, a, b, stroke, next_phase);
        CAPTURE(seed, i, a.x, a.y, b.x, b.y, stroke.mask, stroke.width, phase);
        require_same(actual, expected);
        const int steps = std::max(
            std::abs(static_cast<int>(std::floor(b.x)) - static_cast<int>(std::floor(a.x))),
            std::abs(static_cast<int>(std::floor(b.y)) - static_cast<int>(std::floor(a.y))));
        CHECK(next_phase == (phase + steps + 1) % 16);
    }
}

TEST_CASE("A clipped line keeps exactly the unclipped pixels inside the clip box, pattern "
          "phases included") {
    const std::uint64_t seed = 1234;
    SplitMix64 random{seed};
    for (int i = 0; i < 10000; ++i) {
        // End points well outside the 80x60 canvas, clip boxes anywhere in it.
        const Point a{random.uniform(-200, 280), random.uniform(-200, 260)};
        const Point b{random.uniform(-200, 280), random.uniform(-200, 260)};
        const int cx0 = random.range(0, 79);
        const int cy0 = random.range(0, 59);
        const DeviceBox clip{cx0, cy0, random.range(cx0, 79), random.range(cy0, 59)};
        Stroke stroke;
        stroke.color = white;
        stroke.mask =
            i % 3 == 0 ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(random.next());
        stroke.width = i % 2 == 0 ? 1 : random.range(2, 6);
        stroke.algorithm = random.range(0, 1) ? LineAlgorithm::Dda : LineAlgorithm::Bresenham;
        const int phase = random.range(0, 15);
        Framebuffer expected(80, 60, black);
        reference_stroke(expected, a, b, stroke, phase, clip);
        const Framebuffer actual = drawn(80, 60, a, b, stroke, phase, &clip);
        CAPTURE(seed, i, a.x, a.y, b.x, b.y, clip.x0, clip.y0, clip.x1, clip.y1, stroke.mask,
                stroke.width, phase);
        require_same(actual, expected);
    }
}

TEST_CASE("draw_line is the solid 1-pixel stroke") {
    const std::uint64_t seed = 5;
    SplitMix64 random{seed};
    for (int i = 0; i < 5000; ++i) {
        const Point a{random.uniform(-100, 200), random.uniform(-100, 150)};
        const Point b{random.uniform(-100, 200), random.uniform(-100, 150)};
        const auto algorithm = i % 2 ? LineAlgorithm::Dda : LineAlgorithm::Bresenham;
        Framebuffer expected(100, 50, black);
        Stroke stroke;
        stroke.algorithm = algorithm;
        reference_stroke(expected, a, b, stroke, 0, {0, 0, 99, 49});
        Framebuffer actual(100, 50, black);
        Canvas canvas(actual.view());
        df::raster::draw_line(canvas, a, b, white, algorithm);
        CAPTURE(seed, i, a.x, a.y, b.x, b.y);
        require_same(actual, expected);
    }
}

TEST_CASE("A clipped polyline keeps exactly the unclipped pixels inside the clip box") {
    const std::uint64_t seed = 4321;
    SplitMix64 random{seed};
    for (int i = 0; i < 3000; ++i) {
        std::vector<Point> points(static_cast<std::size_t>(random.range(1, 7)));
        for (auto& p : points) {
            p = {random.uniform(8, 92), random.uniform(8, 72)};
        }
        const auto closure = random.range(0, 1) ? PolylineClosure::Closed : PolylineClosure::Open;
        const int cx0 = random.range(0, 99);
        const int cy0 = random.range(0, 79);
        const DeviceBox clip{cx0, cy0, random.range(cx0, 99), random.range(cy0, 79)};
        Stroke stroke;
        stroke.color = white;
        stroke.mask = i % 2 ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(random.next());
        stroke.width = random.range(1, 7);
        const int phase = random.range(0, 15);
        Framebuffer whole(100, 80, black);
        Canvas whole_canvas(whole.view());
        int whole_phase = phase;
        df::raster::stroke_polyline(whole_canvas, points, closure, stroke, whole_phase);
        Framebuffer clipped(100, 80, black);
        Canvas clipped_canvas(clipped.view(), clip);
        int clipped_phase = phase;
        df::raster::stroke_polyline(clipped_canvas, points, closure, stroke, clipped_phase);
        Framebuffer expected(100, 80, black);
        for (int y = clip.y0; y <= clip.y1; ++y) {
            for (int x = clip.x0; x <= clip.x1; ++x) {
                expected.view().at(x, 79 - y) = whole.at(x, 79 - y);
            }
        }
        CAPTURE(seed, i, points.size(), stroke.mask, stroke.width, phase);
        require_same(clipped, expected);
        CHECK(clipped_phase == whole_phase);
    }
}

TEST_CASE("A polyline is its segments' strokes, the shared vertices drawn once, plus the joins") {
    const std::uint64_t seed = 77;
    SplitMix64 random{seed};
    for (int i = 0; i < 2000; ++i) {
        std::vector<Point> points(static_cast<std::size_t>(random.range(2, 6)));
        for (auto& p : points) {
            p = {random.uniform(0, 60), random.uniform(0, 40)};
        }
        Stroke stroke;
        stroke.color = white;
        stroke.mask = static_cast<std::uint16_t>(random.next());
        const int phase = random.range(0, 15);
        // 1-pixel: the segments' own pixels with the running phase, each segment starting at the
        // index its first vertex had at the end of the previous segment.
        Framebuffer expected(60, 40, black);
        int index = phase;
        for (std::size_t s = 0; s + 1 < points.size(); ++s) {
            const Point a = points[s];
            const Point b = points[s + 1];
            const int start = s == 0 ? index : index - 1;
            Framebuffer segment(60, 40, black);
            reference_stroke(segment, a, b, stroke, (start + 16) % 16, {0, 0, 59, 39});
            // The segment's first pixel belongs to the previous segment.
            const int ax = static_cast<int>(std::floor(a.x));
            const int ay = static_cast<int>(std::floor(a.y));
            for (int y = 0; y < 40; ++y) {
                for (int x = 0; x < 60; ++x) {
                    const bool skip = s > 0 && x == ax && y == ay;
                    if (!skip && segment.at(x, 39 - y) != black.argb) {
                        expected.view().at(x, 39 - y) = white.argb;
                    }
                }
            }
            const int steps = std::max(std::abs(static_cast<int>(std::floor(b.x)) - ax),
                                       std::abs(static_cast<int>(std::floor(b.y)) - ay));
            index = (start + steps + 1) % 16;
        }
        Framebuffer actual(60, 40, black);
        Canvas canvas(actual.view());
        int actual_phase = phase;
        df::raster::stroke_polyline(canvas, points, PolylineClosure::Open, stroke, actual_phase);
        CAPTURE(seed, i, points.size(), stroke.mask, phase);
        require_same(actual, expected);
        CHECK(actual_phase == index);
    }
}

TEST_CASE("A translucent polyline blends every covered pixel exactly once") {
    const std::uint64_t seed = 31337;
    SplitMix64 random{seed};
    const Color glass = Color::rgba(200, 100, 50, 128);
    const std::uint32_t once = df::raster::blend_over(black.argb, glass.argb);
    for (int i = 0; i < 1000; ++i) {
        // Self-crossing closed polylines, wide and thin, some leaving the canvas.
        std::vector<Point> points(static_cast<std::size_t>(random.range(2, 8)));
        for (auto& p : points) {
            p = {random.uniform(-10, 70), random.uniform(-10, 50)};
        }
        const auto closure = random.range(0, 1) ? PolylineClosure::Closed : PolylineClosure::Open;
        Stroke stroke;
        stroke.width = random.range(1, 6);
        stroke.mask = i % 2 ? std::uint16_t{0xFFFF} : std::uint16_t{0xF0F0};
        const int phase = random.range(0, 15);
        stroke.color = white;
        Framebuffer opaque(60, 40, black);
        Canvas opaque_canvas(opaque.view());
        int opaque_phase = phase;
        df::raster::stroke_polyline(opaque_canvas, points, closure, stroke, opaque_phase);
        stroke.color = glass;
        Framebuffer translucent(60, 40, black);
        Canvas translucent_canvas(translucent.view());
        int translucent_phase = phase;
        df::raster::stroke_polyline(translucent_canvas, points, closure, stroke, translucent_phase);
        Framebuffer expected(60, 40, black);
        for (int r = 0; r < 40; ++r) {
            for (int x = 0; x < 60; ++x) {
                if (opaque.at(x, r) != black.argb) {
                    expected.view().at(x, r) = once;
                }
            }
        }
        CAPTURE(seed, i, points.size(), stroke.width, phase);
        require_same(translucent, expected);
        CHECK(translucent_phase == opaque_phase);
    }
}

TEST_CASE("A translucent wide line blends each pixel once") {
    const Color glass = Color::rgba(0, 0, 255, 100);
    const std::uint32_t once = df::raster::blend_over(black.argb, glass.argb);
    Stroke stroke;
    stroke.color = glass;
    stroke.width = 4;
    const Framebuffer fb = drawn(40, 30, {2.5, 3.5}, {37.2, 25.9}, stroke);
    int covered = 0;
    for (int r = 0; r < 30; ++r) {
        for (int x = 0; x < 40; ++x) {
            const std::uint32_t p = fb.at(x, r);
            REQUIRE((p == black.argb || p == once));
            covered += p == once;
        }
    }
    CHECK(covered == 36 * 4);
}

// ---------------------------------------------------------------------------------------------
// Huge coordinates.

namespace {

// A framebuffer with a guard border around the part a canvas may draw on.
struct Guarded {
    static constexpr int guard = 8;
    static constexpr Color guard_color{0xFF123456u};
    Framebuffer fb;
    int width;
    int height;

    Guarded(int w, int h) : fb(w + 2 * guard, h + 2 * guard, guard_color), width(w), height(h) {
        for (int r = guard; r < guard + h; ++r) {
            for (int x = guard; x < guard + w; ++x) {
                fb.view().at(x, r) = black.argb;
            }
        }
    }
    df::PixelView inner() {
        df::PixelView v = fb.view();
        return {v.row(guard) + guard, width, height, v.stride};
    }
    bool guard_intact() const {
        for (int r = 0; r < fb.height(); ++r) {
            for (int x = 0; x < fb.width(); ++x) {
                const bool inside =
                    r >= guard && r < guard + height && x >= guard && x < guard + width;
                if (!inside && fb.at(x, r) != guard_color.argb) {
                    return false;
                }
            }
        }
        return true;
    }
    // The pixel at device (x, y) of the inner part.
    std::uint32_t pixel(int x, int y) const { return fb.at(guard + x, guard + height - 1 - y); }
};

} // namespace

TEST_CASE("Lines with huge, infinite or NaN end points never write outside the canvas") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const double big = std::numeric_limits<double>::max();
    const double values[] = {0.0,
                             5.5,
                             31.0,
                             63.99,
                             -0.5,
                             64.0,
                             -1e6,
                             1e6,
                             2147483647.0,
                             -2147483648.0,
                             1099511627775.0,
                             1099511627777.0,
                             -1099511627777.0,
                             1e12,
                             -1e12,
                             4.6e18,
                             -9.3e18,
                             1e300,
                             -1e300,
                             big,
                             -big,
                             inf,
                             -inf,
                             nan};
    const std::uint64_t seed = 2024;
    SplitMix64 random{seed};
    Guarded guarded(64, 48);
    auto value = [&] {
        return values[random.next() % (sizeof values / sizeof values[0])];
    };
    for (int i = 0; i < 20000; ++i) {
        Canvas canvas(guarded.inner());
        Stroke stroke;
        stroke.color = i % 3 == 0 ? Color::rgba(255, 0, 0, 99) : df::colors::yellow;
        stroke.width = random.range(1, 7);
        stroke.mask = i % 2 ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(random.next());
        stroke.algorithm = i % 5 == 0 ? LineAlgorithm::Dda : LineAlgorithm::Bresenham;
        int phase = random.range(0, 15);
        CAPTURE(seed, i);
        const Point a{value(), value()};
        const Point b{value(), value()};
        CAPTURE(a.x, a.y, b.x, b.y);
        df::raster::stroke_line(canvas, a, b, stroke, phase);
        df::raster::draw_line(canvas, a, b, stroke.color);
        REQUIRE((phase >= 0 && phase < 16));
        const Point points[] = {a, b, {value(), value()}, {value(), value()}};
        df::raster::stroke_polyline(
            canvas, points, i % 2 ? PolylineClosure::Closed : PolylineClosure::Open, stroke, phase);
        REQUIRE((phase >= 0 && phase < 16));
        if (i % 500 == 0) {
            REQUIRE(guarded.guard_intact());
        }
    }
    CHECK(guarded.guard_intact());
}

TEST_CASE("A segment with a NaN or infinite coordinate draws nothing and keeps the phase") {
    Guarded guarded(16, 16);
    Canvas canvas(guarded.inner());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    Stroke stroke;
    stroke.width = 3;
    int phase = 5;
    df::raster::stroke_line(canvas, {1, 1}, {nan, 3}, stroke, phase);
    df::raster::stroke_line(canvas, {inf, 1}, {3, 3}, stroke, phase);
    CHECK(phase == 5);
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            REQUIRE(guarded.pixel(x, y) == black.argb);
        }
    }
}

TEST_CASE("Lines are exact up to 2^40: the visible pixels of very long lines are the rounded "
          "exact line") {
    __extension__ using Wide = __int128;
    const std::uint64_t seed = 4040;
    SplitMix64 random{seed};
    const double reach = std::ldexp(1.0, 40) - 1.0;
    for (int i = 0; i < 300; ++i) {
        // A line through a random point of the canvas, with both end points about 2^39…2^40 away.
        const double px = random.uniform(0, 64);
        const double py = random.uniform(0, 48);
        const double angle = random.uniform(0, 6.283185307179586);
        const double t0 = random.uniform(0.5, 1.0) * reach;
        const double t1 = random.uniform(0.5, 1.0) * reach;
        const double c = std::cos(angle);
        const double s = std::sin(angle);
        const auto clampd = [&](double v) {
            return std::clamp(v, -reach, reach);
        };
        const Point a{std::floor(clampd(px - t0 * c)), std::floor(clampd(py - t0 * s))};
        const Point b{std::floor(clampd(px + t1 * c)), std::floor(clampd(py + t1 * s))};
        CAPTURE(seed, i, a.x, a.y, b.x, b.y);
        Guarded guarded(64, 48);
        Canvas canvas(guarded.inner());
        df::raster::draw_line(canvas, a, b, white);
        REQUIRE(guarded.guard_intact());
        // The oracle: along the major axis, minor = a.minor + (major - a.major)·dminor/dmajor
        // rounded to nearest, a tie to the end point with the larger major coordinate.
        const auto ax = static_cast<std::int64_t>(a.x);
        const auto ay = static_cast<std::int64_t>(a.y);
        const auto bx = static_cast<std::int64_t>(b.x);
        const auto by = static_cast<std::int64_t>(b.y);
        const bool x_major = std::llabs(bx - ax) >= std::llabs(by - ay);
        const std::int64_t a_major = x_major ? ax : ay;
        const std::int64_t a_minor = x_major ? ay : ax;
        const std::int64_t d_major = x_major ? bx - ax : by - ay;
        const std::int64_t d_minor = x_major ? by - ay : bx - ax;
        std::set<Pixel> expected;
        for (int m = 0; m < (x_major ? 64 : 48); ++m) {
            // minor - a_minor = (m - a_major)·d_minor / d_major = num / den, den > 0
            Wide num = Wide{m - a_major} * d_minor;
            Wide den = d_major;
            if (den < 0) {
                num = -num;
                den = -den;
            }
            const Wide t = Wide{m - a_major} * (d_major < 0 ? -1 : 1);
            if (t < 0 || t > (d_major < 0 ? -d_major : d_major)) {
                continue;
            }
            Wide q = num / den;
            Wide r = num % den;
            if (r < 0) {
                q -= 1;
                r += den;
            }
            // num/den = q + r/den with 0 <= r < den
            Wide rounded = q;
            if (2 * r > den) {
                rounded = q + 1;
            } else if (2 * r == den) {
                const bool larger_end_is_above = (d_major > 0) == (d_minor > 0);
                rounded = larger_end_is_above ? q + 1 : q;
            }
            const auto minor = static_cast<std::int64_t>(a_minor + rounded);
            const int x = x_major ? m : static_cast<int>(minor);
            const int y = x_major ? static_cast<int>(minor) : m;
            if (x >= 0 && x < 64 && y >= 0 && y < 48) {
                expected.emplace(x, y);
            }
        }
        std::set<Pixel> actual;
        for (int y = 0; y < 48; ++y) {
            for (int x = 0; x < 64; ++x) {
                if (guarded.pixel(x, y) != black.argb) {
                    actual.emplace(x, y);
                }
            }
        }
        REQUIRE(actual == expected);
    }
}

TEST_CASE("A line to a point far beyond 2^40 is still drawn where it passes") {
    Guarded guarded(32, 32);
    Canvas canvas(guarded.inner());
    df::raster::draw_line(canvas, {0.5, 0.5}, {1e13 + 0.5, 1e13 + 0.5}, white);
    df::raster::draw_line(canvas, {-1e300, 10.5}, {1e300, 10.5}, white);
    df::raster::draw_line(canvas, {20.5, 1e300}, {20.5, -4.2e18}, white);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            CAPTURE(x, y);
            const bool on = x == y || y == 10 || x == 20;
            REQUIRE((guarded.pixel(x, y) != black.argb) == on);
        }
    }
    REQUIRE(guarded.guard_intact());
}
