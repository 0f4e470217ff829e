// Tests of flood fill and boundary fill: pixel art, 4 against 8 neighbours, a BFS oracle on
// random pictures, full 4K frames, seeds outside the clip box.
#include "raster/flood_fill.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::raster::boundary_fill;
using df::raster::Canvas;
using df::raster::Connectivity;
using df::raster::DeviceBox;
using df::raster::flood_fill;
using df::raster::Paint;

namespace {

constexpr Color wall{0xFFFFFFFFu};
constexpr Color paper{0xFF000000u};
constexpr Color paint_red{0xFFFF0000u};

using SplitMix64 = df_test::SplitMix64;

// '#' the wall color, '.' paper, 'o' red; rows top first.
Framebuffer picture(const std::string& text) {
    const int width = static_cast<int>(text.find('\n'));
    const int height = static_cast<int>(text.size()) / (width + 1);
    Framebuffer fb(width, height);
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            const char c = text[static_cast<std::size_t>(r * (width + 1) + x)];
            fb.data()[r * width + x] = (c == '#' ? wall : c == 'o' ? paint_red : paper).argb;
        }
    }
    return fb;
}

std::string art(const Framebuffer& fb) {
    std::string text;
    for (int r = 0; r < fb.height(); ++r) {
        for (int x = 0; x < fb.width(); ++x) {
            const std::uint32_t p = fb.at(x, r);
            text += p == wall.argb ? '#' : p == paint_red.argb ? 'o' : p == paper.argb ? '.' : '?';
        }
        text += '\n';
    }
    return text;
}

// Plain breadth-first search over the original picture: the oracle of both fills.
std::vector<std::pair<int, int>> bfs_region(const Framebuffer& fb, DeviceBox clip, int sx, int sy,
                                            Connectivity connectivity, bool boundary,
                                            std::uint32_t border) {
    const int h = fb.height();
    const auto color = [&](int x, int y) {
        return fb.at(x, h - 1 - y);
    };
    std::vector<std::pair<int, int>> region;
    if (!clip.contains(sx, sy)) {
        return region;
    }
    const std::uint32_t seed_color = color(sx, sy);
    const auto member = [&](int x, int y) {
        return clip.contains(x, y) &&
               (boundary ? color(x, y) != border : color(x, y) == seed_color);
    };
    if (!member(sx, sy)) {
        return region;
    }
    std::vector<char> seen(static_cast<std::size_t>(fb.width() * h), 0);
    std::deque<std::pair<int, int>> queue{{sx, sy}};
    seen[static_cast<std::size_t>(sy * fb.width() + sx)] = 1;
    while (!queue.empty()) {
        const auto [x, y] = queue.front();
        queue.pop_front();
        region.push_back({x, y});
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if ((dx == 0 && dy == 0) ||
                    (connectivity == Connectivity::Four && dx != 0 && dy != 0)) {
                    continue;
                }
                const int nx = x + dx;
                const int ny = y + dy;
                if (member(nx, ny) && !seen[static_cast<std::size_t>(ny * fb.width() + nx)]) {
                    seen[static_cast<std::size_t>(ny * fb.width() + nx)] = 1;
                    queue.push_back({nx, ny});
                }
            }
        }
    }
    return region;
}

} // namespace

TEST_CASE("Flood fill paints the inside of a closed outline and nothing outside", "[flood]") {
    Framebuffer fb = picture("..........\n"
                             ".######...\n"
                             ".#....#...\n"
                             ".#.##.#...\n"
                             ".#....##..\n"
                             ".####..#..\n"
                             "....####..\n"
                             "..........\n");
    Canvas canvas(fb.view());
    CHECK(flood_fill(canvas, 2, 5, Paint::solid(paint_red)) == 12);
    CHECK(art(fb) == "..........\n"
                     ".######...\n"
                     ".#oooo#...\n"
                     ".#o##o#...\n"
                     ".#oooo##..\n"
                     ".####oo#..\n"
                     "....####..\n"
                     "..........\n");
}

