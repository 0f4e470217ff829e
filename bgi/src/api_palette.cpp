// Entry points: the palette (16 entries holding EGA colour numbers 0 … 63) and the VGA DAC
// behind it (setrgbpalette). Presenting maps every pixel through them, so a change shows on the
// pixels already drawn, as on VGA.
#include "api.hpp"

namespace {

using df::bgi::State;
using df::bgi::state;

struct palettetype default_palette_value = {
    16, {0, 1, 2, 3, 4, 5, 20, 7, 56, 57, 58, 59, 60, 61, 62, 63}};

int rgb_value(int color) {
    const df::bgi::Logical logical = df::bgi::logical_color(color);
    const std::uint32_t argb =
        df::bgi::is_index(logical) ? state().display_colors()[logical & 15u] : logical;
    return static_cast<int>(df::bgi::rgb_flag | ((argb & 0xFFu) << 16) | (argb & 0xFF00u) |
                            ((argb >> 16) & 0xFFu));
}

} // namespace

DFBGI_WEAK void setpalette(int colornum, int color) {
    State& s = state();
    if (colornum < 0 || colornum > 15) {
        s.result = grError;
        return;
    }
    s.palette[static_cast<std::size_t>(colornum)] = static_cast<signed char>(color & 63);
    if (colornum == 0) {
        s.background_rgb.reset();
    }
    s.changed();
}

DFBGI_WEAK void setallpalette(const struct palettetype* palette) {
    if (palette == nullptr) {
        return;
    }
    State& s = state();
    const int count = palette->size < 16 ? palette->size : 16;
    for (int i = 0; i < count; ++i) {
        // -1 leaves an entry as it is (Borland).
        if (palette->colors[i] != -1) {
            s.palette[static_cast<std::size_t>(i)] =
                static_cast<signed char>(palette->colors[i] & 63);
        }
    }
    s.background_rgb.reset();
    s.changed();
}

DFBGI_WEAK void getpalette(struct palettetype* palette) {
    if (palette == nullptr) {
        return;
    }
    palette->size = 16;
    for (std::size_t i = 0; i < 16; ++i) {
        palette->colors[i] = state().palette[i];
    }
}

DFBGI_WEAK struct palettetype* getdefaultpalette(void) {
    return &default_palette_value;
}
DFBGI_WEAK int getpalettesize(void) {
    return 16;
}

// VGA: the DAC register colornum (0 … 63, as the palette entries name them) gets the colour;
// only the 6 high bits of each component count, as on the VGA DAC.
DFBGI_WEAK void setrgbpalette(int colornum, int red, int green, int blue) {
    State& s = state();
    if (colornum < 0 || colornum > 63) {
        s.result = grError;
        return;
    }
    const auto level = [](int v) {
        return static_cast<std::uint32_t>(v) & 0xFCu;
    };
    s.dac[static_cast<std::size_t>(colornum)] =
        0xFF000000u | (level(red) << 16) | (level(green) << 8) | level(blue);
    s.changed();
}

// WinBGIm: the COLOR(r, g, b) value a colour looks like now.
DFBGI_WEAK int converttorgb(int color) {
    return rgb_value(color);
}
DFBGI_WEAK int getdisplaycolor(int color) {
    return rgb_value(color);
}
