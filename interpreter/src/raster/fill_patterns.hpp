// The ten BGI fill patterns as 8x8 bitmaps, and the Paint that each df::FillStyle fills with.
#pragma once

#include "raster/canvas.hpp"

#include <df/attributes.hpp>
#include <df/color.hpp>

#include <cstdint>
#include <optional>

namespace df::raster {

// 8 rows of 8 bits, row 0 (the top) in the most significant byte, the leftmost pixel of a row
// in its most significant bit: the layout of AttributeState::fill_pattern and Paint::pattern.
namespace bgi_pattern {
inline constexpr std::uint64_t line = 0xFFFF0000FFFF0000u;        // LINE_FILL  ---
inline constexpr std::uint64_t lt_slash = 0x0102040810204080u;    // LTSLASH_FILL  ///
inline constexpr std::uint64_t slash = 0xE0C183070E1C3870u;       // SLASH_FILL  /// thick
inline constexpr std::uint64_t bk_slash = 0xF0783C1E0F87C3E1u;    // BKSLASH_FILL  \\\ thick
inline constexpr std::uint64_t lt_bk_slash = 0xA5D269B45A2D964Bu; // LTBKSLASH_FILL  \\\ .
inline constexpr std::uint64_t hatch = 0xFF888888FF888888u;       // HATCH_FILL  +++
inline constexpr std::uint64_t x_hatch = 0x8142241818244281u;     // XHATCH_FILL  xxx
inline constexpr std::uint64_t interleave = 0xCC33CC33CC33CC33u;  // INTERLEAVE_FILL
inline constexpr std::uint64_t wide_dot = 0x8000080080000800u;    // WIDE_DOT_FILL
inline constexpr std::uint64_t close_dot = 0x8800220088002200u;   // CLOSE_DOT_FILL
} // namespace bgi_pattern

// The bitmap of a patterned style (Line … CloseDot, and Pattern, which gives user_pattern);
// Solid is all ones, Empty all zeros; Hollow has none.
std::optional<std::uint64_t> fill_pattern_bits(FillStyle style, std::uint64_t user_pattern);

// What the interior of an area with this style is painted with: Solid → the fill color,
// Empty → the background color, the patterns and Pattern → set bits the fill color and clear
// bits the background (BGI), Hollow → nothing (no interior is drawn).
std::optional<Paint> paint_for(FillStyle style, Color fill, Color background,
                               std::uint64_t user_pattern);

} // namespace df::raster
