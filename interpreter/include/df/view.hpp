// View: the scene state that is not in any segment: frame size, background, window, viewport
// and clipping (../shared/spec/dfs.md, "Frame and view").
#pragma once

#include <df/color.hpp>

#include <cstdint>
#include <optional>

namespace df {

// An axis-aligned box given by two corners. A window with ymin > ymax (or xmin > xmax) flips
// the picture: that is how y-down screen coordinates are had.
struct Box {
    double xmin = 0.0;
    double ymin = 0.0;
    double xmax = 0.0;
    double ymax = 0.0;
    friend bool operator==(const Box&, const Box&) = default;
};

enum class Clipping : std::uint8_t { Off, On };

// The largest frame width and height that render(…, Framebuffer&) and Renderer allocate
// (16384x16384 is 1 GiB): a bigger view gets a frame of at most this size, drawn as
// render(…, PixelView) draws a view bigger than its target. So a hostile `size 100000 100000`
// cannot exhaust memory. To draw bigger pictures, render into a PixelView of memory you own.
inline constexpr int max_frame_dimension = 16384;

struct View {
    int width = 800;
    int height = 600;
    Color background = colors::black;
    std::optional<Box> window;   // world window; none = the whole frame in pixels
    std::optional<Box> viewport; // device viewport (pixels, origin bottom-left); none = frame
    Clipping clipping = Clipping::On;

    Box frame_box() const {
        return {0.0, 0.0, static_cast<double>(width), static_cast<double>(height)};
    }
    Box window_or_frame() const { return window ? *window : frame_box(); }
    Box viewport_or_frame() const { return viewport ? *viewport : frame_box(); }
    friend bool operator==(const View&, const View&) = default;
};

} // namespace df
