// Entry points: colours, line and fill settings, the write mode, the viewport, clearing, pages.
#include "api.hpp"

#include <algorithm>

namespace {

using df::bgi::State;
using df::bgi::state;

bool is_rgb(int color) {
    return (static_cast<unsigned>(color) & df::bgi::rgb_flag) == df::bgi::rgb_flag;
}

int color_value(int color) {
    return is_rgb(color) ? color : (color & 15);
}

} // namespace

DFBGI_WEAK void setcolor(int color) {
    state().color = color_value(color);
}
DFBGI_WEAK int getcolor(void) {
    return state().color;
}

// On EGA and VGA the background is palette entry 0: changing it changes every pixel drawn in
// colour 0 at once.
DFBGI_WEAK void setbkcolor(int color) {
    State& s = state();
    s.background = color_value(color);
    if (is_rgb(color)) {
        const auto bits = static_cast<unsigned>(color);
        s.background_rgb =
            0xFF000000u | ((bits & 0xFFu) << 16) | (bits & 0xFF00u) | ((bits >> 16) & 0xFFu);
    } else {
        static constexpr signed char defaults[16] = {0,  1,  2,  3,  4,  5,  20, 7,
                                                     56, 57, 58, 59, 60, 61, 62, 63};
        s.background_rgb.reset();
        s.palette[0] = defaults[color & 15];
    }
    s.changed();
}
DFBGI_WEAK int getbkcolor(void) {
    return state().background;
}

DFBGI_WEAK void setlinestyle(int linestyle, unsigned upattern, int thickness) {
    State& s = state();
    if (linestyle < SOLID_LINE || linestyle > USERBIT_LINE ||
        (thickness != NORM_WIDTH && thickness != THICK_WIDTH)) {
        s.result = grError;
        return;
    }
    s.line_style = linestyle;
    s.line_pattern = linestyle == USERBIT_LINE ? (upattern & 0xFFFFu) : s.line_pattern;
    if (linestyle != USERBIT_LINE) {
        static constexpr unsigned masks[4] = {0xFFFF, 0xCCCC, 0xF1F8, 0xF8F8};
        s.line_pattern = masks[linestyle];
    }
    s.thickness = thickness;
}

DFBGI_WEAK void getlinesettings(struct linesettingstype* lineinfo) {
    if (lineinfo == nullptr) {
        return;
    }
    const State& s = state();
    lineinfo->linestyle = s.line_style;
    lineinfo->upattern = s.line_pattern;
    lineinfo->thickness = s.thickness;
}

DFBGI_WEAK void setfillstyle(int pattern, int color) {
    State& s = state();
    if (pattern < EMPTY_FILL || pattern > USER_FILL) {
        s.result = grError;
        return;
    }
    // USER_FILL is chosen with setfillpattern; asked for here it keeps the pattern set there.
    s.fill_style = pattern;
    s.fill_color = color_value(color);
}

DFBGI_WEAK void setfillpattern(const char* upattern, int color) {
    State& s = state();
    if (upattern != nullptr) {
        for (std::size_t i = 0; i < 8; ++i) {
            s.fill_pattern[i] = static_cast<unsigned char>(upattern[i]);
        }
    }
    s.fill_style = USER_FILL;
    s.fill_color = color_value(color);
}

DFBGI_WEAK void getfillpattern(char* pattern) {
    if (pattern == nullptr) {
        return;
    }
    for (std::size_t i = 0; i < 8; ++i) {
        pattern[i] = static_cast<char>(state().fill_pattern[i]);
    }
}

DFBGI_WEAK void getfillsettings(struct fillsettingstype* fillinfo) {
    if (fillinfo != nullptr) {
        fillinfo->pattern = state().fill_style;
        fillinfo->color = state().fill_color;
    }
}

// Lines, rectangles and polygons only (as Borland's); COPY_PUT and XOR_PUT.
DFBGI_WEAK void setwritemode(int mode) {
    if (mode == COPY_PUT || mode == XOR_PUT) {
        state().write_mode = mode;
    }
}

DFBGI_WEAK void setviewport(int left, int top, int right, int bottom, int clip) {
    State& s = state();
    if (!df::bgi::require_open()) {
        return;
    }
    if (left < 0 || top < 0 || right >= s.width || bottom >= s.height || left > right ||
        top > bottom) {
        s.result = grError;
        return;
    }
    s.set_viewport({left, top, right, bottom, clip != 0});
}

DFBGI_WEAK void getviewsettings(struct viewporttype* viewport) {
    if (viewport == nullptr) {
        return;
    }
    const auto& v = state().viewport;
    *viewport = {v.left, v.top, v.right, v.bottom, v.clip ? 1 : 0};
}

DFBGI_WEAK void clearviewport(void) {
    state().clear_viewport();
}
DFBGI_WEAK void cleardevice(void) {
    state().clear_device();
}

// Two pages (our front and back buffers) in every mode.
DFBGI_WEAK void setactivepage(int page) {
    if (page == 0 || page == 1) {
        state().set_active_page(page);
    } else {
        state().result = grError;
    }
}

DFBGI_WEAK void setvisualpage(int page) {
    if (page == 0 || page == 1) {
        state().set_visual_page(page);
    } else {
        state().result = grError;
    }
}

DFBGI_WEAK int getactivepage(void) {
    return state().active_page;
}
DFBGI_WEAK int getvisualpage(void) {
    return state().visual_page;
}

// WinBGIm double buffering: the drawn page becomes visible and drawing goes to the other one.
DFBGI_WEAK void swapbuffers(void) {
    State& s = state();
    const int drawn = s.active_page;
    s.set_active_page(s.visual_page);
    s.set_visual_page(drawn);
}
