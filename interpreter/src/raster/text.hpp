// Bitmap text in the built-in 8x8 font: draw_text (BGI outtextxy) and text_extent (BGI
// textwidth/textheight), horizontal or vertical, at integer scales.
#pragma once

#include "raster/canvas.hpp"
#include "raster/font_8x8.hpp"

#include <df/attributes.hpp>
#include <df/color.hpp>

#include <cstddef>
#include <string_view>

namespace df::raster {

// Side of a character cell at scale 1, in pixels.
inline constexpr int font_cell_size = 8;

// The glyph drawn for a code point: its own for 32..126, the replacement box for any other.
constexpr const Glyph& glyph_for(char32_t code_point) {
    if (code_point < static_cast<char32_t>(font_first_code) ||
        code_point > static_cast<char32_t>(font_last_code)) {
        return font_8x8_replacement;
    }
    return font_8x8[code_point - static_cast<char32_t>(font_first_code)];
}

// How many cells a string takes: one per UTF-8 code point. An ill-formed sequence takes one
// cell per maximal subpart (Unicode's "U+FFFD substitution of maximal subparts"), so a stray
// byte is one box and a truncated sequence is one box.
std::size_t text_cell_count(std::string_view text);

struct TextExtent {
    int width = 0;
    int height = 0;
    friend bool operator==(const TextExtent&, const TextExtent&) = default;
};

// The size in pixels of the box draw_text covers: 8·scale·cells by 8·scale horizontally,
// 8·scale by 8·scale·cells vertically (an empty string is 0 long). A scale below 1 counts as 1;
// sizes beyond INT_MAX saturate.
TextExtent text_extent(std::string_view text, int scale, TextDirection direction);

// Draws UTF-8 text in the 8x8 font, each font pixel a scale x scale block (scale < 1 counts as
// 1), clipped per pixel to the canvas clip box. (x, y_top) is the device pixel at the top-left
// of the FIRST cell, in both directions, so the first cell covers columns x … x+8s-1 and rows
// y_top-8s+1 … y_top (s = scale) whatever the direction.
//  - Horizontal: cells advance +x by 8s.
//  - Vertical (BGI VERT_DIR): each glyph is turned 90° counter-clockwise (its top row becomes
//    the cell's left column, its left column the cell's bottom row) and cells advance +y by 8s,
//    so the text reads bottom to top and extends upwards from the first cell.
// Code points outside 32..126 (controls, DEL, non-ASCII) draw the replacement box.
void draw_text(Canvas& canvas, int x, int y_top, std::string_view text, int scale,
               TextDirection direction, Color color);

} // namespace df::raster