TEST_CASE("Boundary fill: 4 neighbours stop at a diagonal border, 8 neighbours pass it",
          "[flood]") {
    const std::string diagonal = "#.......\n"
                                 ".#......\n"
                                 "..#.....\n"
                                 "...#....\n"
                                 "....#...\n"
                                 ".....#..\n"
                                 "......#.\n"
                                 ".......#\n";
    Framebuffer four = picture(diagonal);
    Canvas four_canvas(four.view());
    CHECK(boundary_fill(four_canvas, 0, 0, wall, Paint::solid(paint_red), Connectivity::Four) ==
          28);
    CHECK(art(four) == "#.......\n"
                       "o#......\n"
                       "oo#.....\n"
                       "ooo#....\n"
                       "oooo#...\n"
                       "ooooo#..\n"
                       "oooooo#.\n"
                       "ooooooo#\n");
    Framebuffer eight = picture(diagonal);
    Canvas eight_canvas(eight.view());
    CHECK(boundary_fill(eight_canvas, 0, 0, wall, Paint::solid(paint_red), Connectivity::Eight) ==
          56);
    CHECK(art(eight) == "#ooooooo\n"
                        "o#oooooo\n"
                        "oo#ooooo\n"
                        "ooo#oooo\n"
                        "oooo#ooo\n"
                        "ooooo#oo\n"
                        "oooooo#o\n"
                        "ooooooo#\n");
}

TEST_CASE("Boundary fill goes over pixels of other colors up to the border color", "[flood]") {
    Framebuffer fb = picture("######\n"
                             "#.o..#\n"
                             "#.#..#\n"
                             "######\n");
    Canvas canvas(fb.view());
    CHECK(boundary_fill(canvas, 1, 1, wall, Paint::solid(paint_red), Connectivity::Four) == 7);
    CHECK(art(fb) == "######\n"
                     "#oooo#\n"
                     "#o#oo#\n"
                     "######\n");
}

TEST_CASE("Flood and boundary fill equal a breadth-first search on random pictures",
          "[flood][property]") {
    constexpr int width = 33;
    constexpr int height = 25;
    const std::uint32_t palette[3] = {0xFF000000u, 0xFFFFFFFFu, 0xFF0000AAu};
    std::size_t total = 0;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) {
        CAPTURE(seed);
        SplitMix64 random{seed};
        Framebuffer fb(width, height);
        const int noise = random.range(1, 6); // one pixel in `noise` is random
        for (int r = 0; r < height; ++r) {
            for (int x = 0; x < width; ++x) {
                fb.data()[r * width + x] =
                    palette[random.range(0, noise) == 0 ? random.range(0, 2) : 0];
            }
        }
        for (int walls = random.range(0, 6); walls > 0; --walls) {
            const int x0 = random.range(0, width - 1);
            const int r0 = random.range(0, height - 1);
            const bool across = random.range(0, 1) == 0;
            const int length = random.range(3, 20);
            for (int i = 0; i < length; ++i) {
                const int x = across ? x0 + i : x0;
                const int r = across ? r0 : r0 + i;
                if (x < width && r < height) {
                    fb.data()[r * width + x] = palette[1];
                }
            }
        }
        const Framebuffer before = fb;
        DeviceBox clip{0, 0, width - 1, height - 1};
        if (random.range(0, 1) == 0) {
            clip = {random.range(0, 8), random.range(0, 8), random.range(16, 32),
                    random.range(12, 24)};
        }
        const int sx = random.range(-2, width + 1);
        const int sy = random.range(-2, height + 1);
        const Connectivity connectivity =
            random.range(0, 1) == 0 ? Connectivity::Four : Connectivity::Eight;
        const bool boundary = random.range(0, 1) == 0;
        const std::uint32_t border = palette[random.range(0, 2)];
        Paint paint;
        switch (random.range(0, 3)) {
        case 0:
            paint = Paint::solid(Color{0xFF00FF00u});
            break;
        case 1: // the region's own color: must still terminate and count every pixel once
            paint = Paint::solid(Color{sx >= 0 && sy >= 0 && sx < width && sy < height
                                           ? before.at(sx, height - 1 - sy)
                                           : palette[0]});
            break;
        case 2:
            paint = Paint::with_pattern(Color{palette[0]}, Color{palette[2]}, random.next());
            break;
        default:
            paint = Paint::solid(Color{0x80FF8000u});
            break;
        }
        CAPTURE(sx, sy, boundary, static_cast<int>(connectivity));
        Canvas canvas(fb.view(), clip);
        const std::size_t painted =
            boundary ? boundary_fill(canvas, sx, sy, Color{border}, paint, connectivity)
                     : flood_fill(canvas, sx, sy, paint, connectivity);
        const auto region = bfs_region(before, clip, sx, sy, connectivity, boundary, border);
        Framebuffer expected = before;
        Canvas expected_canvas(expected.view(), clip);
        for (const auto& [x, y] : region) {
            expected_canvas.span(y, x, x, paint);
        }
        CHECK(painted == region.size());
        REQUIRE(fb == expected);
        total += region.size();
    }
    CHECK(total > 400 * 100); // the pictures give regions of all sizes, not only single pixels
}

