// RasterSink: the Sink of a segment walk that hands device geometry to the rasterizers through
// one Canvas (its clip box is the only thing that differs between a whole frame, a band and a
// damaged rectangle). Polygons are clipped by Sutherland-Hodgman to the whole clip region
// before they are filled; their outlines are the original edges drawn as clipped lines.
#pragma once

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

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace df::pipeline {

class RasterSink {
public:
    RasterSink(raster::Canvas& canvas, const clip::ClipRect& clip_rect, LinePath line_path)
        : canvas_(canvas), lines_(canvas), clip_rect_(clip_rect), line_path_(line_path) {}

    void pick_id(std::int32_t) {}

    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int& phase) {
        if (line_path_ == LinePath::Reference) {
            raster::stroke_polyline_reference(canvas_, points, closure, stroke, phase);
            return;
        }
        // The line instruction's case, where the per-line set-up is what counts.
        if (points.size() == 2 && closure == raster::PolylineClosure::Open &&
            raster::thin_opaque_solid(stroke)) {
            lines_.line(points[0], points[1], stroke.color.argb, stroke.algorithm, phase);
            return;
        }
        raster::stroke_polyline(canvas_, points, closure, stroke, phase);
    }

    void shape(std::span<const Point> points, raster::PolylineClosure closure,
               const raster::Stroke& stroke) {
        if (line_path_ == LinePath::Reference) {
            int phase = 0;
            raster::stroke_polyline_reference(canvas_, points, closure, stroke, phase);
            return;
        }
        raster::stroke_shape(canvas_, points, closure, stroke);
    }

    void area(std::span<const Point> points, const AreaStyle& style) {
        if (area_misses(points, style)) {
            return;
        }
        if (style.paint) {
            const std::span<const Point> clipped = clip_area(points);
            if (clipped.size() >= 3) {
                fill_clipped(clipped, *style.paint);
            }
        }
        if (style.outline) {
            int phase = 0;
            raster::stroke_polyline(canvas_, points, raster::PolylineClosure::Closed,
                                    *style.outline, phase);
        }
    }

    // area() in its steps, for a caller that records them (BandedSink).
    // Whether the area's box (with its outline) misses the canvas's clip box, as most do in a
    // band of the frame: then it draws nothing there.
    bool area_misses(std::span<const Point> points, const AreaStyle& style) const {
        const double pad = style.outline ? style.outline->width + 2.0 : 2.0;
        return misses_clip(points, pad);
    }
    // The polygon clipped to the whole clip region (valid until the next call).
    std::span<const Point> clip_area(std::span<const Point> points) {
        clip::clip_polygon(points, clip_rect_, clipped_, scratch_);
        return clipped_.points;
    }
    // Fills a polygon clip_area() returned.
    void fill_clipped(std::span<const Point> clipped, const raster::Paint& paint) {
        raster::fill_polygon(canvas_, clipped, raster::FillRule::EvenOdd, paint);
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
    // Whether the box of the points, widened by pad, lies wholly beyond one side of the clip
    // box (false for a point that is not finite: the rasterizers decide those).
    bool misses_clip(std::span<const Point> points, double pad) const {
        const raster::DeviceBox& clip = canvas_.clip();
        double x0 = points.empty() ? 0.0 : points[0].x;
        double x1 = x0;
        double y0 = points.empty() ? 0.0 : points[0].y;
        double y1 = y0;
        for (const Point& p : points) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                return false;
            }
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
        }
        return x1 + pad < clip.x0 || x0 - pad > clip.x1 + 1.0 || y1 + pad < clip.y0 ||
               y0 - pad > clip.y1 + 1.0;
    }

    raster::Canvas& canvas_;
    raster::OpaqueLines lines_;
    clip::ClipRect clip_rect_;
    LinePath line_path_;
    clip::ClippedPolygon clipped_;
    clip::ClippedPolygon scratch_;
};

} // namespace df::pipeline
