// Tests of bitmap text: glyphs as pixel art, the vertical direction, per-pixel clipping against
// a plain reference renderer, UTF-8 cells, extents, and the golden font sheet.
#include "raster/text.hpp"

#include "golden.hpp"

#include <catch2/catch.hpp>

#include <climits>
#include <cstdint>
#include <random>
#include <string>

using df::Color;
using df::Framebuffer;
using df::TextDirection;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::draw_text;
using df::raster::text_extent;
using df::raster::TextExtent;

namespace {

constexpr Color background = df::colors::black;
constexpr Color ink = df::colors::white;

// The framebuffer as pixel art, top row first: '#' where a pixel is not the background.
std::string art(const Framebuffer& framebuffer) {
    std::string out;
    for (int r = 0; r < framebuffer.height(); ++r) {
        for (int x = 0; x < framebuffer.width(); ++x) {
            out += framebuffer.at(x, r) == background.argb ? '.' : '#';
        }
        out += '\n';
    }
    return out;
}

std::string render(int width, int height, int x, int y_top, std::string_view text, int scale,
                   TextDirection direction) {
    Framebuffer framebuffer(width, height, background);
    Canvas canvas(framebuffer.view());
    draw_text(canvas, x, y_top, text, scale, direction, ink);
    return art(framebuffer);
}

// The reference: every set font bit of every cell as scale x scale pixels, one at a time.
// Only for single-byte text (bytes >= 0x80 count as one cell each here).
Framebuffer reference_text(int width, int height, DeviceBox clip, int x, int y_top,
                           std::string_view text, int scale, TextDirection direction) {
    Framebuffer framebuffer(width, height, background);
    const int cell = 8 * scale;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const auto& glyph = df::raster::glyph_for(static_cast<unsigned char>(text[k]));
        for (int r = 0; r < 8; ++r) {
            for (int c = 0; c < 8; ++c) {
                if ((glyph[static_cast<std::size_t>(r)] & (0x80 >> c)) == 0) {
                    continue;
                }
                for (int sy = 0; sy < scale; ++sy) {
                    for (int sx = 0; sx < scale; ++sx) {
                        int px = 0;
                        int py = 0;
                        const int along = static_cast<int>(k) * cell;
                        if (direction == TextDirection::Horizontal) {
                            px = x + along + c * scale + sx;
                            py = y_top - r * scale - sy;
                        } else {
                            px = x + r * scale + sx;
                            py = y_top - cell + 1 + along + c * scale + sy;
                        }
                        if (clip.contains(px, py)) {
                            framebuffer.view().at(px, height - 1 - py) = ink.argb;
                        }
                    }
                }
            }
        }
    }
    return framebuffer;
}

} // namespace

template <>
struct Catch::StringMaker<TextExtent> {
    static std::string convert(const TextExtent& extent) {
        return "{" + std::to_string(extent.width) + ", " + std::to_string(extent.height) + "}";
    }
};

TEST_CASE("A glyph at scale 1 fills its cell from the top-left anchor", "[text]") {
    CHECK(render(8, 8, 0, 7, "A", 1, TextDirection::Horizontal) == "..##....\n"
                                                                   ".####...\n"
                                                                   "##..##..\n"
                                                                   "##..##..\n"
                                                                   "######..\n"
                                                                   "##..##..\n"
                                                                   "##..##..\n"
                                                                   "........\n");
}

TEST_CASE("Horizontal cells advance by 8 pixels and descenders use the bottom row", "[text]") {
    CHECK(render(17, 9, 1, 7, "gj", 1, TextDirection::Horizontal) == ".................\n"
                                                                     ".............##..\n"
                                                                     ".................\n"
                                                                     "..#####.....###..\n"
                                                                     ".##..##......##..\n"
                                                                     ".##..##......##..\n"
                                                                     "..#####......##..\n"
                                                                     ".....##..##..##..\n"
                                                                     ".#####....####...\n");
}

TEST_CASE("At scale 2 each font pixel is a 2x2 block", "[text]") {
    CHECK(render(16, 16, 0, 15, "T", 2, TextDirection::Horizontal) == "############....\n"
                                                                      "############....\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "....####........\n"
                                                                      "................\n"
                                                                      "................\n");
}

TEST_CASE("Vertical text turns each glyph 90 degrees counter-clockwise", "[text]") {
    // 'L': the stem becomes the bottom, the foot the right-hand side.
    CHECK(render(8, 8, 0, 7, "L", 1, TextDirection::Vertical) == "........\n"
                                                                 "........\n"
                                                                 "......#.\n"
                                                                 "......#.\n"
                                                                 "......#.\n"
                                                                 "......#.\n"
                                                                 "#######.\n"
                                                                 "#######.\n");
}

