// Renderer: the interpreter for programs that draw frame after frame (the viewer, dfrender,
// animations). It owns a double-buffered Frame, renders full frames in horizontal bands on
// several threads, and when only a few segments changed since the back buffer was last drawn
// redraws only the damaged region: the old and new device bounds of the changed segments,
// where the segments that intersect it are drawn again in priority order, clipped to it. Every
// path gives exactly the pixels of df::render (tested on random edit sequences).
#pragma once

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>
#include <df/view.hpp>

#include <cstddef>
#include <memory>

namespace df {

enum class Incremental : std::uint8_t { Off, On };

struct RenderOptions {
    unsigned threads = 0; // 0: the cores available
    Incremental incremental = Incremental::On;
};

// What the last frame cost, for overlays and benchmarks.
struct RenderStats {
    bool full = true;              // a full redraw (else incremental)
    std::size_t damaged_rects = 0; // incremental: the rectangles redrawn
    std::size_t damaged_pixels = 0;
    std::size_t segments_drawn = 0; // segment walks into the frame
    unsigned threads = 1;
};

class Renderer {
public:
    explicit Renderer(RenderOptions options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the display file into the back buffer (incrementally when it can), swaps, and
    // returns the front buffer, which holds the new picture until the next call.
    const Framebuffer& render_frame(const DisplayFile& file, const View& view);
    const Framebuffer& front() const;

    // A full redraw into any framebuffer, on the renderer's threads.
    void render(const DisplayFile& file, const View& view, Framebuffer& target);

    // The device bounds of a segment, cached by revision and view.
    DeviceBounds bounds(const DisplayFile& file, const View& view, SegmentName name);

    const RenderStats& last_stats() const;
    unsigned threads() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace df
