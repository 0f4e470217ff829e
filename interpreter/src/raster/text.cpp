// Bitmap text: the 8x8 font drawn as spans, horizontally or turned 90° counter-clockwise.
// Each glyph becomes eight bands of `scale` device rows (for vertical text the glyph is first
// transposed so that its columns become bands); the runs of set bits of a band are spans.
// Every pixel of a cell is written at most once, so translucent text blends once. The cells
// in front of the clip box are skipped without drawing, the ones past it end the loop.
#include "raster/text.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>

namespace df::raster {
namespace {

constexpr char32_t replacement_character = 0xFFFD;

// Decodes the code point at text[offset] and moves offset past it (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF). An ill-formed sequence gives U+FFFD and
// moves past its maximal subpart, at least one byte.
char32_t next_code_point(std::string_view text, std::size_t& offset) {
    auto byte = [&](std::size_t i) {
        return static_cast<unsigned char>(text[i]);
    };
    const unsigned lead = byte(offset);
    if (lead < 0x80) {
        ++offset;
        return lead;
    }
    int length = 0;
    unsigned low = 0x80; // the range of the byte after the lead, narrowed for some leads
    unsigned high = 0xBF;
    char32_t code_point = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        code_point = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        code_point = lead & 0x0F;
        low = lead == 0xE0 ? 0xA0 : low;   // overlong below U+0800
        high = lead == 0xED ? 0x9F : high; // surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        code_point = lead & 0x07;
        low = lead == 0xF0 ? 0x90 : low;   // overlong below U+10000
        high = lead == 0xF4 ? 0x8F : high; // above U+10FFFF
    } else {
        ++offset; // a continuation byte without a lead, C0, C1 or F5..FF
        return replacement_character;
    }
    std::size_t i = offset + 1;
    for (int k = 1; k < length; ++k, ++i) {
        if (i >= text.size() || byte(i) < low || byte(i) > high) {
            offset = i;
            return replacement_character;
        }
        code_point = (code_point << 6) | (byte(i) & 0x3Fu);
        low = 0x80;
        high = 0xBF;
    }
    offset = i;
    return code_point;
}

// The glyph as bands from the bottom of the cell up: band i is glyph row 7 - i.
Glyph horizontal_bands(const Glyph& glyph) {
    Glyph bands{};
    for (int i = 0; i < 8; ++i) {
        bands[static_cast<std::size_t>(i)] = glyph[static_cast<std::size_t>(7 - i)];
    }
    return bands;
}

// The glyph turned 90° counter-clockwise as bands from the bottom up: glyph column c becomes
// band c, and glyph row r becomes bit 7 - r of it (the top row is the leftmost column).
Glyph vertical_bands(const Glyph& glyph) {
    Glyph bands{};
    for (int c = 0; c < 8; ++c) {
        unsigned band = 0;
        for (int r = 0; r < 8; ++r) {
            if (glyph[static_cast<std::size_t>(r)] & (0x80u >> c)) {
                band |= 0x80u >> r;
            }
        }
        bands[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(band);
    }
    return bands;
}

// Draws one cell whose bottom-left pixel is (cell_x, cell_y): band i covers the device rows
// cell_y + i·s … cell_y + (i+1)·s - 1, and its bit 7 - j the columns cell_x + j·s … + s - 1.
// 64-bit coordinates so that no position overflows; each span is clamped before narrowing.
void draw_cell(Canvas& canvas, std::int64_t cell_x, std::int64_t cell_y, const Glyph& bands,
               std::int64_t s, Color color) {
    const DeviceBox& clip = canvas.clip();
    for (int i = 0; i < 8; ++i) {
        const unsigned bits = bands[static_cast<std::size_t>(i)];
        if (bits == 0) {
            continue;
        }
        const std::int64_t y0 = std::max<std::int64_t>(cell_y + i * s, clip.y0);
        const std::int64_t y1 = std::min<std::int64_t>(cell_y + (i + 1) * s - 1, clip.y1);
        if (y0 > y1) {
            continue;
        }
        int column = 0;
        while (column < 8) {
            if ((bits & (0x80u >> column)) == 0) {
                ++column;
                continue;
            }
            const int first = column;
            while (column < 8 && (bits & (0x80u >> column)) != 0) {
                ++column;
            }
            const std::int64_t x0 = std::max<std::int64_t>(cell_x + first * s, clip.x0);
            const std::int64_t x1 = std::min<std::int64_t>(cell_x + column * s - 1, clip.x1);
            if (x0 > x1) {
                continue;
            }
            for (std::int64_t y = y0; y <= y1; ++y) {
                canvas.span(static_cast<int>(y), static_cast<int>(x0), static_cast<int>(x1), color);
            }
        }
    }
}

int saturated_length(std::size_t cells, std::int64_t cell_size) {
    if (cells > static_cast<std::size_t>(INT_MAX / cell_size)) {
        return INT_MAX;
    }
    return static_cast<int>(static_cast<std::int64_t>(cells) * cell_size);
}

} // namespace

std::size_t text_cell_count(std::string_view text) {
    std::size_t cells = 0;
    std::size_t offset = 0;
    while (offset < text.size()) {
        next_code_point(text, offset);
        ++cells;
    }
    return cells;
}

TextExtent text_extent(std::string_view text, int scale, TextDirection direction) {
    const std::int64_t cell = std::int64_t{font_cell_size} * std::max(scale, 1);
    const int across = static_cast<int>(std::min<std::int64_t>(cell, INT_MAX));
    const int along = saturated_length(text_cell_count(text), cell);
    if (direction == TextDirection::Vertical) {
        return {across, along};
    }
    return {along, across};
}

void draw_text(Canvas& canvas, int x, int y_top, std::string_view text, int scale,
               TextDirection direction, Color color) {
    const DeviceBox& clip = canvas.clip();
    if (clip.empty() || text.empty()) {
        return;
    }
    const std::int64_t s = std::max(scale, 1);
    const std::int64_t cell = font_cell_size * s;
    const bool vertical = direction == TextDirection::Vertical;
    std::int64_t cell_x = x;
    std::int64_t cell_y = std::int64_t{y_top} - cell + 1;

    // The fixed coordinate must meet the clip box, the advancing one is tested per cell.
    const std::int64_t across = vertical ? cell_x : cell_y;
    const std::int64_t across_low = vertical ? clip.x0 : clip.y0;
    const std::int64_t across_high = vertical ? clip.x1 : clip.y1;
    if (across > across_high || across + cell - 1 < across_low) {
        return;
    }
    const std::int64_t along_low = vertical ? clip.y0 : clip.x0;
    const std::int64_t along_high = vertical ? clip.y1 : clip.x1;
    std::int64_t& along = vertical ? cell_y : cell_x;

    std::size_t offset = 0;
    while (offset < text.size() && along <= along_high) {
        const Glyph& glyph = glyph_for(next_code_point(text, offset));
        if (along + cell - 1 >= along_low) {
            draw_cell(canvas, cell_x, cell_y,
                      vertical ? vertical_bands(glyph) : horizontal_bands(glyph), s, color);
        }
        along += cell;
    }
}

} // namespace df::raster