TEST_CASE("Vertical text reads bottom to top from the first cell's top-left", "[text]") {
    // "L-" : the first cell (the L) is at the anchor, rows 0..7; the '-' is above it.
    CHECK(render(9, 17, 1, 7 + 1, "L-", 1, TextDirection::Vertical) == ".........\n"
                                                                       ".........\n"
                                                                       "....#....\n"
                                                                       "....#....\n"
                                                                       "....#....\n"
                                                                       "....#....\n"
                                                                       "....#....\n"
                                                                       "....#....\n"
                                                                       ".........\n"
                                                                       ".........\n"
                                                                       ".......#.\n"
                                                                       ".......#.\n"
                                                                       ".......#.\n"
                                                                       ".......#.\n"
                                                                       ".#######.\n"
                                                                       ".#######.\n"
                                                                       ".........\n");
}

TEST_CASE("Vertical text at scale 2 turns the scaled glyph", "[text]") {
    CHECK(render(16, 16, 0, 15, "L", 2, TextDirection::Vertical) == "................\n"
                                                                    "................\n"
                                                                    "................\n"
                                                                    "................\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "............##..\n"
                                                                    "##############..\n"
                                                                    "##############..\n"
                                                                    "##############..\n"
                                                                    "##############..\n");
}

TEST_CASE("Vertical text is horizontal text turned counter-clockwise about the first cell",
          "[text]") {
    std::mt19937 random(20240611);
    for (int trial = 0; trial < 40; ++trial) {
        const int scale = 1 + static_cast<int>(random() % 3);
        std::string text;
        const int length = 1 + static_cast<int>(random() % 6);
        for (int i = 0; i < length; ++i) {
            text += static_cast<char>(32 + random() % 96);
        }
        CAPTURE(trial, scale, text);
        const int cell = 8 * scale;
        Framebuffer horizontal(cell * length, cell, background);
        Canvas horizontal_canvas(horizontal.view());
        draw_text(horizontal_canvas, 0, cell - 1, text, scale, TextDirection::Horizontal, ink);
        Framebuffer vertical(cell, cell * length, background);
        Canvas vertical_canvas(vertical.view());
        draw_text(vertical_canvas, 0, cell - 1, text, scale, TextDirection::Vertical, ink);
        // A counter-clockwise turn takes device (hx, hy) to (cell - 1 - hy, hx).
        bool same = true;
        for (int hy = 0; hy < cell && same; ++hy) {
            for (int hx = 0; hx < cell * length && same; ++hx) {
                same = horizontal_canvas.pixel(hx, hy) == vertical_canvas.pixel(cell - 1 - hy, hx);
            }
        }
        CHECK(same);
    }
}

TEST_CASE("Text is clipped per pixel like the plain reference renderer", "[text]") {
    const std::uint32_t seed = 7321;
    std::mt19937 random(seed);
    const int width = 40;
    const int height = 30;
    for (int trial = 0; trial < 300; ++trial) {
        const int scale = 1 + static_cast<int>(random() % 3);
        const auto direction =
            random() % 2 == 0 ? TextDirection::Horizontal : TextDirection::Vertical;
        const int x = static_cast<int>(random() % 80) - 40;
        const int y_top = static_cast<int>(random() % 70) - 20;
        std::string text;
        const int length = static_cast<int>(random() % 5);
        for (int i = 0; i < length; ++i) {
            text += static_cast<char>(random() % 128); // controls and DEL draw boxes
        }
        DeviceBox clip{static_cast<int>(random() % 20), static_cast<int>(random() % 15),
                       20 + static_cast<int>(random() % 25), 15 + static_cast<int>(random() % 20)};
        if (random() % 4 == 0) {
            clip = {0, 0, width - 1, height - 1};
        }
        CAPTURE(seed, trial, scale, x, y_top, text, clip.x0, clip.y0, clip.x1, clip.y1,
                direction == TextDirection::Vertical);
        Framebuffer actual(width, height, background);
        Canvas canvas(actual.view(), clip);
        draw_text(canvas, x, y_top, text, scale, direction, ink);
        const DeviceBox effective = canvas.clip();
        const Framebuffer expected =
            reference_text(width, height, effective, x, y_top, text, scale, direction);
        CHECK(art(actual) == art(expected));
    }
}

TEST_CASE("Translucent text blends each pixel once", "[text]") {
    const Color translucent = Color::rgba(200, 100, 50, 128);
    Framebuffer framebuffer(120, 40, background);
    Canvas canvas(framebuffer.view());
    draw_text(canvas, 0, 39, "#@MW%&*", 2, TextDirection::Horizontal, translucent);
    draw_text(canvas, 0, 7, "W@#", 1, TextDirection::Vertical, translucent);
    draw_text(canvas, 20, 15, "\xC3\xA9", 3, TextDirection::Vertical, translucent);
    const std::uint32_t once = df::raster::blend_over(background.argb, translucent.argb);
    std::size_t blended = 0;
    for (int r = 0; r < framebuffer.height(); ++r) {
        for (int x = 0; x < framebuffer.width(); ++x) {
            const std::uint32_t p = framebuffer.at(x, r);
            CAPTURE(x, r);
            CHECK((p == background.argb || p == once));
            blended += p == once ? 1 : 0;
        }
    }
    CHECK(blended > 100);
}

