// The device-space set-up shared by rendering, bounds and picking: the window-to-viewport map,
// the clip box in pixels and in device coordinates, and the segments in drawing order.
#pragma once

#include "clip/rect.hpp"
#include "raster/canvas.hpp"

#include <df/display_file.hpp>
#include <df/transform.hpp>
#include <df/view.hpp>

#include <optional>
#include <vector>

namespace df::pipeline {

struct DeviceSpace {
    Transform2D window_to_device;  // VT = T · S · T1
    raster::DeviceBox clip_pixels; // pixels that may be written
    clip::ClipRect clip_rect;      // the same region in device coordinates, for polygon clipping
};

// None when the window is degenerate (nothing can be drawn).
std::optional<DeviceSpace> device_space(const View& view);

// The visible segments in drawing order: priority, then store (= creation) order.
std::vector<const Segment*> drawing_order(const DisplayFile& file);

// Rows given in store order put in drawing order (a stable sort by priority, skipped when they
// are in it already).
void put_in_drawing_order(std::vector<const Segment*>& rows);

// The view with its frame size clamped to [0, max_frame_dimension]: what every path that
// allocates the frame itself draws, so that no view can ask for more than 1 GiB of pixels.
View within_frame_limit(View view);

// floor(v) as an int, saturated far outside any frame (so NaN and 1e300 are safe).
int pixel_of(double v);

} // namespace df::pipeline
