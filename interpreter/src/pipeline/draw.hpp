// draw_segments: the drawing loop shared by render() and the Renderer's bands and damaged
// rectangles.
#pragma once

#include "pipeline/device_space.hpp"
#include "raster/canvas.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>

#include <cstdint>
#include <span>

namespace df::pipeline {

// Which line rasterizer draws lines and polylines: stroke_polyline with its fast paths, or
// stroke_polyline_reference (the same pixels by the general path; for differential tests).
enum class LinePath : std::uint8_t { Fast, Reference };

// Draws the segments, in the given order, into frame with every write clipped to
// pixels ∩ space.clip_pixels. The result inside that box is the same whatever the box: only
// flood and boundary fills (which stop at the clip box) depend on it.
void draw_segments(const DisplayFile& file, Color background, const DeviceSpace& space,
                   std::span<const Segment* const> order, PixelView frame,
                   const raster::DeviceBox& pixels, LinePath line_path = LinePath::Fast);

// True when the segment holds a flood or boundary fill (whose result depends on the whole
// picture, so it cannot be drawn in parts).
bool has_raster_operation(const SegmentView& segment);

} // namespace df::pipeline