TEST_CASE("Text far outside the canvas, or at huge scales, writes only inside the clip box",
          "[text]") {
    const DeviceBox clip{2, 3, 12, 9};
    const int positions[] = {INT_MIN, INT_MIN + 1, -1000000,    -9,     0,
                             7,       1000000,     INT_MAX - 1, INT_MAX};
    const int scales[] = {INT_MIN, 0, 1, 3, 1000, 1 << 28, INT_MAX};
    for (const int x : positions) {
        for (const int y : positions) {
            for (const int scale : scales) {
                for (const auto direction : {TextDirection::Horizontal, TextDirection::Vertical}) {
                    CAPTURE(x, y, scale);
                    Framebuffer framebuffer(16, 12, background);
                    Canvas canvas(framebuffer.view(), clip);
                    draw_text(canvas, x, y, "AW@\xE6\x97\xA5!", scale, direction, ink);
                    bool outside_untouched = true;
                    for (int py = 0; py < 12; ++py) {
                        for (int px = 0; px < 16; ++px) {
                            if (!clip.contains(px, py) && canvas.pixel(px, py) != background.argb) {
                                outside_untouched = false;
                            }
                        }
                    }
                    CHECK(outside_untouched);
                }
            }
        }
    }
}

TEST_CASE("A huge scale shows the enlarged font pixel that covers the canvas", "[text]") {
    // At scale 1000 with the anchor 2500 pixels left of the canvas, the canvas lies in font
    // column 2 of 'I' (x from -2500: columns 0,1 end at -501, column 2 spans -500..499) and in
    // font row 0 (y_top = 500: rows 500 down to -499): row 0 of 'I' is "######..", so all set.
    Framebuffer framebuffer(4, 3, background);
    Canvas canvas(framebuffer.view());
    draw_text(canvas, -2500, 500, "I", 1000, TextDirection::Horizontal, ink);
    CHECK(art(framebuffer) == "####\n####\n####\n");
}

TEST_CASE("Characters outside 32..126 draw the replacement box, one per code point", "[text]") {
    const std::string box = "#######.\n"
                            "#.....#.\n"
                            "#.....#.\n"
                            "#.....#.\n"
                            "#.....#.\n"
                            "#.....#.\n"
                            "#######.\n"
                            "........\n";
    CHECK(render(8, 8, 0, 7, "\x7F", 1, TextDirection::Horizontal) == box);
    CHECK(render(8, 8, 0, 7, "\n", 1, TextDirection::Horizontal) == box);
    CHECK(render(8, 8, 0, 7, "\xC3\xA9", 1, TextDirection::Horizontal) == box); // é
    CHECK(render(8, 8, 0, 7, std::string_view("\0", 1), 1, TextDirection::Horizontal) == box);
    // "é!" is a box and an exclamation mark, not two boxes.
    CHECK(render(16, 8, 0, 7, "\xC3\xA9!", 1, TextDirection::Horizontal) == "#######...##....\n"
                                                                            "#.....#...##....\n"
                                                                            "#.....#...##....\n"
                                                                            "#.....#...##....\n"
                                                                            "#.....#...##....\n"
                                                                            "#.....#.........\n"
                                                                            "#######...##....\n"
                                                                            "................\n");
}

TEST_CASE("UTF-8 text takes one cell per code point, ill-formed bytes one per maximal subpart",
          "[text]") {
    using df::raster::text_cell_count;
    CHECK(text_cell_count("") == 0);
    CHECK(text_cell_count("Hello") == 5);
    CHECK(text_cell_count("\xC3\xA9") == 1);                 // é
    CHECK(text_cell_count("\xE6\x97\xA5\xE6\x9C\xAC") == 2); // 日本
    CHECK(text_cell_count("\xF0\x9F\x98\x80") == 1);         // an emoji
    CHECK(text_cell_count("\xFF") == 1);
    CHECK(text_cell_count("\x80\x80") == 2); // stray continuation bytes
    CHECK(text_cell_count("\xE6\x97") == 1); // truncated at the end
    CHECK(text_cell_count("\xE6\x97"
                          "A") == 2); // truncated, then A
    CHECK(text_cell_count("\xC3"
                          "A") == 2);
    CHECK(text_cell_count("\xE0\x80\x80") == 3);     // overlong: each byte on its own
    CHECK(text_cell_count("\xED\xA0\x80") == 3);     // a surrogate
    CHECK(text_cell_count("\xF4\x90\x80\x80") == 4); // above U+10FFFF
    CHECK(text_cell_count("\xC0\xAF") == 2);         // overlong '/'
}

