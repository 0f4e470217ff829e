// Script words for attribute values, color names, numbers and quoted text.
#include <df/names.hpp>

#include <fmt/format.h>

#include <array>
#include <utility>

namespace df {

namespace {

template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<LineStyle, 5> line_styles{{{LineStyle::Solid, "solid"},
                                               {LineStyle::Dotted, "dotted"},
                                               {LineStyle::Dashed, "dashed"},
                                               {LineStyle::Center, "center"},
                                               {LineStyle::Pattern, "pattern"}}};

constexpr NameTable<FillStyle, 14> fill_styles{{{FillStyle::Hollow, "hollow"},
                                                {FillStyle::Empty, "empty"},
                                                {FillStyle::Solid, "solid"},
                                                {FillStyle::Line, "line"},
                                                {FillStyle::LtSlash, "ltslash"},
                                                {FillStyle::Slash, "slash"},
                                                {FillStyle::BkSlash, "bkslash"},
                                                {FillStyle::LtBkSlash, "ltbkslash"},
                                                {FillStyle::Hatch, "hatch"},
                                                {FillStyle::XHatch, "xhatch"},
                                                {FillStyle::Interleave, "interleave"},
                                                {FillStyle::WideDot, "widedot"},
                                                {FillStyle::CloseDot, "closedot"},
                                                {FillStyle::Pattern, "pattern"}}};

constexpr NameTable<LineAlgorithm, 2> line_algorithms{
    {{LineAlgorithm::Bresenham, "bresenham"}, {LineAlgorithm::Dda, "dda"}}};

constexpr NameTable<TextDirection, 2> text_directions{
    {{TextDirection::Horizontal, "horizontal"}, {TextDirection::Vertical, "vertical"}}};

constexpr NameTable<MarkerType, 5> markers{{{MarkerType::Dot, "dot"},
                                            {MarkerType::Plus, "plus"},
                                            {MarkerType::Star, "star"},
                                            {MarkerType::Circle, "circle"},
                                            {MarkerType::Cross, "cross"}}};

template <class Enum, std::size_t N>
std::string_view name_of(const NameTable<Enum, N>& table, Enum value) {
    for (const auto& [e, name] : table) {
        if (e == value) {
            return name;
        }
    }
    return "?";
}

template <class Enum, std::size_t N>
std::optional<Enum> parse_word(const NameTable<Enum, N>& table, std::string_view word) {
    for (const auto& [e, name] : table) {
        if (name == word) {
            return e;
        }
    }
    return std::nullopt;
}

} // namespace

std::string_view line_style_name(LineStyle style) {
    return name_of(line_styles, style);
}
std::optional<LineStyle> parse_line_style(std::string_view word) {
    return parse_word(line_styles, word);
}
std::string_view fill_style_name(FillStyle style) {
    return name_of(fill_styles, style);
}
std::optional<FillStyle> parse_fill_style(std::string_view word) {
    return parse_word(fill_styles, word);
}
std::string_view line_algorithm_name(LineAlgorithm algorithm) {
    return name_of(line_algorithms, algorithm);
}
std::optional<LineAlgorithm> parse_line_algorithm(std::string_view word) {
    return parse_word(line_algorithms, word);
}
std::string_view text_direction_name(TextDirection direction) {
    return name_of(text_directions, direction);
}
std::optional<TextDirection> parse_text_direction(std::string_view word) {
    return parse_word(text_directions, word);
}
std::string_view marker_name(MarkerType type) {
    return name_of(markers, type);
}
std::optional<MarkerType> parse_marker(std::string_view word) {
    return parse_word(markers, word);
}

std::string color_name(Color color) {
    if (const auto name = bgi_color_name(color)) {
        return std::string(*name);
    }
    if (color.opaque()) {
        return fmt::format("#{:06x}", color.argb & 0xFFFFFFu);
    }
    return fmt::format("#{:06x}{:02x}", color.argb & 0xFFFFFFu, color.alpha());
}

std::optional<unsigned> hex_digit_value(char c) {
    if (c >= '0' && c <= '9') {
        return static_cast<unsigned>(c - '0');
    }
    if (c >= 'a' && c <= 'f') {
        return static_cast<unsigned>(c - 'a' + 10);
    }
    if (c >= 'A' && c <= 'F') {
        return static_cast<unsigned>(c - 'A' + 10);
    }
    return std::nullopt;
}

std::optional<Color> parse_color(std::string_view word) {
    if (const auto named = bgi_color(word)) {
        return named;
    }
    if (word.size() != 7 && word.size() != 9) {
        return std::nullopt;
    }
    if (word[0] != '#') {
        return std::nullopt;
    }
    std::uint32_t value = 0;
    for (char c : word.substr(1)) {
        const auto d = hex_digit_value(c);
        if (!d) {
            return std::nullopt;
        }
        value = (value << 4) | *d;
    }
    if (word.size() == 7) {
        return Color{0xFF000000u | value};
    }
    return Color{(value >> 8) | (value << 24)}; // rrggbbaa → aarrggbb
}

std::string format_number(double value) {
    // fmt's default for double is the shortest representation that round-trips.
    return fmt::format("{}", value);
}

std::string quote_text(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
                out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
            } else {
                out += c;
            }
        }
    }
    out += '"';
    return out;
}

} // namespace df
