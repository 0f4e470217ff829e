// Tests of the BGI fill patterns, paint_for, and the Canvas spans that paint with them.
#include "raster/fill_patterns.hpp"
#include "raster/scanline_fill.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

using df::Color;
using df::FillStyle;
using df::Framebuffer;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::Paint;
using df::raster::paint_for;

namespace {

constexpr Color ink{0xFFFFFFFFu};
constexpr Color paper{0xFF000000u};

using SplitMix64 = df_test::SplitMix64;

std::string art(const Framebuffer& fb) {
    std::string text;
    for (int r = 0; r < fb.height(); ++r) {
        for (int x = 0; x < fb.width(); ++x) {
            text += fb.at(x, r) == ink.argb ? '#' : fb.at(x, r) == paper.argb ? '.' : '?';
        }
        text += '\n';
    }
    return text;
}

// An 8x8 tile repeated to width x height.
std::string tiled(const std::string& tile, int width, int height) {
    std::vector<std::string> rows;
    for (std::size_t i = 0; i < tile.size(); i += 9) {
        rows.push_back(tile.substr(i, 8));
    }
    std::string text;
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            text += rows[static_cast<std::size_t>(r % 8)][static_cast<std::size_t>(x % 8)];
        }
        text += '\n';
    }
    return text;
}

std::string painted(FillStyle style, std::uint64_t user_pattern, int width, int height) {
    Framebuffer fb(width, height, Color{0xFF777777u});
    Canvas canvas(fb.view());
    const auto paint = paint_for(style, ink, paper, user_pattern);
    REQUIRE(paint);
    df::raster::fill_rect(canvas, {0, 0}, {static_cast<double>(width), static_cast<double>(height)},
                          *paint);
    return art(fb);
}

// The pixel a patterned span must leave at (x, y), written from Paint's definition.
std::uint32_t reference_pixel(const Paint& paint, int memory_row, int x, std::uint32_t old) {
    const auto row_bits = static_cast<std::uint8_t>(paint.pattern >> (8 * (7 - memory_row % 8)));
    const bool set = (row_bits >> (7 - x % 8)) & 1u;
    const Color c = !paint.patterned || set ? paint.color : paint.background;
    return c.opaque() ? c.argb : df::raster::blend_over(old, c.argb);
}

Color random_color(SplitMix64& random) {
    const auto rgb = static_cast<std::uint32_t>(random.next() & 0xFFFFFF);
    const int kind = random.range(0, 3);
    const std::uint32_t alpha = kind == 0 ? 0u : kind == 1 ? random.next() & 0xFF : 0xFFu;
    return {(alpha << 24) | rgb};
}

} // namespace

