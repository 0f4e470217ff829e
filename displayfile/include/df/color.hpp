// Colors as 32-bit ARGB values (the byte order of SDL_PIXELFORMAT_ARGB8888 and Cairo's ARGB32),
// and the 16 colors of the BGI palette that scripts name.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace df {

struct Color {
    std::uint32_t argb = 0xFF000000u;

    static constexpr Color rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        return {0xFF000000u | (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b};
    }
    static constexpr Color rgba(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
        return {(std::uint32_t{a} << 24) | (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b};
    }
    constexpr std::uint8_t alpha() const { return static_cast<std::uint8_t>(argb >> 24); }
    constexpr std::uint8_t red() const { return static_cast<std::uint8_t>(argb >> 16); }
    constexpr std::uint8_t green() const { return static_cast<std::uint8_t>(argb >> 8); }
    constexpr std::uint8_t blue() const { return static_cast<std::uint8_t>(argb); }
    constexpr bool opaque() const { return alpha() == 0xFF; }

    friend bool operator==(const Color&, const Color&) = default;
};

// The 16 BGI colors in their palette order (BLACK = 0 … WHITE = 15), with the values of the
// standard VGA palette.
struct NamedColor {
    std::string_view name;
    Color color;
};

inline constexpr std::array<NamedColor, 16> bgi_palette{{
    {"black", {0xFF000000u}},
    {"blue", {0xFF0000AAu}},
    {"green", {0xFF00AA00u}},
    {"cyan", {0xFF00AAAAu}},
    {"red", {0xFFAA0000u}},
    {"magenta", {0xFFAA00AAu}},
    {"brown", {0xFFAA5500u}},
    {"lightgray", {0xFFAAAAAAu}},
    {"darkgray", {0xFF555555u}},
    {"lightblue", {0xFF5555FFu}},
    {"lightgreen", {0xFF55FF55u}},
    {"lightcyan", {0xFF55FFFFu}},
    {"lightred", {0xFFFF5555u}},
    {"lightmagenta", {0xFFFF55FFu}},
    {"yellow", {0xFFFFFF55u}},
    {"white", {0xFFFFFFFFu}},
}};

namespace colors {
inline constexpr Color black = bgi_palette[0].color;
inline constexpr Color blue = bgi_palette[1].color;
inline constexpr Color green = bgi_palette[2].color;
inline constexpr Color cyan = bgi_palette[3].color;
inline constexpr Color red = bgi_palette[4].color;
inline constexpr Color magenta = bgi_palette[5].color;
inline constexpr Color brown = bgi_palette[6].color;
inline constexpr Color light_gray = bgi_palette[7].color;
inline constexpr Color dark_gray = bgi_palette[8].color;
inline constexpr Color light_blue = bgi_palette[9].color;
inline constexpr Color light_green = bgi_palette[10].color;
inline constexpr Color light_cyan = bgi_palette[11].color;
inline constexpr Color light_red = bgi_palette[12].color;
inline constexpr Color light_magenta = bgi_palette[13].color;
inline constexpr Color yellow = bgi_palette[14].color;
inline constexpr Color white = bgi_palette[15].color;
} // namespace colors

// The palette color with this name, if any.
constexpr std::optional<Color> bgi_color(std::string_view name) {
    for (const auto& entry : bgi_palette) {
        if (entry.name == name) {
            return entry.color;
        }
    }
    return std::nullopt;
}

// The palette name of this color, if it is one of the 16.
constexpr std::optional<std::string_view> bgi_color_name(Color color) {
    for (const auto& entry : bgi_palette) {
        if (entry.color == color) {
            return entry.name;
        }
    }
    return std::nullopt;
}

} // namespace df
