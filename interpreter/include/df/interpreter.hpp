// The interpreter: draws a display file's visible segments through the viewing pipeline
// (image transformation → clip against the window → window-to-viewport → rasterization) into a
// framebuffer, and answers pick queries and segment bounds in device space.
#pragma once

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/view.hpp>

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

// The top-most visible, detectable segment with a primitive within `aperture` pixels of the
// device point (pixel coordinates, origin bottom-left), and that primitive's pick id.
std::optional<PickResult> pick(const DisplayFile& file, const View& view, Point device,
                               double aperture);

// The device-space pixels a segment may touch when drawn (empty when it draws nothing).
DeviceBounds segment_bounds(const DisplayFile& file, const View& view, SegmentName name);

} // namespace df
