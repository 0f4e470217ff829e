// render(): the visible segments in priority order, each walked from the default attribute
// state into a sink that hands device geometry to the rasterizers: draw_segments into the
// RasterSink (raster_sink.hpp) on one clip box, draw_segments_banded into the BandedSink
// (banded_sink.hpp), which replays it band by band. render() and render_frame() use the latter.
#include "pipeline/banded_sink.hpp"
#include "pipeline/bounds_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/line_art.hpp"
#include "pipeline/raster_sink.hpp"
#include "pipeline/segment_walker.hpp"

#include <df/interpreter.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace df {

namespace pipeline {
namespace {

// A highlighted segment is drawn as it is, then framed: a dashed light-magenta rectangle two
// pixels outside its device bounds.
template <class Sink>
void draw_highlight(Sink& sink, const DeviceBounds& bounds) {
    if (bounds.empty()) {
        return;
    }
    const double x0 = bounds.x0 - 2 + 0.5;
    const double y0 = bounds.y0 - 2 + 0.5;
    const double x1 = bounds.x1 + 2 + 0.5;
    const double y1 = bounds.y1 + 2 + 0.5;
    const Point frame[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    const raster::Stroke stroke{colors::light_magenta, 0xF0F0, 1, LineAlgorithm::Bresenham};
    int phase = 0;
    sink.polyline(frame, raster::PolylineClosure::Closed, stroke, phase);
}

// draw_segments: each segment walked into one RasterSink, or drawn from its recording.
void draw_segments_from(const DisplayFile& file, Color background, const DeviceSpace& space,
                        std::span<const Segment* const> order, std::span<const LineArt* const> art,
                        PixelView frame, const raster::DeviceBox& pixels, LinePath line_path) {
    raster::Canvas canvas(frame, intersect(pixels, space.clip_pixels));
    if (canvas.clip().empty()) {
        return;
    }
    // Polygons are clipped to the whole clip region whatever part is drawn, so that any
    // partition of the frame (bands, damaged rectangles) gives the same pixels.
    RasterSink sink(canvas, space.clip_rect, line_path);
    WalkBuffers buffers;
    for (std::size_t i = 0; i < order.size(); ++i) {
        const Segment* row = order[i];
        if (i < art.size() && art[i] != nullptr) {
            draw_line_art(*art[i], canvas);
            continue;
        }
        const Transform2D to_device = space.window_to_device * row->attributes.transform;
        const SegmentView segment = file.view(*row);
        SegmentWalker walker(segment, to_device, background, space.clip_rect, sink, buffers);
        walker.walk();
        if (row->attributes.highlighting == Highlighting::On) {
            draw_highlight(sink, bounds_of(segment, to_device, space, background));
        }
    }
}

} // namespace

void draw_segments(const DisplayFile& file, Color background, const DeviceSpace& space,
                   std::span<const Segment* const> order, PixelView frame,
                   const raster::DeviceBox& pixels, LinePath line_path) {
    draw_segments_from(file, background, space, order, {}, frame, pixels, line_path);
}

void draw_segments(const DisplayFile& file, Color background, const DeviceSpace& space,
                   std::span<const Segment* const> order, std::span<const LineArt* const> art,
                   PixelView frame, const raster::DeviceBox& pixels) {
    draw_segments_from(file, background, space, order, art, frame, pixels, LinePath::Fast);
}

void draw_segments_banded(const DisplayFile& file, Color background, const DeviceSpace& space,
                          std::span<const Segment* const> order, PixelView frame,
                          const raster::DeviceBox& pixels, const BandedDraw& how) {
    if (frame.width <= 0 || frame.height <= 0) {
        return;
    }
    const int first_row = std::max(0, how.first_row);
    const int last_row =
        how.last_row < 0 ? frame.height - 1 : std::min(how.last_row, frame.height - 1);
    if (first_row > last_row) {
        return;
    }
    const raster::DeviceBox clip =
        intersect(intersect(pixels, space.clip_pixels),
                  raster::DeviceBox{0, first_row, frame.width - 1, last_row});
    BandedSink sink(frame, clip, space.clip_rect, background, how);
    if (!clip.empty()) {
        // Once the probe has sent the picture to the direct path, the walk goes straight into the
        // RasterSink (resumed from the recording walker's state within a segment), so that a
        // picture of short lines costs what draw_segments costs.
        constexpr std::size_t chunk = 32; // instructions between looks at the probe's decision
        WalkBuffers buffers;
        RasterSink& direct = sink.direct_sink();
        for (const Segment* row : order) {
            const Transform2D to_device = space.window_to_device * row->attributes.transform;
            const SegmentView segment = file.view(*row);
            const std::size_t size = segment.instructions.size();
            std::size_t done = 0;
            std::optional<PlaybackState> state;
            if (!sink.drawing_directly()) {
                SegmentWalker walker(segment, to_device, background, space.clip_rect, sink,
                                     buffers);
                // After the probe, the rest at once (W2: the chunks' loop exits were 0.17
                // mispredicted branches a line).
                while (done < size && !sink.drawing_directly()) {
                    const std::size_t to = sink.probing() ? std::min(size, done + chunk) : size;
                    walker.walk(done, to);
                    done = to;
                }
                state = walker.playback();
            }
            if (done < size) {
                SegmentWalker walker(segment, to_device, background, space.clip_rect, direct,
                                     buffers);
                if (state) {
                    walker.resume(*state);
                }
                walker.walk(done, size);
            }
            if (row->attributes.highlighting == Highlighting::On) {
                draw_highlight(sink, bounds_of(segment, to_device, space, background));
            }
        }
    }
    sink.finish();
}

} // namespace pipeline

void render(const DisplayFile& file, const View& requested, Framebuffer& target) {
    const View view = pipeline::within_frame_limit(requested);
    if (target.width() != view.width || target.height() != view.height) {
        target.resize(view.width, view.height, view.background);
    }
    render(file, view, target.view());
}

void render(const DisplayFile& file, const View& view, PixelView target) {
    View fitted = view;
    fitted.width = std::min(std::max(0, view.width), target.width);
    fitted.height = std::min(std::max(0, view.height), target.height);
    const auto space = pipeline::device_space(fitted);
    if (!space || fitted.width == 0 || fitted.height == 0) {
        for (int r = 0; r < target.height; ++r) {
            std::fill_n(target.row(r), target.width, view.background.argb);
        }
        return;
    }
    // The target's pixels beside and below the view's frame get the background here; the
    // frame's rows get it band by band, as they are drawn.
    for (int r = 0; r < target.height; ++r) {
        const int from = r < fitted.height ? fitted.width : 0;
        std::fill_n(target.row(r) + from, target.width - from, view.background.argb);
    }
    // Device row 0 is the bottom row of the view's frame, the top-left part of target.
    const PixelView frame{target.pixels, fitted.width, fitted.height, target.stride};
    const auto order = pipeline::drawing_order(file);
    pipeline::draw_segments_banded(file, view.background, *space, order, frame, space->clip_pixels);
}

void render_range(const DisplayFile& file, const View& view, SegmentName name, std::size_t first,
                  std::size_t last, PlaybackState& state, PixelView target) {
    const auto row = file.segment(name);
    if (!row || first >= last || first >= row->size) {
        return;
    }
    View fitted = view;
    fitted.width = std::min(std::max(0, view.width), target.width);
    fitted.height = std::min(std::max(0, view.height), target.height);
    // With nothing drawable (a degenerate window, an empty frame) the range is still walked,
    // into an empty clip box, so that the state after it is right.
    const auto space = pipeline::device_space(fitted);
    const PixelView frame{target.pixels, fitted.width, fitted.height, target.stride};
    const raster::DeviceBox nothing{0, 0, -1, -1};
    raster::Canvas canvas(frame, space && fitted.width > 0 && fitted.height > 0 ? space->clip_pixels
                                                                                : nothing);
    const clip::ClipRect clip_rect = space ? space->clip_rect : clip::ClipRect{0, 0, 0, 0};
    pipeline::RasterSink sink(canvas, clip_rect, pipeline::LinePath::Fast);
    const SegmentView segment = file.view(*row);
    const Transform2D to_device =
        (space ? space->window_to_device : Transform2D{}) * row->attributes.transform;
    pipeline::SegmentWalker walker(segment, to_device, view.background, clip_rect, sink);
    walker.resume(state);
    walker.walk(first, last);
    state = walker.playback();
}

void render_frame(const DisplayFile& file, const View& view, Frame& frame) {
    render(file, view, frame.back());
    frame.swap();
}

} // namespace df
