// Renderer: the interpreter for programs that draw frame after frame (the viewer, dfrender,
// animations). It owns one framebuffer, renders full frames into it in horizontal bands on
// several threads, and when only a few segments changed since its last frame redraws only the
// damaged region in place: the old and new device bounds of the changed segments, where the
// segments that intersect it are drawn again in priority order, clipped to it. Every path
// gives exactly the pixels of df::render (tested on random edit sequences).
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
    // incremental: what changed came from the display file's journal (a pass over the rows
    // that changed, not over every row)
    bool from_journal = false;
    unsigned threads = 1;
};

class Renderer {
public:
    explicit Renderer(RenderOptions options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the display file into the renderer's framebuffer (by patching the last frame's
    // picture when it can) and returns it: it holds the new picture until the next call,
    // which draws into the same framebuffer (copy the picture to keep it).
    const Framebuffer& render_frame(const DisplayFile& file, const View& view);
    // The last frame's picture (render_frame's result).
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
