// draw_segments: the drawing loop shared by render() and the Renderer's bands and damaged
// rectangles.
#pragma once

#include "pipeline/device_space.hpp"
#include "raster/canvas.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>

#include <cstddef>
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

struct LineArt;

// draw_segments, where a segment whose art[i] (parallel to order) is not null is drawn from that
// recording of its device geometry (line_art.hpp: the same pixels) instead of being walked. The
// recording must be of the segment as it is, in this device space, and not highlighted.
void draw_segments(const DisplayFile& file, Color background, const DeviceSpace& space,
                   std::span<const Segment* const> order, std::span<const LineArt* const> art,
                   PixelView frame, const raster::DeviceBox& pixels);

// How draw_segments_banded lays a picture out.
enum class Banding : std::uint8_t {
    Auto,   // in bands unless the picture's first primitives each write few pixels
    Always, // in bands whatever the picture (differential tests)
};
struct BandedDraw {
    int band_rows = 96; // rows per band: 1920 x 96 pixels = 720 KiB, inside a 2 MB L2
    Banding banding = Banding::Auto;
    // Auto: the probe's length in primitives, and the estimated fill or outline pixels per
    // primitive below which the picture is drawn directly (see BandedSink::Work).
    std::size_t probe = 16;
    double work_threshold = 48.0;
    // A band whose list ends in opaque fills (boxes, polygons, whole filled conics) paints
    // those front to back through a coverage mask, the last first, each pixel once (and the
    // background, when nothing comes before them, only where none lies), when by their boxes
    // they would cover the band c times over in spans of s pixels on average with c * s at
    // least this: the stores saved grow with both, the mask's cost is per span (the crossing
    // measured near 600: 4 times over in spans of 150 pixels, 12 in spans of 50; see
    // docs/algorithms/fast-paths.md). 0: whenever the list ends so; infinity: never.
    double front_to_back_from = 600.0;
    // The device rows [first_row, last_row] that are cleared and drawn (the frame's other rows
    // are left as they are): one thread's band of a frame drawn on several. last_row < 0: every
    // row of the frame.
    int first_row = 0;
    int last_row = -1;
};

// A whole picture (or the rows how.first_row … how.last_row of it) on one thread: every row
// of frame (of those rows) is filled with background, then the segments are drawn as
// draw_segments(file, background, space, order, frame, pixels ∩ those rows) draws them, the
// same pixels, but in horizontal bands of how.band_rows rows, each cleared and drawn while it
// stays in the core's cache (see banded_sink.hpp).
void draw_segments_banded(const DisplayFile& file, Color background, const DeviceSpace& space,
                          std::span<const Segment* const> order, PixelView frame,
                          const raster::DeviceBox& pixels, const BandedDraw& how = {});

// True when the segment holds a flood or boundary fill (whose result depends on the whole
// picture, so it cannot be drawn in parts).
bool has_raster_operation(const SegmentView& segment);

} // namespace df::pipeline
