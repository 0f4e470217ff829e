// render(): the visible segments in priority order, each walked from the default attribute
// state into the RasterSink, which hands device geometry to the rasterizers. Polygons are clipped
// by Sutherland-Hodgman before they are filled; their outlines are the original edges drawn as
// clipped lines (so the window's boundary never shows as an edge).
#include "pipeline/bounds_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/segment_walker.hpp"

#include "clip/sutherland_hodgman.hpp"
#include "raster/conic.hpp"
#include "raster/flood_fill.hpp"
#include "raster/line.hpp"
#include "raster/marker.hpp"
#include "raster/scanline_fill.hpp"
#include "raster/text.hpp"

#include <df/interpreter.hpp>

#include <algorithm>

namespace df {

namespace pipeline {
namespace {

class RasterSink {
public:
    RasterSink(raster::Canvas& canvas, const clip::ClipRect& clip_rect)
        : canvas_(canvas), clip_rect_(clip_rect) {}

    void pick_id(std::int32_t) {}

    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int& phase) {
        raster::stroke_polyline(canvas_, points, closure, stroke, phase);
    }

    void area(std::span<const Point> points, const AreaStyle& style) {
        if (style.paint) {
            clip::clip_polygon(points, clip_rect_, clipped_, scratch_);
            if (clipped_.size() >= 3) {
                raster::fill_polygon(canvas_, std::span<const Point>(clipped_.points),
                                     raster::FillRule::EvenOdd, *style.paint);
            }
        }
        if (style.outline) {
            int phase = 0;
            raster::stroke_polyline(canvas_, points, raster::PolylineClosure::Closed,
                                    *style.outline, phase);
        }
    }

    void box(Point a, Point b, const raster::Paint& paint) {
        raster::fill_rect(canvas_, a, b, paint);
    }

    void conic(const DeviceConic& c, ConicPart part, const AreaStyle& style,
               const raster::Stroke& line, Filled filled) {
        const std::optional<Color> outline = style.outline && style.outline->width == 1
                                                 ? std::optional<Color>(style.outline->color)
                                                 : std::nullopt;
        switch (part) {
        case ConicPart::Whole:
            if (filled == Filled::No) {
                if (c.circle) {
                    raster::stroke_circle(canvas_, c.cx, c.cy, c.rx, line.color, line.width);
                } else {
                    raster::stroke_ellipse(canvas_, c.cx, c.cy, c.rx, c.ry, line.color, line.width);
                }
                return;
            }
            if (style.paint) {
                if (c.circle) {
                    raster::fill_circle(canvas_, c.cx, c.cy, c.rx, *style.paint, outline);
                } else {
                    raster::fill_ellipse(canvas_, c.cx, c.cy, c.rx, c.ry, *style.paint, outline);
                }
            }
            if (style.outline && (!style.paint || !outline)) {
                if (c.circle) {
                    raster::stroke_circle(canvas_, c.cx, c.cy, c.rx, style.outline->color,
                                          style.outline->width);
                } else {
                    raster::stroke_ellipse(canvas_, c.cx, c.cy, c.rx, c.ry, style.outline->color,
                                           style.outline->width);
                }
            }
            return;
        case ConicPart::Arc:
            if (c.circle) {
                raster::stroke_arc(canvas_, c.cx, c.cy, c.rx, c.start, c.end, line.color,
                                   line.width);
            } else {
                raster::stroke_elliptical_arc(canvas_, c.cx, c.cy, c.rx, c.ry, c.start, c.end,
                                              line.color, line.width);
            }
            return;
        case ConicPart::Sector:
            if (style.paint) {
                if (c.circle) {
                    raster::fill_pie_slice(canvas_, c.cx, c.cy, c.rx, c.start, c.end, *style.paint,
                                           outline);
                } else {
                    raster::fill_sector(canvas_, c.cx, c.cy, c.rx, c.ry, c.start, c.end,
                                        *style.paint, outline);
                }
            }
            if (style.outline && (!style.paint || !outline)) {
                // A hollow (or wide-outlined) sector: the arc and the two radii.
                const raster::Stroke& s = *style.outline;
                const raster::ArcCoords ends =
                    c.circle ? raster::stroke_arc(canvas_, c.cx, c.cy, c.rx, c.start, c.end,
                                                  s.color, s.width)
                             : raster::stroke_elliptical_arc(canvas_, c.cx, c.cy, c.rx, c.ry,
                                                             c.start, c.end, s.color, s.width);
                const Point centre{c.cx + 0.5, c.cy + 0.5};
                const Point radii[3] = {{ends.xstart + 0.5, ends.ystart + 0.5},
                                        centre,
                                        {ends.xend + 0.5, ends.yend + 0.5}};
                raster::Stroke solid = s;
                solid.mask = 0xFFFF;
                int phase = 0;
                raster::stroke_polyline(canvas_, radii, raster::PolylineClosure::Open, solid,
                                        phase);
            }
            return;
        }
    }

