// Conservative device bounds without a walk: a segment's contents summarised once (per
// contents revision) as a world-space box and a device-space pad, then bounded under any
// transform by the box's four corners. For culling (bands), where a box larger than the exact
// one costs a wasted walk but never a wrong pixel.
#pragma once

#include "pipeline/device_space.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>
#include <df/transform.hpp>

#include <optional>

namespace df::pipeline {

// What the contents of a segment may touch, independent of its transform.
struct ContentBox {
    // The world box of every point the walk maps to device space (pens, vertices, conic
    // boxes, curve hulls, text anchors); empty (x0 > x1) when nothing is drawn.
    double x0 = 1.0;
    double y0 = 1.0;
    double x1 = 0.0;
    double y1 = 0.0;
    // Device pixels a primitive may reach beyond its points' pixels (stroke widths, markers,
    // text cells), at most.
    long long pad = 0;
    bool raster_operation = false; // a flood or boundary fill: the whole clip box
    bool empty() const { return x0 > x1 || y0 > y1; }
};

ContentBox content_box(const SegmentView& segment);

// A box of device pixels that holds segment_bounds(…) of a segment with these contents drawn
// through to_device (without highlighting), clipped to space.clip_pixels; nothing when it
// cannot be told without a walk (coordinates too large for the rounding argument).
std::optional<DeviceBounds> conservative_bounds(const ContentBox& contents,
                                                const Transform2D& to_device,
                                                const DeviceSpace& space);

} // namespace df::pipeline
