// Renders a display file into a small frame and draws it as ASCII art: '.' for the background,
// '#' for anything else (or one character per listed color), top row first.
#pragma once

#include <df/display_file.hpp>
#include <df/interpreter.hpp>

#include <map>
#include <string>

namespace df_test {

inline std::string ascii(const df::Framebuffer& fb, df::Color background = df::colors::black,
                         const std::map<std::uint32_t, char>& legend = {}) {
    std::string out;
    for (int r = 0; r < fb.height(); ++r) {
        for (int x = 0; x < fb.width(); ++x) {
            const std::uint32_t p = fb.at(x, r);
            if (p == background.argb) {
                out += '.';
            } else if (const auto it = legend.find(p); it != legend.end()) {
                out += it->second;
            } else {
                out += '#';
            }
        }
        out += '\n';
    }
    return out;
}

inline df::Framebuffer rendered(const df::DisplayFile& file, const df::View& view) {
    df::Framebuffer fb;
    df::render(file, view, fb);
    return fb;
}

inline df::View small_view(int width, int height) {
    df::View view;
    view.width = width;
    view.height = height;
    return view;
}

} // namespace df_test