TEST_CASE("text_extent gives the box draw_text covers, like BGI textwidth and textheight",
          "[text]") {
    CHECK(text_extent("Hello", 1, TextDirection::Horizontal) == TextExtent{40, 8});
    CHECK(text_extent("Hello", 3, TextDirection::Horizontal) == TextExtent{120, 24});
    CHECK(text_extent("Hello", 3, TextDirection::Vertical) == TextExtent{24, 120});
    CHECK(text_extent("", 2, TextDirection::Horizontal) == TextExtent{0, 16});
    CHECK(text_extent("", 2, TextDirection::Vertical) == TextExtent{16, 0});
    CHECK(text_extent("\xC3\xA9t\xC3\xA9", 1, TextDirection::Horizontal) == TextExtent{24, 8});
    CHECK(text_extent("ab", 0, TextDirection::Horizontal) == TextExtent{16, 8});
    CHECK(text_extent("ab", -5, TextDirection::Horizontal) == TextExtent{16, 8});
    CHECK(text_extent("ab", INT_MAX, TextDirection::Horizontal) == TextExtent{INT_MAX, INT_MAX});
    CHECK(text_extent("abcd", 1 << 26, TextDirection::Vertical) ==
          TextExtent{1 << 29, INT_MAX}); // 4 cells of 2^29 pixels overflow int
}

TEST_CASE("draw_text covers exactly the text_extent box anchored at the first cell", "[text]") {
    for (const auto direction : {TextDirection::Horizontal, TextDirection::Vertical}) {
        const std::string all = "\x7F\x7F\x7F"; // boxes touch their cell's left, top, bottom
        const TextExtent extent = text_extent(all, 2, direction);
        Framebuffer framebuffer(60, 60, background);
        Canvas canvas(framebuffer.view());
        const int x = 5;
        const int y_top = 20;
        draw_text(canvas, x, y_top, all, 2, direction, ink);
        int min_x = INT_MAX, max_x = INT_MIN, min_y = INT_MAX, max_y = INT_MIN;
        for (int y = 0; y < 60; ++y) {
            for (int px = 0; px < 60; ++px) {
                if (canvas.pixel(px, y) != background.argb) {
                    min_x = std::min(min_x, px);
                    max_x = std::max(max_x, px);
                    min_y = std::min(min_y, y);
                    max_y = std::max(max_y, y);
                }
            }
        }
        // The boxes leave the gap column (horizontal text) or the gap row (vertical) clear,
        // and their bottom row 7 clear: 2 pixels at scale 2 short of the extent on two sides.
        const int first_bottom = y_top - 16 + 1;
        CAPTURE(direction == TextDirection::Vertical);
        if (direction == TextDirection::Horizontal) {
            CHECK(min_x == x);
            CHECK(max_x == x + extent.width - 1 - 2);
            CHECK(max_y == y_top);
            CHECK(min_y == y_top - extent.height + 1 + 2);
        } else {
            CHECK(min_x == x);
            CHECK(max_x == x + extent.width - 1 - 2);
            CHECK(min_y == first_bottom);
            CHECK(max_y == first_bottom + extent.height - 1 - 2);
        }
    }
}

TEST_CASE("Every glyph keeps the 1-pixel gap: column 7 clear, row 7 only for descenders",
          "[text]") {
    const std::string descenders = ",;_gjpqy";
    for (int code = df::raster::font_first_code; code <= df::raster::font_last_code; ++code) {
        const auto& glyph = df::raster::glyph_for(static_cast<char32_t>(code));
        CAPTURE(code, static_cast<char>(code));
        for (const auto row : glyph) {
            CHECK((row & 1) == 0);
        }
        const bool descends = descenders.find(static_cast<char>(code)) != std::string::npos;
        CHECK((glyph[7] != 0) == descends);
        if (code != ' ') {
            CHECK(glyph != df::raster::font_8x8_replacement);
        }
    }
}

TEST_CASE("The font sheet, 95 glyphs and the box in a 16x6 grid at scale 2, matches its golden",
          "[text][golden]") {
    Framebuffer framebuffer(16 * 16, 6 * 16, background);
    Canvas canvas(framebuffer.view());
    for (int row = 0; row < 6; ++row) {
        std::string line;
        for (int column = 0; column < 16; ++column) {
            line += static_cast<char>(32 + row * 16 + column); // 127 is the replacement box
        }
        draw_text(canvas, 0, framebuffer.height() - 1 - row * 16, line, 2,
                  TextDirection::Horizontal, ink);
    }
    df::test::check_golden("text/font", framebuffer);
}
