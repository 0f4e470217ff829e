// Entry points: text in the 8x8 font (every BGI font is drawn with it, scaled by the character
// size), justification, sizes, and WinBGIm's bgiout stream.
#include "api.hpp"

#include <string>

namespace {

using df::bgi::State;
using df::bgi::state;

// Draws text at the viewport-relative (x, y) with the justification: the box of the text
// (textwidth x textheight, turned for VERT_DIR) is placed so that x is its left edge, centre
// or right edge and y its top, centre or bottom edge.
void draw_text(int x, int y, const char* text) {
    State& s = state();
    if (text == nullptr || *text == '\0') {
        return;
    }
    const int along = s.text_width(text);
    const int across = s.text_height(text);
    const bool vertical = s.direction == VERT_DIR;
    const int box_width = vertical ? across : along;
    const int box_height = vertical ? along : across;
    int left = x;
    if (s.justify_horizontal == CENTER_TEXT) {
        left = x - box_width / 2;
    } else if (s.justify_horizontal == RIGHT_TEXT) {
        left = x - box_width + 1;
    }
    int top = y;
    if (s.justify_vertical == CENTER_TEXT) {
        top = y - box_height / 2;
    } else if (s.justify_vertical == BOTTOM_TEXT) {
        top = y - box_height + 1;
    }
    // The interpreter anchors text at the top-left of its first cell, which for vertical text
    // (reading upwards) is the bottom cell of the box.
    const int anchor_y = vertical ? top + box_height - across : top;
    const df::Point anchor = s.world(left, anchor_y);
    const std::string chars(text);
    s.record(State::Attributes::Text, [&](df::DisplayFile& f) { f.text(anchor, chars); });
}

} // namespace

DFBGI_WEAK void settextstyle(int font, int direction, int charsize) {
    State& s = state();
    if (font < DEFAULT_FONT || font > BOLD_FONT) {
        s.result = grInvalidFontNum;
        return;
    }
    s.font = font;
    s.direction = direction == VERT_DIR ? VERT_DIR : HORIZ_DIR;
    s.char_size = std::clamp(charsize, 0, 10);
    if (s.char_size == 0 && font == DEFAULT_FONT) {
        s.char_size = 1;
    }
}

DFBGI_WEAK void setusercharsize(int multx, int divx, int multy, int divy) {
    State& s = state();
    if (divx == 0 || divy == 0) {
        s.result = grError;
        return;
    }
    s.user_mult_x = multx;
    s.user_div_x = divx;
    s.user_mult_y = multy;
    s.user_div_y = divy;
}

DFBGI_WEAK void settextjustify(int horiz, int vert) {
    State& s = state();
    if (horiz < LEFT_TEXT || horiz > RIGHT_TEXT || vert < BOTTOM_TEXT || vert > TOP_TEXT) {
        s.result = grError;
        return;
    }
    s.justify_horizontal = horiz;
    s.justify_vertical = vert;
}

DFBGI_WEAK void gettextsettings(struct textsettingstype* texttypeinfo) {
    if (texttypeinfo == nullptr) {
        return;
    }
    const State& s = state();
    *texttypeinfo = {s.font, s.direction, s.char_size, s.justify_horizontal, s.justify_vertical};
}

DFBGI_WEAK int textwidth(const char* textstring) {
    return state().text_width(textstring);
}
DFBGI_WEAK int textheight(const char* textstring) {
    return state().text_height(textstring);
}

DFBGI_WEAK void outtextxy(int x, int y, const char* textstring) {
    draw_text(x, y, textstring);
}

// The current position moves on only for left-justified horizontal text (Borland).
DFBGI_WEAK void outtext(const char* textstring) {
    State& s = state();
    draw_text(s.cp_x, s.cp_y, textstring);
    if (s.direction == HORIZ_DIR && s.justify_horizontal == LEFT_TEXT) {
        s.cp_x += s.text_width(textstring);
    }
}

std::ostringstream bgiout;

void outstream(std::ostringstream& out) {
    const std::string text = out.str();
    out.str("");
    State& s = state();
    draw_text(s.cp_x, s.cp_y, text.c_str());
    if (s.direction == HORIZ_DIR && s.justify_horizontal == LEFT_TEXT) {
        s.cp_x += s.text_width(text.c_str());
    }
}

void outstreamxy(int x, int y, std::ostringstream& out) {
    const std::string text = out.str();
    out.str("");
    draw_text(x, y, text.c_str());
}

void outstream(void) {
    outstream(bgiout);
}

void outstreamxy(int x, int y) {
    outstreamxy(x, y, bgiout);
}
