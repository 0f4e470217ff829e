// LineArt: one segment's device geometry kept between frames when everything it draws is an
// opaque solid 1-pixel stroke (lines, polylines, rectangles, flattened curves and conics). The
// device points are kept as their pixels with the set-up of each line's walk
// (raster::PreparedVertex), in runs of at most line_art_run segments, each with the box of its
// pixels, so that drawing the segment into a small clip box (a damaged rectangle of an
// incremental frame) skips the runs that miss the box, where a walk would transform and
// classify every point again, and a line inside the box goes straight to the pixel loop. The
// pixels are the walk's: each run is drawn as stroke_shape draws it (every segment of an
// opaque solid 1-pixel stroke whole; a vertex shared by two runs is written twice in one
// colour), clipped to exactly the walk's pixels inside the box.
#pragma once

#include "pipeline/device_space.hpp"
#include "pipeline/segment_walker.hpp"
#include "raster/canvas.hpp"
#include "raster/line.hpp"

#include <df/display_file.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace df::pipeline {

// Segments per run: a damaged rectangle of ~100 pixels meets one or two runs of a star's
// ~27-pixel segments, and the box test of a run costs about what the code of one vertex does.
inline constexpr std::size_t line_art_run = 8;

// A segment with more points than this is not kept (the walk of one that large costs less than
// its memory would).
inline constexpr std::size_t max_line_art_points = std::size_t{1} << 16;

struct LineArt {
    struct Run {
        std::uint32_t first = 0; // into points
        std::uint32_t count = 0; // vertices: count - 1 segments (1: a single pixel)
        std::uint32_t argb = 0;  // opaque
        LineAlgorithm algorithm = LineAlgorithm::Bresenham;
        raster::DeviceBox box; // the pixels any of its segments can write
    };
    // Each device point's pixel and the walk to the next point of its run, 16 bytes as the
    // point itself (the Renderer's budget counts them as points).
    std::vector<raster::PreparedVertex> points;
    std::vector<Run> runs;

    void clear() {
        points.clear();
        runs.clear();
    }
};

// Walks the segment (as draw_segments would, from the default state, through to_device) into
// `art`; a segment of colours and polylines only is mapped point by point without the walk (the
// same doubles). False, with `art` cleared, when the segment draws anything else than opaque
// solid 1-pixel strokes with device points within ±2^30 (raster::prepared_coordinate_limit),
// or holds more than max_line_art_points points.
bool record_line_art(const SegmentView& segment, const Transform2D& to_device, Color background,
                     const clip::ClipRect& visible, LineArt& art);

// Draws the recorded segment into the canvas: the pixels of the walk inside its clip box.
void draw_line_art(const LineArt& art, raster::Canvas& canvas);

// Asks the cache for the art's runs and points, a while before draw_line_art draws it: the art
// of a segment met by a damaged rectangle was mostly last read frames ago.
void prefetch_line_art(const LineArt& art);

// The segment's bounds as bounds_of(segment, ...) (bounds_sink.hpp) gives them for the segment
// the art was recorded from: its strokes' end pixels padded by one, within space.clip_pixels.
DeviceBounds bounds_of(const LineArt& art, const DeviceSpace& space);

} // namespace df::pipeline