TEST_CASE("The ten BGI patterns look as in BGI, tiled from the top-left", "[patterns]") {
    struct Case {
        FillStyle style;
        const char* tile;
    };
    const std::vector<Case> cases{
        {FillStyle::Line, "########\n########\n........\n........\n"
                          "########\n########\n........\n........\n"},
        {FillStyle::LtSlash, ".......#\n......#.\n.....#..\n....#...\n"
                             "...#....\n..#.....\n.#......\n#.......\n"},
        {FillStyle::Slash, "###.....\n##.....#\n#.....##\n.....###\n"
                           "....###.\n...###..\n..###...\n.###....\n"},
        {FillStyle::BkSlash, "####....\n.####...\n..####..\n...####.\n"
                             "....####\n#....###\n##....##\n###....#\n"},
        {FillStyle::LtBkSlash, "#.#..#.#\n##.#..#.\n.##.#..#\n#.##.#..\n"
                               ".#.##.#.\n..#.##.#\n#..#.##.\n.#..#.##\n"},
        {FillStyle::Hatch, "########\n#...#...\n#...#...\n#...#...\n"
                           "########\n#...#...\n#...#...\n#...#...\n"},
        {FillStyle::XHatch, "#......#\n.#....#.\n..#..#..\n...##...\n"
                            "...##...\n..#..#..\n.#....#.\n#......#\n"},
        {FillStyle::Interleave, "##..##..\n..##..##\n##..##..\n..##..##\n"
                                "##..##..\n..##..##\n##..##..\n..##..##\n"},
        {FillStyle::WideDot, "#.......\n........\n....#...\n........\n"
                             "#.......\n........\n....#...\n........\n"},
        {FillStyle::CloseDot, "#...#...\n........\n..#...#.\n........\n"
                              "#...#...\n........\n..#...#.\n........\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(static_cast<int>(c.style));
        CHECK(painted(c.style, 0, 8, 8) == c.tile);
        CHECK(painted(c.style, 0, 21, 19) == tiled(c.tile, 21, 19));
    }
}

TEST_CASE("paint_for: solid, empty, hollow, patterns and the user pattern", "[patterns]") {
    constexpr Color fill{0xFF112233u};
    constexpr Color background{0xFF445566u};
    constexpr std::uint64_t user = 0x0123456789ABCDEFu;

    CHECK_FALSE(paint_for(FillStyle::Hollow, fill, background, user).has_value());

    const auto solid = paint_for(FillStyle::Solid, fill, background, user);
    REQUIRE(solid);
    CHECK_FALSE(solid->patterned);
    CHECK(solid->color == fill);

    const auto empty = paint_for(FillStyle::Empty, fill, background, user);
    REQUIRE(empty);
    CHECK_FALSE(empty->patterned);
    CHECK(empty->color == background);

    const auto mine = paint_for(FillStyle::Pattern, fill, background, user);
    REQUIRE(mine);
    CHECK(mine->patterned);
    CHECK(mine->pattern == user);
    CHECK(mine->color == fill);
    CHECK(mine->background == background);

    const auto hatch = paint_for(FillStyle::Hatch, fill, background, user);
    REQUIRE(hatch);
    CHECK(hatch->patterned);
    CHECK(hatch->pattern == df::raster::bgi_pattern::hatch);
    CHECK(hatch->color == fill);
    CHECK(hatch->background == background);

    CHECK(painted(FillStyle::Pattern, 0xF000000000000000u, 8, 2) == "####....\n........\n");
}

TEST_CASE("Patterned and solid spans paint what Paint's definition says, pixel by pixel",
          "[patterns][property]") {
    constexpr int width = 45;
    constexpr int height = 19;
    SplitMix64 random{2024};
    for (int trial = 0; trial < 1500; ++trial) {
        CAPTURE(trial);
        Framebuffer fb(width, height);
        for (int r = 0; r < height; ++r) {
            for (int x = 0; x < width; ++x) {
                fb.data()[r * width + x] = 0xFF000000u | static_cast<std::uint32_t>(random.next());
            }
        }
        const Framebuffer before = fb;
        std::uint64_t pattern = random.next();
        if (random.range(0, 2) == 0) { // rows of all ones and all zeros take the solid path
            pattern = (pattern & 0xFF00FF00FF00FF00u) | 0x00FF000000000000u;
        }
        const Paint paint =
            random.range(0, 3) == 0
                ? Paint::solid(random_color(random))
                : Paint::with_pattern(random_color(random), random_color(random), pattern);
        const DeviceBox clip{random.range(0, 10), random.range(0, 5), random.range(20, 44),
                             random.range(8, 18)};
        Canvas canvas(fb.view(), clip);
        const int y = random.range(-2, height + 1);
        const int x0 = random.range(-5, width + 5);
        const int x1 = random.range(-5, width + 5);
        canvas.span(y, x0, x1, paint);
        for (int r = 0; r < height; ++r) {
            for (int x = 0; x < width; ++x) {
                CAPTURE(x, r);
                const int device_y = height - 1 - r;
                const bool hit = device_y == y && x >= x0 && x <= x1 && clip.contains(x, y);
                const std::uint32_t old = before.at(x, r);
                REQUIRE(fb.at(x, r) == (hit ? reference_pixel(paint, r, x, old) : old));
            }
        }
    }
}

TEST_CASE("A patterned span split anywhere paints what the whole span paints", "[patterns]") {
    SplitMix64 random{99};
    for (int trial = 0; trial < 500; ++trial) {
        CAPTURE(trial);
        const Paint paint = Paint::with_pattern(ink, paper, random.next());
        const int y = random.range(0, 9);
        const int x0 = random.range(0, 20);
        const int x1 = random.range(x0, 39);
        const int split = random.range(x0, x1);
        Framebuffer whole(40, 10, Color{0xFF777777u});
        Framebuffer parts(40, 10, Color{0xFF777777u});
        Canvas whole_canvas(whole.view());
        Canvas parts_canvas(parts.view());
        whole_canvas.span(y, x0, x1, paint);
        parts_canvas.span(y, x0, split, paint);
        parts_canvas.span(y, split + 1, x1, paint);
        REQUIRE(whole == parts);
    }
}
