// Helpers of the BGI unit tests: a fresh headless 640x480 graphics state, and a rectangle of
// the active page as ASCII art ('.' colour 0, '1'…'9', 'A'…'F' the other indices, '#' RGB).
#pragma once

#include "state.hpp"

#include <graphics.h>

#include <cstdlib>
#include <string>

namespace bgi_test {

inline void open_graphics() {
    setenv("DFBGI_HEADLESS", "1", 1);
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
}

// Rows y0 … y1 of columns x0 … x1 (absolute), one line per row.
inline std::string art(int x0, int y0, int x1, int y1) {
    std::string out;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const df::bgi::Logical v = df::bgi::state().pixel(x, y);
            if (!df::bgi::is_index(v)) {
                out += '#';
            } else {
                out += ".123456789ABCDEF"[v & 15u];
            }
        }
        out += '\n';
    }
    return out;
}

} // namespace bgi_test
