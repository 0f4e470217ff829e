// Primitive attributes (line, fill, text, marker, pick id) and segment attributes, with the
// defaults of ../shared/spec/dfs.md and ../shared/spec/segments.md.
#pragma once

#include <df/color.hpp>
#include <df/transform.hpp>

#include <cstdint>

namespace df {

// BGI line styles; Pattern uses a user 16-bit mask, most significant bit first along the line.
enum class LineStyle : std::uint8_t { Solid, Dotted, Dashed, Center, Pattern };

// The masks of BGI's predefined styles (SOLID_LINE 0xFFFF, DOTTED_LINE 0xCCCC, CENTER_LINE
// 0xF1F8, DASHED_LINE 0xF8F8), bit 15 first; the pattern runs on along a polyline.
constexpr std::uint16_t line_style_mask(LineStyle style, std::uint16_t user_pattern) {
    switch (style) {
    case LineStyle::Solid:
        return 0xFFFF;
    case LineStyle::Dotted:
        return 0xCCCC;
    case LineStyle::Center:
        return 0xF1F8;
    case LineStyle::Dashed:
        return 0xF8F8;
    case LineStyle::Pattern:
        return user_pattern;
    }
    return 0xFFFF;
}

// Fill styles: Hollow (no interior, GKS), Empty (the background color, BGI), Solid, the ten
// BGI patterns, and a user 8x8 pattern.
enum class FillStyle : std::uint8_t {
    Hollow,
    Empty,
    Solid,
    Line,
    LtSlash,
    Slash,
    BkSlash,
    LtBkSlash,
    Hatch,
    XHatch,
    Interleave,
    WideDot,
    CloseDot,
    Pattern,
};

enum class LineAlgorithm : std::uint8_t { Bresenham, Dda };
enum class TextDirection : std::uint8_t { Horizontal, Vertical };
enum class MarkerType : std::uint8_t { Dot, Plus, Star, Circle, Cross };

// The attribute state a segment starts from when it is drawn (BGI's defaults), and that the
// display file tracks per segment to record an attribute only when it changes something.
struct AttributeState {
    Color color = colors::white;
    LineStyle line_style = LineStyle::Solid;
    std::uint16_t line_pattern = 0xFFFF; // the user mask; meaningful with LineStyle::Pattern
    std::uint32_t line_width = 1;
    FillStyle fill_style = FillStyle::Solid;
    Color fill_color = colors::white;
    std::uint64_t fill_pattern = 0; // 8 rows of 8 bits, row 0 in the top byte; with Pattern
    LineAlgorithm line_algorithm = LineAlgorithm::Bresenham;
    std::uint32_t text_size = 1;
    TextDirection text_direction = TextDirection::Horizontal;
    MarkerType marker = MarkerType::Star;
    std::int32_t pick_id = 0;

    friend bool operator==(const AttributeState&, const AttributeState&) = default;
};

enum class Visibility : std::uint8_t { Invisible, Visible };
enum class Highlighting : std::uint8_t { Off, On };
enum class Detectability : std::uint8_t { Undetectable, Detectable };

// A segment's own attributes, at the contract's defaults.
struct SegmentAttributes {
    Visibility visibility = Visibility::Visible;
    Transform2D transform{};
    Highlighting highlighting = Highlighting::Off;
    double priority = 0.0;
    Detectability detectability = Detectability::Undetectable;

    friend bool operator==(const SegmentAttributes&, const SegmentAttributes&) = default;
};

} // namespace df
