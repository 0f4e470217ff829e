// The interpreter: draws a display file's visible segments through the viewing pipeline
// (image transformation → clip against the window → window-to-viewport → rasterization) into a
// framebuffer, and answers pick queries and segment bounds in device space.
#pragma once

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/view.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace df {

// A device-space box of pixels, inclusive (x0 ≤ x ≤ x1, y0 ≤ y ≤ y1), origin bottom-left.
struct DeviceBounds {
    int x0 = 0;
    int y0 = 0;
    int x1 = -1;
    int y1 = -1;
    bool empty() const { return x0 > x1 || y0 > y1; }
    friend bool operator==(const DeviceBounds&, const DeviceBounds&) = default;
};

struct PickResult {
    SegmentName segment = 0;
    std::int32_t pick_id = 0;
    friend bool operator==(const PickResult&, const PickResult&) = default;
};

// Clears target to view.background (resizing it to view.width x view.height if needed, each
// clamped to [0, max_frame_dimension]) and draws every visible segment in priority order (ties
// in creation order), each from the default attribute state. Never throws (but for bad_alloc
// when the frame cannot be allocated); never writes outside target.
void render(const DisplayFile& file, const View& view, Framebuffer& target);

// The same into memory the caller owns (a window's texture, a guarded test buffer): the
// target is filled with the background and the view's frame is its top-left
// min(view.width, target.width) x min(view.height, target.height) pixels. Nothing outside
// target is ever written.
void render(const DisplayFile& file, const View& view, PixelView target);

// Renders into frame.back() and swaps, so that frame.front() shows the new picture.
void render_frame(const DisplayFile& file, const View& view, Frame& frame);

// Where playback stands inside a segment: the attribute state and the pen (with the line
// pattern's phase), so that the instructions after that point can be drawn on their own.
struct PlaybackState {
    AttributeState attributes{};
    Point pen{};
    int pattern_phase = 0;
    friend bool operator==(const PlaybackState&, const PlaybackState&) = default;
};

// Draws instructions [first, last) of segment `name` into target exactly as render() draws
// them at their place in the segment, without clearing target first: for immediate-mode front
// ends (BGI) that draw only what was added since the last frame. `state` must hold the
// playback state after instructions [0, first) (a default PlaybackState for first = 0) and is
// left holding the state after `last`. The range is clamped to the segment; the segment is
// drawn whatever its visibility, through its image transformation, without highlighting.
// Never throws (an unknown segment draws nothing); never writes outside target.
void render_range(const DisplayFile& file, const View& view, SegmentName name, std::size_t first,
                  std::size_t last, PlaybackState& state, PixelView target);

// The top-most visible, detectable segment with a primitive within `aperture` pixels of the
// device point (pixel coordinates, origin bottom-left), and that primitive's pick id.
std::optional<PickResult> pick(const DisplayFile& file, const View& view, Point device,
                               double aperture);

// The device-space pixels a segment may touch when drawn (empty when it draws nothing).
DeviceBounds segment_bounds(const DisplayFile& file, const View& view, SegmentName name);

} // namespace df
