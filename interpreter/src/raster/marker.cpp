// Polymarkers (GKS polymarker types dot, plus, star, circle, cross) as fixed 7x7 bitmaps.
// The circle is the midpoint circle of radius 3; the star is the plus and the cross together.
// A bitmap is drawn as the runs of set bits of each row, one span each, so no pixel of a
// marker is written twice.
#include "raster/marker.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace df::raster {
namespace {

// Row 0 is the top row; bit 7 is the leftmost column and bit 1 the rightmost.
using MarkerBitmap = std::array<std::uint8_t, marker_size>;

// clang-format off
constexpr MarkerBitmap dot_bitmap{{
    0b00000000,
    0b00000000,
    0b00000000,
    0b00010000,
    0b00000000,
    0b00000000,
    0b00000000}};
constexpr MarkerBitmap plus_bitmap{{
    0b00010000,
    0b00010000,
    0b00010000,
    0b11111110,
    0b00010000,
    0b00010000,
    0b00010000}};
constexpr MarkerBitmap star_bitmap{{
    0b10010010,
    0b01010100,
    0b00111000,
    0b11111110,
    0b00111000,
    0b01010100,
    0b10010010}};
constexpr MarkerBitmap circle_bitmap{{
    0b00111000,
    0b01000100,
    0b10000010,
    0b10000010,
    0b10000010,
    0b01000100,
    0b00111000}};
constexpr MarkerBitmap cross_bitmap{{
    0b10000010,
    0b01000100,
    0b00101000,
    0b00010000,
    0b00101000,
    0b01000100,
    0b10000010}};
// clang-format on

const MarkerBitmap& bitmap_of(MarkerType type) {
    switch (type) {
    case MarkerType::Dot:
        return dot_bitmap;
    case MarkerType::Plus:
        return plus_bitmap;
    case MarkerType::Star:
        return star_bitmap;
    case MarkerType::Circle:
        return circle_bitmap;
    case MarkerType::Cross:
        return cross_bitmap;
    }
    return star_bitmap;
}

} // namespace

void draw_marker(Canvas& canvas, int x, int y, MarkerType type, Color color) {
    const DeviceBox& clip = canvas.clip();
    const MarkerBitmap& bitmap = bitmap_of(type);
    // 64-bit so that a centre near INT_MIN or INT_MAX does not overflow.
    const std::int64_t left = std::int64_t{x} - marker_radius;
    const std::int64_t top = std::int64_t{y} + marker_radius;
    for (int r = 0; r < marker_size; ++r) {
        const std::int64_t row_y = top - r;
        const unsigned bits = bitmap[static_cast<std::size_t>(r)];
        if (bits == 0 || row_y < clip.y0 || row_y > clip.y1) {
            continue;
        }
        int column = 0;
        while (column < marker_size) {
            if ((bits & (0x80u >> column)) == 0) {
                ++column;
                continue;
            }
            const int first = column;
            while (column < marker_size && (bits & (0x80u >> column)) != 0) {
                ++column;
            }
            const std::int64_t x0 = std::max<std::int64_t>(left + first, clip.x0);
            const std::int64_t x1 = std::min<std::int64_t>(left + column - 1, clip.x1);
            if (x0 <= x1) {
                canvas.span(static_cast<int>(row_y), static_cast<int>(x0), static_cast<int>(x1),
                            color);
            }
        }
    }
}

} // namespace df::raster