TEST_CASE("A full 3840x2160 frame is flood filled without deep recursion", "[flood][large]") {
    constexpr int width = 3840;
    constexpr int height = 2160;
    Framebuffer fb(width, height, paper);
    Canvas canvas(fb.view());
    CHECK(flood_fill(canvas, width / 2, height / 2, Paint::solid(paint_red)) ==
          std::size_t{width} * height);
    CHECK(fb == Framebuffer(width, height, paint_red));
    // Painting the region its own color changes nothing and still visits every pixel once.
    CHECK(flood_fill(canvas, 0, 0, Paint::solid(paint_red), Connectivity::Eight) ==
          std::size_t{width} * height);
    CHECK(fb == Framebuffer(width, height, paint_red));
}

TEST_CASE("A 3840x2160 serpentine corridor is boundary filled end to end", "[flood][large]") {
    constexpr int width = 3840;
    constexpr int height = 2160;
    Framebuffer fb(width, height, paper);
    std::size_t walls = 0;
    for (int r = 1; r < height; r += 2) { // every other row a wall with a gap at alternate ends
        const int gap = (r / 2) % 2 == 0 ? width - 1 : 0;
        for (int x = 0; x < width; ++x) {
            if (x != gap) {
                fb.data()[static_cast<std::size_t>(r) * width + static_cast<std::size_t>(x)] =
                    wall.argb;
                ++walls;
            }
        }
    }
    Canvas canvas(fb.view());
    const std::size_t painted =
        boundary_fill(canvas, 0, 0, wall, Paint::solid(paint_red), Connectivity::Four);
    CHECK(painted == std::size_t{width} * height - walls);
}

TEST_CASE("Fills are limited to the clip box; a seed outside it paints nothing", "[flood]") {
    Framebuffer fb(20, 10, paper);
    Canvas canvas(fb.view(), {3, 2, 12, 6});
    CHECK(flood_fill(canvas, 0, 0, Paint::solid(paint_red)) == 0);
    CHECK(flood_fill(canvas, 13, 4, Paint::solid(paint_red)) == 0);
    CHECK(boundary_fill(canvas, 5, 7, wall, Paint::solid(paint_red), Connectivity::Eight) == 0);
    CHECK(fb == Framebuffer(20, 10, paper));
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(flood_fill(canvas, df::Point{nan, 3}, Paint::solid(paint_red)) == 0);
    CHECK(flood_fill(canvas, df::Point{1e300, -1e300}, Paint::solid(paint_red)) == 0);
    CHECK(boundary_fill(canvas, df::Point{-1e12, 4}, wall, Paint::solid(paint_red),
                        Connectivity::Four) == 0);
    CHECK(fb == Framebuffer(20, 10, paper));

    CHECK(flood_fill(canvas, df::Point{7.9, 3.2}, Paint::solid(paint_red)) == 50);
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 20; ++x) {
            CAPTURE(x, y);
            const bool in_clip = x >= 3 && x <= 12 && y >= 2 && y <= 6;
            CHECK(fb.at(x, 9 - y) == (in_clip ? paint_red : paper).argb);
        }
    }
}

TEST_CASE("Boundary fill from a pixel of the border color paints nothing", "[flood]") {
    Framebuffer fb = picture("....\n.##.\n....\n");
    Canvas canvas(fb.view());
    CHECK(boundary_fill(canvas, 1, 1, wall, Paint::solid(paint_red), Connectivity::Four) == 0);
    CHECK(art(fb) == "....\n.##.\n....\n");
}