    void dot(Point p, Color color) { canvas_.plot(pixel_of(p.x), pixel_of(p.y), color); }

    void marker(Point p, MarkerType type, Color color) {
        raster::draw_marker(canvas_, pixel_of(p.x), pixel_of(p.y), type, color);
    }

    void text(Point anchor, std::string_view chars, int scale, TextDirection direction,
              Color color) {
        raster::draw_text(canvas_, pixel_of(anchor.x), pixel_of(anchor.y), chars, scale, direction,
                          color);
    }

    void flood(Point seed, const raster::Paint& paint) {
        raster::flood_fill(canvas_, seed, paint, raster::Connectivity::Four);
    }

    void boundary(Point seed, Color border, const raster::Paint& paint) {
        raster::boundary_fill(canvas_, seed, border, paint, raster::Connectivity::Four);
    }

private:
    raster::Canvas& canvas_;
    clip::ClipRect clip_rect_;
    clip::ClippedPolygon clipped_;
    clip::ClippedPolygon scratch_;
};

// A highlighted segment is drawn as it is, then framed: a dashed light-magenta rectangle two
// pixels outside its device bounds.
void draw_highlight(raster::Canvas& canvas, const DeviceBounds& bounds) {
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
    raster::stroke_polyline(canvas, frame, raster::PolylineClosure::Closed, stroke, phase);
}

} // namespace

void draw_segments(const DisplayFile& file, Color background, const DeviceSpace& space,
                   std::span<const Segment* const> order, PixelView frame,
                   const raster::DeviceBox& pixels) {
    raster::Canvas canvas(frame, intersect(pixels, space.clip_pixels));
    if (canvas.clip().empty()) {
        return;
    }
    // Polygons are clipped to the whole clip region whatever part is drawn, so that any
    // partition of the frame (bands, damaged rectangles) gives the same pixels.
    RasterSink sink(canvas, space.clip_rect);
    for (const Segment* row : order) {
        const Transform2D to_device = space.window_to_device * row->attributes.transform;
        const SegmentView segment = file.view(*row);
        SegmentWalker walker(segment, to_device, background, space.clip_rect, sink);
        walker.walk();
        if (row->attributes.highlighting == Highlighting::On) {
            draw_highlight(canvas, bounds_of(segment, to_device, space, background));
        }
    }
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
    // Fill the whole target with the background, then draw into the part the view covers.
    for (int r = 0; r < target.height; ++r) {
        std::fill_n(target.row(r), target.width, view.background.argb);
    }
    View fitted = view;
    fitted.width = std::min(std::max(0, view.width), target.width);
    fitted.height = std::min(std::max(0, view.height), target.height);
    const auto space = pipeline::device_space(fitted);
    if (!space || fitted.width == 0 || fitted.height == 0) {
        return;
    }
    // Device row 0 is the bottom row of the view's frame, the top-left part of target.
    const PixelView frame{target.pixels, fitted.width, fitted.height, target.stride};
    const auto order = pipeline::drawing_order(file);
    pipeline::draw_segments(file, view.background, *space, order, frame, space->clip_pixels);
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
    pipeline::RasterSink sink(canvas, clip_rect);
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
