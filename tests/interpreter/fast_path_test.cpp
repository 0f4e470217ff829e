// Differential tests of the fast paths: each draws exactly the pixels (and leaves exactly the
// pattern phase) of the plain reference path on random inputs from fixed seeds.
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "raster/canvas.hpp"
#include "raster/conic.hpp"
#include "raster/line.hpp"
#include "raster/scanline_fill.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/transform.hpp>
#include <df/view.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::LineAlgorithm;
using df::Point;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::PolylineClosure;
using df::raster::Stroke;

namespace {

using SplitMix64 = df_test::SplitMix64;

constexpr int canvas_width = 64;
constexpr int canvas_height = 48;

// Mostly points near the canvas (some exactly on pixel corners), now and then one far away,
// beyond the exact range, infinite or NaN.
Point random_point(SplitMix64& random) {
    const int kind = random.range(0, 99);
    if (kind < 70) {
        return {random.uniform(-8, canvas_width + 8), random.uniform(-8, canvas_height + 8)};
    }
    if (kind < 85) {
        return {static_cast<double>(random.range(-2, canvas_width + 2)),
                static_cast<double>(random.range(-2, canvas_height + 2))};
    }
    if (kind < 92) {
        return {random.uniform(-1e6, 1e6), random.uniform(-1e6, 1e6)};
    }
    if (kind < 95) {
        return {random.uniform(-1e13, 1e13), random.uniform(-1e13, 1e13)};
    }
    if (kind < 97) {
        return {std::numeric_limits<double>::infinity(), 3.0};
    }
    return {std::numeric_limits<double>::quiet_NaN(), 3.0};
}

// As random_point, finite (a display file holds only finite coordinates).
Point random_finite_point(SplitMix64& random) {
    const Point p = random_point(random);
    return std::isfinite(p.x) && std::isfinite(p.y) ? p : Point{1e15, -3.0};
}

Color random_color(SplitMix64& random) {
    const auto rgb = static_cast<std::uint32_t>(random.next() & 0xFFFFFFu);
    // One in eight translucent, so the dispatch to the reference path is exercised too.
    const std::uint32_t alpha = random.range(0, 7) == 0 ? 0x80u : 0xFFu;
    return Color{(alpha << 24) | rgb};
}

DeviceBox random_clip(SplitMix64& random) {
    switch (random.range(0, 3)) {
    case 0:
        return {0, 0, canvas_width - 1, canvas_height - 1};
    case 1:
        return {};
    default: {
        const int x0 = random.range(-4, canvas_width);
        const int y0 = random.range(-4, canvas_height);
        return {x0, y0, random.range(x0 - 1, canvas_width + 4),
                random.range(y0 - 1, canvas_height + 4)};
    }
    }
}

// A background with a different value in every pixel, so that a pixel written twice by a
// translucent stroke, or once in the wrong place, shows.
Framebuffer background() {
    Framebuffer fb(canvas_width, canvas_height);
    SplitMix64 random{99};
    for (int r = 0; r < canvas_height; ++r) {
        for (int x = 0; x < canvas_width; ++x) {
            fb.view().at(x, r) = 0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF);
        }
    }
    return fb;
}

} // namespace

TEST_CASE("stroke_polyline's fast paths draw the reference path's pixels and leave its phase") {
    const std::uint64_t seed = 20240601;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const auto count = static_cast<std::size_t>(random.range(0, 3) == 0 ? random.range(1, 3)
                                                                            : random.range(2, 40));
        std::vector<Point> points(count);
        for (Point& p : points) {
            p = random_point(random);
        }
        if (count > 2 && random.range(0, 3) == 0) {
            points.back() = points.front(); // closed by repeating the first point, as W6 is
        }
        const auto closure = random.range(0, 1) ? PolylineClosure::Closed : PolylineClosure::Open;
        Stroke stroke;
        stroke.color = random_color(random);
        // Mostly the solid 1-pixel strokes the fast paths take; some that must not take them.
        stroke.mask = random.range(0, 7) == 0 ? std::uint16_t{0xF0F0} : std::uint16_t{0xFFFF};
        stroke.width = random.range(0, 7) == 0 ? 2 : random.range(0, 1);
        stroke.algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        const DeviceBox clip = random_clip(random);
        const int phase = random.range(-20, 20);

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        int fast_phase = phase;
        df::raster::stroke_polyline(fast_canvas, points, closure, stroke, fast_phase);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        int reference_phase = phase;
        df::raster::stroke_polyline_reference(reference_canvas, points, closure, stroke,
                                              reference_phase);

        CAPTURE(seed, i, count, closure == PolylineClosure::Closed, stroke.color.argb, stroke.mask,
                stroke.width, phase, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(fast == reference);
        REQUIRE(fast_phase == reference_phase);
    }
}

TEST_CASE("stroke_shape draws the reference path's pixels from phase 0") {
    const std::uint64_t seed = 20240602;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const auto count = static_cast<std::size_t>(random.range(1, 40));
        std::vector<Point> points(count);
        for (Point& p : points) {
            p = random_point(random);
        }
        if (count > 2 && random.range(0, 3) == 0) {
            points.back() = points.front();
        }
        const auto closure = random.range(0, 1) ? PolylineClosure::Closed : PolylineClosure::Open;
        Stroke stroke;
        stroke.color = random_color(random);
        stroke.mask = random.range(0, 7) == 0 ? std::uint16_t{0xF0F0} : std::uint16_t{0xFFFF};
        stroke.width = random.range(0, 7) == 0 ? 2 : 1;
        stroke.algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        const DeviceBox clip = random_clip(random);

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::stroke_shape(fast_canvas, points, closure, stroke);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        int phase = 0;
        df::raster::stroke_polyline_reference(reference_canvas, points, closure, stroke, phase);

        CAPTURE(seed, i, count, closure == PolylineClosure::Closed, stroke.color.argb, stroke.mask,
                stroke.width, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(fast == reference);
    }
}

namespace {

// Whether opaque_walk_memory from pixel (x0, y0) of a width x height buffer (device y up) over
// (dx, dy) writes the pixels of the line walker, each set to `value` (the walk writes exactly
// one pixel per major step, so finding every walker pixel set means the walk is exact).
bool walks_like_the_walker(std::vector<std::uint32_t>& buffer, int width, int height, int x0,
                           int y0, int dx, int dy, LineAlgorithm algorithm, std::uint32_t value) {
    std::uint32_t* const start =
        buffer.data() + static_cast<std::ptrdiff_t>(height - 1 - y0) * width + x0;
    df::raster::opaque_walk_memory(start, width, dx, dy, algorithm, value);
    bool same = true;
    const auto check = [&](int x, int y) {
        same = same &&
               buffer[static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)] == value;
    };
    if (algorithm == LineAlgorithm::Bresenham) {
        df::raster::bresenham_line(x0, y0, x0 + dx, y0 + dy, check);
    } else {
        df::raster::dda_line(x0, y0, x0 + dx, y0 + dy, check);
    }
    return same;
}

} // namespace

TEST_CASE("The fixed-point walk of opaque lines is the Bresenham and DDA walk, short and long") {
    std::uint32_t value = 1;
    {
        // Every line of up to 40 steps in every direction.
        constexpr int size = 81;
        std::vector<std::uint32_t> buffer(size * size, 0);
        for (const auto algorithm : {LineAlgorithm::Bresenham, LineAlgorithm::Dda}) {
            for (int dy = -40; dy <= 40; ++dy) {
                for (int dx = -40; dx <= 40; ++dx) {
                    CAPTURE(dx, dy, algorithm == LineAlgorithm::Dda);
                    REQUIRE(walks_like_the_walker(buffer, size, size, 40, 40, dx, dy, algorithm,
                                                  ++value));
                }
            }
        }
    }
    // Long lines, up to the largest frame: as many pixels as fit in 8 M.
    const std::uint64_t seed = 16384;
    SplitMix64 random{seed};
    std::vector<std::uint32_t> buffer;
    for (int i = 0; i < 60; ++i) {
        const int steps = random.range(1000, df::max_frame_dimension - 1);
        const int rise = random.range(0, std::min(steps, 8'000'000 / (steps + 1) - 1));
        const bool x_major = random.range(0, 1) == 1;
        const int dx = (x_major ? steps : rise) * (random.range(0, 1) ? 1 : -1);
        const int dy = (x_major ? rise : steps) * (random.range(0, 1) ? 1 : -1);
        const int width = std::abs(dx) + 1;
        const int height = std::abs(dy) + 1;
        buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        CAPTURE(seed, i, dx, dy, algorithm == LineAlgorithm::Dda);
        REQUIRE(walks_like_the_walker(buffer, width, height, dx < 0 ? width - 1 : 0,
                                      dy < 0 ? height - 1 : 0, dx, dy, algorithm, ++value));
    }
}

namespace {

// Whether opaque_walk_memory over (dx, dy) writes exactly the walker's pixels: every one of
// them, and no other pixel of a buffer that holds the line's box with a margin of `margin`
// pixels on every side (a walk that ran one step too far, or wrote a pixel twice and missed
// one, shows here).
bool walks_exactly_like_the_walker(int dx, int dy, int margin, LineAlgorithm algorithm) {
    const int width = std::abs(dx) + 1 + 2 * margin;
    const int height = std::abs(dy) + 1 + 2 * margin;
    std::vector<std::uint32_t> buffer(
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    const int x0 = margin + (dx < 0 ? -dx : 0);
    const int y0 = margin + (dy < 0 ? -dy : 0);
    constexpr std::uint32_t value = 0xFF00FF00u;
    if (!walks_like_the_walker(buffer, width, height, x0, y0, dx, dy, algorithm, value)) {
        return false;
    }
    const auto written = std::count(buffer.begin(), buffer.end(), value);
    return written == std::max(std::abs(dx), std::abs(dy)) + 1;
}

} // namespace

TEST_CASE("The fixed-point walk writes the walker's pixels and no other, up to 64 steps") {
    for (const auto algorithm : {LineAlgorithm::Bresenham, LineAlgorithm::Dda}) {
        for (int dy = -64; dy <= 64; ++dy) {
            for (int dx = -64; dx <= 64; ++dx) {
                CAPTURE(dx, dy, algorithm == LineAlgorithm::Dda);
                REQUIRE(walks_exactly_like_the_walker(dx, dy, 2, algorithm));
            }
        }
    }
}

TEST_CASE("The fixed-point walk writes the walker's pixels and no other, long lines") {
    // Random lines up to the largest frame, and the lines on both sides of 2^14 steps, where
    // the 44-bit walk hands over to the 64-bit one, in the eight octants.
    const std::uint64_t seed = 20261213;
    SplitMix64 random{seed};
    for (int i = 0; i < 40; ++i) {
        const int steps = random.range(256, df::max_frame_dimension - 1);
        const int rise = random.range(0, std::min(steps, 2'000'000 / (steps + 1)));
        const int major = random.range(0, 1) ? steps : -steps;
        const int minor = random.range(0, 1) ? rise : -rise;
        const bool x_major = random.range(0, 1) == 1;
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        CAPTURE(seed, i, steps, rise, major, minor, x_major, algorithm == LineAlgorithm::Dda);
        REQUIRE(walks_exactly_like_the_walker(x_major ? major : minor, x_major ? minor : major, 1,
                                              algorithm));
    }
    for (int steps = (1 << 14) - 1; steps <= (1 << 14) + 1; ++steps) {
        for (int octant = 0; octant < 8; ++octant) {
            const int rise = random.range(0, 40);
            const int major = octant & 1 ? -steps : steps;
            const int minor = octant & 2 ? -rise : rise;
            const auto algorithm = octant & 4 ? LineAlgorithm::Dda : LineAlgorithm::Bresenham;
            CAPTURE(seed, steps, rise, octant);
            REQUIRE(walks_exactly_like_the_walker(major, minor, 1, algorithm));
            REQUIRE(walks_exactly_like_the_walker(minor, major, 1, algorithm));
        }
    }
}

TEST_CASE("The tables of step reciprocals hold the divisions they replace") {
    for (std::uint64_t steps = 1; steps < df::raster::step_reciprocal_table_size; ++steps) {
        CAPTURE(steps);
        // The 44-bit ones of walks inside a frame: ceil(2^44 / steps) and floor(2^43 / steps).
        const std::uint64_t unit = df::raster::short_step_reciprocals[steps].unit;
        REQUIRE(unit * steps >= (std::uint64_t{1} << 44));
        REQUIRE((unit - 1) * steps < (std::uint64_t{1} << 44));
        REQUIRE(df::raster::short_step_reciprocals[steps].half_over_steps ==
                (std::uint64_t{1} << 43) / steps);
        REQUIRE(df::raster::short_step_reciprocals[steps].unit ==
                df::raster::fine_step_reciprocal(steps).unit);
    }
}

TEST_CASE("The fixed-point walk is exact on both sides of the end of the reciprocal table") {
    // Every rise of every line of 250 … 262 steps, in the four quadrants and both axes.
    constexpr int size = 2 * 262 + 1;
    std::vector<std::uint32_t> buffer(size * size, 0);
    std::uint32_t value = 1;
    for (const auto algorithm : {LineAlgorithm::Bresenham, LineAlgorithm::Dda}) {
        for (int steps = 250; steps <= 262; ++steps) {
            for (int rise = 0; rise <= steps; ++rise) {
                for (int quadrant = 0; quadrant < 8; ++quadrant) {
                    const int major = quadrant & 1 ? -steps : steps;
                    const int minor = quadrant & 2 ? -rise : rise;
                    const int dx = quadrant & 4 ? minor : major;
                    const int dy = quadrant & 4 ? major : minor;
                    CAPTURE(dx, dy, algorithm == LineAlgorithm::Dda);
                    REQUIRE(walks_like_the_walker(buffer, size, size, 262, 262, dx, dy, algorithm,
                                                  ++value));
                }
            }
        }
    }
}

TEST_CASE("OpaqueLines draws the reference path's pixels and leaves its phase") {
    const std::uint64_t seed = 17;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const DeviceBox clip = random_clip(random);
        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::OpaqueLines lines(fast_canvas);
        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        // A few lines on one OpaqueLines, as a segment draws them.
        for (int k = 0; k < 4; ++k) {
            const Point ends[2] = {random_point(random), random_point(random)};
            const Color color{0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF)};
            const auto algorithm =
                random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
            const int phase = random.range(-20, 20);
            int fast_phase = phase;
            lines.line(ends[0], ends[1], color.argb, algorithm, fast_phase);
            int reference_phase = phase;
            df::raster::stroke_polyline_reference(reference_canvas, ends, PolylineClosure::Open,
                                                  Stroke{color, 0xFFFF, 1, algorithm},
                                                  reference_phase);
            CAPTURE(seed, i, k, ends[0].x, ends[0].y, ends[1].x, ends[1].y, phase, clip.x0, clip.y0,
                    clip.x1, clip.y1);
            REQUIRE(fast == reference);
            REQUIRE(fast_phase == reference_phase);
        }
    }
}

namespace {

// A display file of random segments: lines from the pen, polylines, rectangles and outlined
// polygons, with the line style, width, algorithm and colour changing between them, each segment
// under a random transform.
df::DisplayFile random_scene(SplitMix64& random) {
    df::DisplayFile file;
    const int segments = random.range(1, 6);
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(static_cast<df::SegmentName>(s));
        const int count = random.range(1, 12);
        for (int k = 0; k < count; ++k) {
            switch (random.range(0, 9)) {
            case 0:
                file.set_line_style(random.range(0, 3) ? df::LineStyle::Solid
                                                       : df::LineStyle::Dashed);
                break;
            case 1:
                file.set_line_width(random.range(0, 4) ? 1u : 3u);
                break;
            case 2:
                file.set_line_algorithm(random.range(0, 1) ? LineAlgorithm::Bresenham
                                                           : LineAlgorithm::Dda);
                break;
            case 3:
                file.set_color(random_color(random));
                break;
            case 4:
                file.move(random_finite_point(random));
                break;
            case 5:
            case 6:
                file.line(random_finite_point(random));
                break;
            case 7: {
                std::vector<Point> points(static_cast<std::size_t>(random.range(2, 30)));
                for (Point& p : points) {
                    p = random_finite_point(random);
                }
                if (random.range(0, 1)) {
                    points.back() = points.front();
                }
                if (points.size() < 3 || random.range(0, 1)) {
                    file.polyline(points);
                } else {
                    file.set_fill(df::FillStyle::Empty, df::colors::red);
                    file.polygon(points);
                }
                break;
            }
            default:
                file.rect(random_finite_point(random), random_finite_point(random));
                break;
            }
        }
        file.close_segment();
        const auto t =
            df::Transform2D::translate(random.uniform(-20, 20), random.uniform(-20, 20)) *
            df::Transform2D::rotate(random.range(0, 1) ? random.uniform(0, 360) : 0.0) *
            df::Transform2D::scale(random.uniform(0.5, 2), random.uniform(0.5, 2));
        file.set_transform(static_cast<df::SegmentName>(s), t);
    }
    return file;
}

} // namespace

TEST_CASE("The pipeline draws the same pixels with the line fast paths as with the reference") {
    const std::uint64_t seed = 6;
    SplitMix64 random{seed};
    for (int i = 0; i < 1500; ++i) {
        const df::DisplayFile file = random_scene(random);
        df::View view;
        view.width = canvas_width;
        view.height = canvas_height;
        const auto space = df::pipeline::device_space(view);
        REQUIRE(space);
        const auto order = df::pipeline::drawing_order(file);
        const DeviceBox pixels = random_clip(random);
        const Framebuffer start = background();
        Framebuffer fast = start;
        df::pipeline::draw_segments(file, view.background, *space, order, fast.view(), pixels,
                                    df::pipeline::LinePath::Fast);
        Framebuffer reference = start;
        df::pipeline::draw_segments(file, view.background, *space, order, reference.view(), pixels,
                                    df::pipeline::LinePath::Reference);
        CAPTURE(seed, i, pixels.x0, pixels.y0, pixels.x1, pixels.y1);
        REQUIRE(fast == reference);
    }
}

TEST_CASE("Circle outlines draw the plain octant walk's pixels, inside or across the clip box") {
    const std::uint64_t seed = 52;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const int cx = random.range(-30, canvas_width + 30);
        const int cy = random.range(-30, canvas_height + 30);
        const int radius = random.range(-1, 40);
        const Color color = random_color(random);
        const DeviceBox clip = random_clip(random);

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::stroke_circle(fast_canvas, cx, cy, radius, color);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        df::raster::for_each_circle_pixel(
            cx, cy, radius, [&](int x, int y) { reference_canvas.plot(x, y, color); });

        CAPTURE(seed, i, cx, cy, radius, color.argb, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(fast == reference);
    }
}

TEST_CASE("Circle outlines cut by bands or boxes draw the plain octant walk's pixels") {
    // Radii up to 120 on a frame a circle can cross from every edge, clipped to bands (all the
    // columns, a run of rows: the banded replay), to random boxes or to the whole frame.
    constexpr int width = 300;
    constexpr int height = 260;
    const std::uint64_t seed = 53;
    SplitMix64 random{seed};
    Framebuffer start(width, height);
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            start.view().at(x, r) =
                0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF);
        }
    }
    for (int i = 0; i < 6000; ++i) {
        const int cx = random.range(-130, width + 130);
        const int cy = random.range(-130, height + 130);
        const int radius = random.range(0, 120);
        const Color color = random_color(random);
        DeviceBox clip{0, 0, width - 1, height - 1};
        const int kind = random.range(0, 3);
        if (kind == 0 || kind == 1) {
            const int y0 = random.range(-4, height);
            clip.y0 = y0;
            clip.y1 = random.range(y0 - 1, std::min(height + 4, y0 + (kind == 0 ? 96 : 8)));
        } else if (kind == 2) {
            const int x0 = random.range(-4, width);
            const int y0 = random.range(-4, height);
            clip = {x0, y0, random.range(x0 - 1, width + 4), random.range(y0 - 1, height + 4)};
        }

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::stroke_circle(fast_canvas, cx, cy, radius, color);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        df::raster::for_each_circle_pixel(
            cx, cy, radius, [&](int x, int y) { reference_canvas.plot(x, y, color); });

        CAPTURE(seed, i, cx, cy, radius, color.argb, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(fast == reference);
    }
}

TEST_CASE("Opaque bars draw the pixels of the polygon fill of their corners") {
    const std::uint64_t seed = 100;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const Point a = random_finite_point(random);
        const Point b = random.range(0, 3) == 0
                            ? random_finite_point(random)
                            : Point{a.x + random.uniform(-30, 30), a.y + random.uniform(-30, 30)};
        const auto paint = random.range(0, 7) == 0
                               ? df::raster::Paint::with_pattern(random_color(random),
                                                                 df::colors::black, random.next())
                               : df::raster::Paint::solid(random_color(random));
        const DeviceBox clip = random_clip(random);

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::fill_rect(fast_canvas, a, b, paint);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        const Point corners[4] = {a, {b.x, a.y}, b, {a.x, b.y}};
        df::raster::fill_polygon(reference_canvas, corners, df::raster::FillRule::EvenOdd, paint);

        CAPTURE(seed, i, a.x, a.y, b.x, b.y, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(fast == reference);
    }
}

namespace {

using df::raster::FillRule;
using Contour = std::vector<Point>;

// The scan conversion as it was before the fixed-point edge step, written plainly: every row,
// every edge's crossing by its division, sorted, then runs between crossings by the rule
// (ceil(x - 0.5) clamped to the clip columns, as the scanner rounds). The rows' pixels as one
// flag per pixel of the clip box, bottom row first.
std::vector<char> division_pixels(const std::vector<Contour>& contours, FillRule rule,
                                  DeviceBox clip) {
    const auto width = static_cast<std::size_t>(clip.x1 - clip.x0 + 1);
    const auto height = static_cast<std::size_t>(clip.y1 - clip.y0 + 1);
    std::vector<char> pixels(width * height, 0);
    for (const Contour& c : contours) {
        for (const Point p : c) {
            if (!(std::abs(p.x) <= 1e150 && std::abs(p.y) <= 1e150)) {
                return pixels;
            }
        }
    }
    const auto pixel_of = [&](double x) {
        const double t = x - 0.5;
        if (!(t > clip.x0)) {
            return clip.x0;
        }
        if (t > clip.x1) {
            return clip.x1 + 1;
        }
        return static_cast<int>(std::ceil(t));
    };
    struct Crossing {
        double x;
        int winding;
    };
    std::vector<Crossing> crossings;
    for (int y = clip.y0; y <= clip.y1; ++y) {
        const double yc = y + 0.5;
        crossings.clear();
        for (const Contour& c : contours) {
            for (std::size_t i = 0; i < c.size(); ++i) {
                const Point a = c[i];
                const Point b = c[(i + 1) % c.size()];
                const Point low = a.y < b.y ? a : b;
                const Point high = a.y < b.y ? b : a;
                if (a.y != b.y && low.y < yc && yc <= high.y) {
                    const double x = low.x + ((yc - low.y) * (high.x - low.x)) / (high.y - low.y);
                    crossings.push_back({x, a.y < b.y ? 1 : -1});
                }
            }
        }
        std::sort(crossings.begin(), crossings.end(),
                  [](const Crossing& p, const Crossing& q) { return p.x < q.x; });
        const auto mark = [&](double from, double to) {
            for (int x = pixel_of(from); x < pixel_of(to); ++x) {
                pixels[static_cast<std::size_t>(y - clip.y0) * width +
                       static_cast<std::size_t>(x - clip.x0)] = 1;
            }
        };
        int winding = 0;
        for (std::size_t i = 0; i < crossings.size(); ++i) {
            if (rule == FillRule::EvenOdd) {
                if (i % 2 == 1) {
                    mark(crossings[i - 1].x, crossings[i].x);
                }
                continue;
            }
            const int before = winding;
            winding += crossings[i].winding;
            if (before != 0) {
                mark(crossings[i - 1].x, crossings[i].x);
            }
        }
    }
    return pixels;
}

// The scanner's runs as the same flags; false if a run is empty, outside the clip box, not
// increasing, or on a row twice.
bool scanner_pixels(const std::vector<Contour>& contours, FillRule rule, DeviceBox clip,
                    std::vector<char>& pixels) {
    const auto width = static_cast<std::size_t>(clip.x1 - clip.x0 + 1);
    const auto height = static_cast<std::size_t>(clip.y1 - clip.y0 + 1);
    pixels.assign(width * height, 0);
    const std::vector<std::span<const Point>> spans(contours.begin(), contours.end());
    thread_local df::raster::ScanlineScanner scanner;
    bool ordered = true;
    int last_y = clip.y0 - 1;
    int last_x = 0;
    df::raster::scan_polygon(scanner, spans, rule, clip, [&](int y, int x0, int x1) {
        if (y < clip.y0 || y > clip.y1 || x0 < clip.x0 || x1 > clip.x1 || x0 > x1 || y < last_y ||
            (y == last_y && x0 <= last_x)) {
            ordered = false;
            return;
        }
        last_y = y;
        last_x = x1;
        for (int x = x0; x <= x1; ++x) {
            pixels[static_cast<std::size_t>(y - clip.y0) * width +
                   static_cast<std::size_t>(x - clip.x0)] = 1;
        }
    });
    return ordered;
}

// Vertices of one of the kinds that make the fixed-point step's life hard: arbitrary doubles,
// integers and pixel centres (exact ties), nearly horizontal and nearly vertical edges,
// horizontal and vertical ones, edges hugging a pixel boundary within a few ulps over many
// rows, ends beyond the stepped range, coordinates near 2^29 and huge ones.
Contour random_contour(SplitMix64& random, DeviceBox clip) {
    const double w = clip.x1 - clip.x0 + 1;
    const double h = clip.y1 - clip.y0 + 1;
    const double x0 = clip.x0;
    const double y0 = clip.y0;
    const auto any_x = [&] {
        return random.uniform(x0 - 0.2 * w, x0 + 1.2 * w);
    };
    const auto any_y = [&] {
        return random.uniform(y0 - 0.2 * h, y0 + 1.2 * h);
    };
    const int n = random.range(3, 12);
    Contour c;
    switch (random.range(0, 7)) {
    case 0: // arbitrary doubles, as W3
        for (int i = 0; i < n; ++i) {
            c.push_back({any_x(), any_y()});
        }
        break;
    case 1: // integers and pixel centres, and halves of them
        for (int i = 0; i < n; ++i) {
            const double scale = random.range(0, 1) == 0 ? 1.0 : 0.5;
            const double offset = random.range(0, 1) == 0 ? 0.0 : 0.5;
            c.push_back({std::round(any_x() / scale) * scale + offset,
                         std::round(any_y() / scale) * scale + offset});
        }
        break;
    case 2: { // a walk of steep, flat, horizontal and vertical steps
        Point p{any_x(), any_y()};
        for (int i = 0; i < n; ++i) {
            c.push_back(p);
            const double tiny = std::ldexp(1.0, -random.range(10, 60));
            switch (random.range(0, 3)) {
            case 0:
                p = {p.x + random.uniform(-w, w), p.y + random.uniform(-tiny, tiny)};
                break;
            case 1:
                p = {p.x + random.uniform(-tiny, tiny), p.y + random.uniform(-h, h)};
                break;
            case 2:
                p = {p.x + random.uniform(-w, w), p.y};
                break;
            default:
                p = {p.x, p.y + random.uniform(-h, h)};
                break;
            }
        }
        break;
    }
    case 3: { // tall edges a few ulps from a pixel boundary, drifting by less than an ulp a row
        for (int i = 0; i < n; ++i) {
            const double boundary = std::floor(any_x()) + 0.5;
            const double off = random.range(-4, 4) * std::ldexp(boundary, -52);
            c.push_back({boundary + off, random.range(0, 1) == 0 ? y0 - 1 : y0 + h + 1});
            c.push_back({boundary + off + random.range(-4, 4) * std::ldexp(1.0, -45),
                         random.range(0, 1) == 0 ? y0 - 1 : y0 + h + 1});
        }
        break;
    }
    case 4: // slopes of small integer ratios through pixel centres: exact ties on many rows
        for (int i = 0; i < n; ++i) {
            c.push_back({std::floor(any_x()) + 0.5 * random.range(0, 1),
                         std::floor(any_y()) + 0.5 * random.range(0, 1)});
        }
        break;
    case 5: // some ends far beyond the stepped range
        for (int i = 0; i < n; ++i) {
            const int kind = random.range(0, 5);
            const double far = kind == 0 ? 1e9 : kind == 1 ? 1e14 : kind == 2 ? 0x1p29 : 0.0;
            c.push_back({any_x() + (random.range(0, 1) == 0 ? far : -far), any_y()});
        }
        break;
    case 6: // now and then a coordinate nothing may be drawn for
        for (int i = 0; i < n; ++i) {
            c.push_back({any_x(), any_y()});
        }
        c[static_cast<std::size_t>(random.range(0, n - 1))].x =
            random.range(0, 1) == 0 ? 1e151 : std::nan("");
        break;
    default: // dyadic vertices of a fine grid
        for (int i = 0; i < n; ++i) {
            c.push_back({std::ldexp(std::round(std::ldexp(any_x(), 12)), -12),
                         std::ldexp(std::round(std::ldexp(any_y(), 12)), -12)});
        }
        break;
    }
    return c;
}

constexpr int fill_size = 160;

DeviceBox random_scan_clip(SplitMix64& random) {
    switch (random.range(0, 5)) {
    case 0: // tall and narrow: edges stepped over thousands of rows
        return {random.range(-50, 50), random.range(-50, 50), random.range(50, 90),
                random.range(1000, 3000)};
    case 1: { // near x = 2^29, where the fixed point is widest
        const int x = (1 << 29) - random.range(0, 200);
        return {x, 0, x + random.range(0, 100), random.range(0, 100)};
    }
    case 2: { // near x = -2^29
        const int x = -(1 << 29) - random.range(-100, 100);
        return {x, -10, x + random.range(0, 100), random.range(0, 100)};
    }
    default: {
        const int x = random.range(-100, 100);
        const int y = random.range(-100, 100);
        return {x, y, x + random.range(0, 200), y + random.range(0, 200)};
    }
    }
}

// The pixels of the walk from a's pixel to b's pixel that lie in the clip box, found from the
// walk's closed form (LineWalk::x and y, 128-bit exact) for the steps whose major coordinate is
// in the box: no step range, no incremental walk. Plotted in `color` over the frame.
void plot_clipped_walk(Framebuffer& frame, const DeviceBox& clip, Point a, Point b,
                       LineAlgorithm algorithm, Color color) {
    const auto floor64 = [](double v) {
        return static_cast<std::int64_t>(std::floor(v));
    };
    const df::raster::LineWalk w =
        df::raster::line_walk(floor64(a.x), floor64(a.y), floor64(b.x), floor64(b.y), algorithm);
    if (clip.empty()) {
        return;
    }
    const bool x_major = w.major_axis == df::raster::Axis::X;
    const std::int64_t lo = x_major ? clip.x0 : clip.y0;
    const std::int64_t hi = x_major ? clip.x1 : clip.y1;
    // Steps whose major coordinate major_start + major_sign·k lies in lo … hi.
    std::int64_t first = w.major_sign > 0 ? lo - w.major_start : w.major_start - hi;
    std::int64_t last = w.major_sign > 0 ? hi - w.major_start : w.major_start - lo;
    first = std::max<std::int64_t>(first, 0);
    last = std::min(last, w.steps);
    Canvas canvas(frame.view(), clip);
    for (std::int64_t k = first; k <= last; ++k) {
        const std::int64_t x = w.x(k);
        const std::int64_t y = w.y(k);
        if (clip.contains(static_cast<int>(x), static_cast<int>(y))) {
            canvas.plot_unchecked(static_cast<int>(x), static_cast<int>(y), color);
        }
    }
}

// The segment a → b as the one segment of an open shape, stroked over `start` in the clip box.
Framebuffer stroked_as_shape(const Framebuffer& start, const DeviceBox& clip, Point a, Point b,
                             LineAlgorithm algorithm, Color color) {
    Framebuffer shape = start;
    Canvas shape_canvas(shape.view(), clip);
    const Point ends[2] = {a, b};
    df::raster::stroke_shape(shape_canvas, ends, PolylineClosure::Open,
                             Stroke{color, 0xFFFF, 1, algorithm});
    return shape;
}

// A small clip box somewhere in the canvas (at least one pixel).
DeviceBox small_clip(SplitMix64& random) {
    const int x0 = random.range(0, canvas_width - 1);
    const int y0 = random.range(0, canvas_height - 1);
    return {x0, y0, std::min(canvas_width - 1, x0 + random.range(0, 20)),
            std::min(canvas_height - 1, y0 + random.range(0, 20))};
}

// An end point near the clip box, now and then on a pixel corner or far out (up to 2^19 pixels
// away, so that the walk starts deep into a long line).
Point point_near(SplitMix64& random, const DeviceBox& clip) {
    const double cx = (clip.x0 + clip.x1 + 1) / 2.0;
    const double cy = (clip.y0 + clip.y1 + 1) / 2.0;
    switch (random.range(0, 9)) {
    case 0:
        return {cx + random.uniform(-6e5, 6e5), cy + random.uniform(-6e5, 6e5)};
    case 1:
        return {cx + random.uniform(-3000, 3000), cy + random.uniform(-3000, 3000)};
    case 2:
    case 3:
        return {std::floor(cx + random.uniform(-30, 30)), std::floor(cy + random.uniform(-30, 30))};
    default:
        return {cx + random.uniform(-30, 30), cy + random.uniform(-30, 30)};
    }
}

} // namespace

TEST_CASE("The fixed-point edge step gives the pixels of a division per row") {
    const std::uint64_t seed = 20261213;
    SplitMix64 random{seed};
    std::vector<char> fast;
    for (int i = 0; i < 3000; ++i) {
        const DeviceBox clip = random_scan_clip(random);
        std::vector<Contour> contours(static_cast<std::size_t>(random.range(1, 3)));
        for (Contour& c : contours) {
            c = random_contour(random, clip);
        }
        const FillRule rule = random.range(0, 3) == 0 ? FillRule::NonZero : FillRule::EvenOdd;
        CAPTURE(seed, i, clip.x0, clip.y0, clip.x1, clip.y1);
        REQUIRE(scanner_pixels(contours, rule, clip, fast));
        REQUIRE((fast == division_pixels(contours, rule, clip)));

        // fill_polygon's own row loop, where the clip box meets a small frame.
        const DeviceBox frame_clip{std::max(clip.x0, 0), std::max(clip.y0, 0),
                                   std::min(clip.x1, fill_size - 1),
                                   std::min(clip.y1, fill_size - 1)};
        if (frame_clip.empty()) {
            continue;
        }
        const Color color{random_color(random).argb | 0x404040u}; // unlike black when blended
        Framebuffer fb(fill_size, fill_size, df::colors::black);
        Canvas canvas(fb.view(), frame_clip);
        const std::vector<std::span<const Point>> spans(contours.begin(), contours.end());
        df::raster::fill_polygon(canvas, spans, rule, df::raster::Paint::solid(color));
        const std::vector<char> expected = division_pixels(contours, rule, frame_clip);
        const std::uint32_t painted = df::raster::blend_over(df::colors::black.argb, color.argb);
        std::vector<char> filled;
        for (int y = frame_clip.y0; y <= frame_clip.y1; ++y) {
            for (int x = frame_clip.x0; x <= frame_clip.x1; ++x) {
                filled.push_back(fb.at(x, fill_size - 1 - y) == painted ? 1 : 0);
            }
        }
        CAPTURE(color.argb);
        REQUIRE((filled == expected));
    }
}

TEST_CASE("Opaque lines across a small clip box draw the unclipped walk's pixels inside it") {
    const std::uint64_t seed = 2026;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        const DeviceBox clip = small_clip(random);
        Point a = point_near(random, clip);
        Point b = point_near(random, clip);
        if (random.range(0, 7) == 0) {
            // A diagonal or a tie: |dx| = |dy|, or |dx| = 2·|dy| with the minor step at half-way.
            const double d = std::floor(random.uniform(-40, 40));
            b = {std::floor(a.x) + d, std::floor(a.y) + (random.range(0, 1) ? d : -d / 2)};
            a = {std::floor(a.x), std::floor(a.y)};
        }
        const Color color{0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF)};
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;

        Framebuffer expected = start;
        plot_clipped_walk(expected, clip, a, b, algorithm, color);

        Framebuffer line = start;
        Canvas line_canvas(line.view(), clip);
        int phase = 0;
        df::raster::stroke_line(line_canvas, a, b, Stroke{color, 0xFFFF, 1, algorithm}, phase);

        Framebuffer lines = start;
        Canvas lines_canvas(lines.view(), clip);
        df::raster::OpaqueLines(lines_canvas).line(a, b, color.argb, algorithm, phase);

        // As the one segment of a shape (segments across the edge among inside ones: the
        // polyline test below).
        const Framebuffer shape = stroked_as_shape(start, clip, a, b, algorithm, color);

        CAPTURE(seed, i, a.x, a.y, b.x, b.y, algorithm == LineAlgorithm::Dda, clip.x0, clip.y0,
                clip.x1, clip.y1);
        REQUIRE(line == expected);
        REQUIRE(lines == expected);
        REQUIRE(shape == expected);
    }
}

namespace {

// A point on or near one of the clip box's edges or corners (within a pixel or two of it, now
// and then exactly on a pixel corner), or anywhere around the box, or far out.
Point point_at_edge(SplitMix64& random, const DeviceBox& clip) {
    const double x_lo = clip.x0;
    const double x_hi = clip.x1 + 1.0;
    const double y_lo = clip.y0;
    const double y_hi = clip.y1 + 1.0;
    const auto near = [&](double v) {
        return v + random.uniform(-2, 2);
    };
    Point p;
    switch (random.range(0, 7)) {
    case 0:
        p = {near(x_lo), random.uniform(y_lo - 30, y_hi + 30)};
        break;
    case 1:
        p = {near(x_hi), random.uniform(y_lo - 30, y_hi + 30)};
        break;
    case 2:
        p = {random.uniform(x_lo - 30, x_hi + 30), near(y_lo)};
        break;
    case 3:
        p = {random.uniform(x_lo - 30, x_hi + 30), near(y_hi)};
        break;
    case 4:
        p = {near(random.range(0, 1) ? x_lo : x_hi), near(random.range(0, 1) ? y_lo : y_hi)};
        break;
    case 5:
        p = {random.uniform(x_lo - 60, x_hi + 60), random.uniform(y_lo - 60, y_hi + 60)};
        break;
    case 6:
        // Far enough for a walk of 2^14 steps or more (the plain walk's case).
        p = {random.uniform(x_lo - 40000, x_hi + 40000),
             random.uniform(y_lo - 40000, y_hi + 40000)};
        break;
    default:
        p = {random.uniform(x_lo, x_hi), random.uniform(y_lo, y_hi)};
        break;
    }
    if (random.range(0, 3) == 0) {
        p = {std::floor(p.x), std::floor(p.y)};
    }
    return p;
}

} // namespace

TEST_CASE("stroke_shape's segments cut by any edge or corner of the clip box draw the unclipped "
          "walk's pixels inside it") {
    const std::uint64_t seed = 20261214;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 20000; ++i) {
        // The whole canvas (a frame's edges), or a box inside it (a band or a damaged rectangle).
        const DeviceBox clip = random.range(0, 3) == 0
                                   ? DeviceBox{0, 0, canvas_width - 1, canvas_height - 1}
                                   : small_clip(random);
        Point a = point_at_edge(random, clip);
        Point b = point_at_edge(random, clip);
        switch (random.range(0, 7)) {
        case 0: // horizontal or vertical
            if (random.range(0, 1)) {
                b.y = a.y;
            } else {
                b.x = a.x;
            }
            break;
        case 1: { // a diagonal, or a tie at half-way
            const double d = std::floor(random.uniform(-40, 40));
            a = {std::floor(a.x), std::floor(a.y)};
            b = {a.x + (random.range(0, 1) ? d : -d), a.y + (random.range(0, 1) ? d : -d / 2)};
            break;
        }
        default:
            break;
        }
        const Color color{0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF)};
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;

        Framebuffer expected = start;
        plot_clipped_walk(expected, clip, a, b, algorithm, color);

        const Framebuffer shape = stroked_as_shape(start, clip, a, b, algorithm, color);

        CAPTURE(seed, i, a.x, a.y, b.x, b.y, algorithm == LineAlgorithm::Dda, clip.x0, clip.y0,
                clip.x1, clip.y1);
        REQUIRE(shape == expected);
    }
}

TEST_CASE("stroke_shape of polylines inside the clip box, or nearly, draws the reference pixels") {
    const std::uint64_t seed = 61;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    for (int i = 0; i < 5000; ++i) {
        // A jagged star as W6 draws them, its box inside the clip box or just over its edge.
        const DeviceBox clip = random.range(0, 3) == 0
                                   ? DeviceBox{0, 0, canvas_width - 1, canvas_height - 1}
                                   : DeviceBox{random.range(0, 10), random.range(0, 10),
                                               random.range(canvas_width - 11, canvas_width - 1),
                                               random.range(canvas_height - 11, canvas_height - 1)};
        const double cx = random.uniform(clip.x0, clip.x1 + 1.0);
        const double cy = random.uniform(clip.y0, clip.y1 + 1.0);
        const auto count = static_cast<std::size_t>(random.range(1, 60));
        std::vector<Point> points(count);
        const double turn = random.uniform(0, 6.3);
        for (std::size_t k = 0; k < count; ++k) {
            const double radius = random.uniform(0, 24);
            const double angle =
                turn + 6.283185307179586 * static_cast<double>(k) / static_cast<double>(count);
            points[k] = {cx + radius * std::cos(angle), cy + radius * std::sin(angle)};
            if (random.range(0, 9) == 0) {
                points[k] = {std::floor(points[k].x), std::floor(points[k].y)};
            }
        }
        // Now and then a point exactly on the far edges of the box, or one NaN.
        switch (random.range(0, 9)) {
        case 0:
            points[random.next() % count].x = clip.x1 + 1.0;
            break;
        case 1:
            points[random.next() % count].y = clip.y1 + 1.0;
            break;
        case 2:
            points[random.next() % count].x = std::nextafter(clip.x0, -1.0);
            break;
        case 3:
            points[random.next() % count].y = std::numeric_limits<double>::quiet_NaN();
            break;
        default:
            break;
        }
        if (count > 2 && random.range(0, 1) == 0) {
            points.back() = points.front();
        }
        const auto closure = random.range(0, 1) ? PolylineClosure::Closed : PolylineClosure::Open;
        const Stroke stroke{
            Color{0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF)}, 0xFFFF, 1,
            random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda};

        Framebuffer fast = start;
        Canvas fast_canvas(fast.view(), clip);
        df::raster::stroke_shape(fast_canvas, points, closure, stroke);

        Framebuffer reference = start;
        Canvas reference_canvas(reference.view(), clip);
        int phase = 0;
        df::raster::stroke_polyline_reference(reference_canvas, points, closure, stroke, phase);

        CAPTURE(seed, i, count, closure == PolylineClosure::Closed, clip.x0, clip.y0, clip.x1,
                clip.y1);
        REQUIRE(fast == reference);
    }
}

namespace {

// The prepared vertices of points (each |coordinate| < 2^30) for stroke_prepared.
std::vector<df::raster::PreparedVertex> prepared(const std::vector<Point>& points,
                                                 LineAlgorithm algorithm) {
    std::vector<df::raster::PreparedVertex> vertices(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        vertices[i].x = static_cast<std::int32_t>(std::floor(points[i].x));
        vertices[i].y = static_cast<std::int32_t>(std::floor(points[i].y));
    }
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
        df::raster::prepare_line(vertices[i], vertices[i + 1], algorithm);
    }
    return vertices;
}

} // namespace

TEST_CASE("Prepared polylines draw stroke_shape's pixels in any clip box, cut at any edge or "
          "corner") {
    const std::uint64_t seed = 20261213;
    SplitMix64 random{seed};
    const Framebuffer start = background();
    int inside = 0;
    int long_lines = 0;
    for (int i = 0; i < 20000; ++i) {
        // The whole canvas, a box inside it (a damaged rectangle), or a box over its edges.
        DeviceBox clip;
        switch (random.range(0, 3)) {
        case 0:
            clip = {0, 0, canvas_width - 1, canvas_height - 1};
            break;
        case 1: {
            const int x0 = random.range(-4, canvas_width);
            const int y0 = random.range(-4, canvas_height);
            clip = {x0, y0, random.range(x0 - 1, canvas_width + 4),
                    random.range(y0 - 1, canvas_height + 4)};
            break;
        }
        default:
            clip = small_clip(random);
            break;
        }
        const auto count = static_cast<std::size_t>(random.range(1, 30));
        std::vector<Point> points(count);
        if (random.range(0, 1) == 0) {
            // A jagged star as W6 draws them, centred anywhere near the box (its edges and
            // corners included), or inside it.
            Point centre = point_at_edge(random, clip);
            double reach = random.uniform(0, 30);
            if (random.range(0, 1) == 0 && !clip.empty()) {
                centre = {(clip.x0 + clip.x1 + 1) / 2.0, (clip.y0 + clip.y1 + 1) / 2.0};
                reach = random.uniform(0, std::min(clip.x1 - clip.x0, clip.y1 - clip.y0) / 2.0);
            }
            const double turn = random.uniform(0, 6.3);
            for (std::size_t k = 0; k < count; ++k) {
                const double radius = random.uniform(0, reach);
                const double angle =
                    turn + 6.283185307179586 * static_cast<double>(k) / static_cast<double>(count);
                points[k] = {centre.x + radius * std::cos(angle),
                             centre.y + radius * std::sin(angle)};
            }
        } else {
            // Lines between points at the box's edges and corners, horizontal, vertical,
            // diagonal or with a tie now and then, some of 2^14 steps or more.
            for (std::size_t k = 0; k < count; ++k) {
                points[k] = point_at_edge(random, clip);
                if (k > 0) {
                    switch (random.range(0, 7)) {
                    case 0:
                        points[k].y = points[k - 1].y;
                        break;
                    case 1:
                        points[k].x = points[k - 1].x;
                        break;
                    case 2: {
                        const double d = std::floor(random.uniform(-40, 40));
                        points[k] = {std::floor(points[k - 1].x) + d,
                                     std::floor(points[k - 1].y) +
                                         (random.range(0, 1) ? d : -d / 2)};
                        break;
                    }
                    default:
                        break;
                    }
                }
            }
        }
        if (count > 2 && random.range(0, 3) == 0) {
            points.back() = points.front();
        }
        const Color color{0xFF000000u | static_cast<std::uint32_t>(random.next() & 0xFFFFFF)};
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        const std::vector<df::raster::PreparedVertex> vertices = prepared(points, algorithm);
        for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
            long_lines += vertices[k].form == df::raster::PreparedForm::Long;
        }

        Framebuffer expected = start;
        Canvas expected_canvas(expected.view(), clip);
        df::raster::stroke_shape(expected_canvas, points, PolylineClosure::Open,
                                 Stroke{color, 0xFFFF, 1, algorithm});

        Framebuffer across = start;
        Canvas across_canvas(across.view(), clip);
        df::raster::stroke_prepared(across_canvas, vertices, color.argb, algorithm,
                                    df::raster::Containment::Across);

        CAPTURE(seed, i, count, algorithm == LineAlgorithm::Dda, clip.x0, clip.y0, clip.x1,
                clip.y1);
        REQUIRE(across == expected);
        // Against the box within the canvas, which a Canvas keeps.
        const DeviceBox& visible = across_canvas.clip();
        const bool all_inside = std::all_of(vertices.begin(), vertices.end(), [&](const auto& v) {
            return visible.contains(v.x, v.y);
        });
        if (all_inside) {
            ++inside;
            Framebuffer contained = start;
            Canvas contained_canvas(contained.view(), clip);
            df::raster::stroke_prepared(contained_canvas, vertices, color.argb, algorithm,
                                        df::raster::Containment::Inside);
            REQUIRE(contained == expected);
        }
    }
    CHECK(inside > 1000);
    CHECK(long_lines > 1000);
}

TEST_CASE("prepare_lines sets up every line as prepare_line does") {
    const std::uint64_t seed = 1214;
    SplitMix64 random{seed};
    constexpr std::int32_t far = df::raster::prepared_coordinate_limit - 1;
    for (int i = 0; i < 3000; ++i) {
        const auto count = static_cast<std::size_t>(random.range(0, 40));
        std::vector<std::int32_t> x(count);
        std::vector<std::int32_t> y(count);
        for (std::size_t k = 0; k < count; ++k) {
            // Near the last point (short lines, ties, diagonals, horizontal and vertical ones),
            // anywhere in a frame, 2^14 steps away or more, or at the ends of the range.
            const std::int32_t px = k > 0 ? x[k - 1] : 0;
            const std::int32_t py = k > 0 ? y[k - 1] : 0;
            switch (random.range(0, 5)) {
            case 0:
                x[k] = px + random.range(-3, 3);
                y[k] = py + random.range(-3, 3);
                break;
            case 1:
                x[k] = random.range(-20000, 20000);
                y[k] = random.range(-20000, 20000);
                break;
            case 2:
                x[k] = random.range(0, 1) ? far : -far - 1;
                y[k] = random.range(0, 1) ? far : -far - 1;
                break;
            default:
                x[k] = px + random.range(-60, 60);
                y[k] = random.range(0, 3) == 0 ? py : py + random.range(-60, 60);
                break;
            }
            // Pixels of points inside ±2^30, as a recording keeps them.
            x[k] = std::clamp(x[k], -far - 1, far);
            y[k] = std::clamp(y[k], -far - 1, far);
        }
        const auto algorithm = random.range(0, 1) ? LineAlgorithm::Bresenham : LineAlgorithm::Dda;
        std::vector<std::uint32_t> walk(count);
        std::vector<df::raster::PreparedForm> form(count);
        df::raster::prepare_lines(x.data(), y.data(), count, algorithm, walk.data(), form.data());
        for (std::size_t k = 0; k + 1 < count; ++k) {
            df::raster::PreparedVertex a{x[k], y[k]};
            df::raster::prepare_line(a, df::raster::PreparedVertex{x[k + 1], y[k + 1]}, algorithm);
            CAPTURE(seed, i, k, x[k], y[k], x[k + 1], y[k + 1]);
            REQUIRE(walk[k] == a.walk);
            REQUIRE(form[k] == a.form);
        }
    }
}

TEST_CASE("Block fills store exactly their rectangle, rows up or down, at any width and "
          "alignment") {
    // fill_block (a rectangle's rows in one call, 32-byte stores from wide_span_pixels on where
    // the CPU has AVX2) against one store a pixel, in a buffer whose rows are `pitch` pixels
    // apart (not a multiple of 8: each row has its own alignment), with guard pixels all round.
    constexpr int pitch = 333;
    constexpr int height = 9;
    for (const int rows : {0, 1, 2, 7}) {
        for (const bool upwards : {false, true}) {
            for (int x = 0; x < 8; ++x) {
                for (int n = 0; n <= 300; n += n < 80 ? 1 : 13) {
                    std::vector<std::uint32_t> buffer(static_cast<std::size_t>(pitch * height),
                                                      0xDEADBEEFu);
                    std::vector<std::uint32_t> expected = buffer;
                    // Rows 1 … rows, downwards in memory; or the same rows from the last up.
                    const int first_row = upwards ? rows : 1;
                    const std::ptrdiff_t step = upwards ? -pitch : pitch;
                    for (int r = 1; r <= rows; ++r) {
                        for (int i = 0; i < n; ++i) {
                            expected[static_cast<std::size_t>(r * pitch + 16 + x + i)] =
                                0xFF654321u;
                        }
                    }
                    std::uint32_t* const p = buffer.data() + first_row * pitch + 16 + x;
                    df::raster::fill_block(p, step, rows, n, 0xFF654321u);
                    INFO("rows " << rows << ", upwards " << upwards << ", x " << x << ", n " << n);
                    REQUIRE(buffer == expected);
#if DF_WIDE_SPAN_STORES
                    if (df::raster::wide_span_stores && n >= 8) {
                        std::fill(buffer.begin(), buffer.end(), 0xDEADBEEFu);
                        df::raster::fill_block_wide(p, step, rows, n, 0xFF654321u);
                        REQUIRE(buffer == expected);
                    }
#endif
                }
            }
        }
    }
}

TEST_CASE("Span fills store exactly their pixels, in 16- or 32-byte stores, at any length and "
          "alignment") {
    // Both store widths where the CPU has AVX2 (fill_pixels chooses the wide one from
    // wide_span_pixels on), against one store a pixel; guard pixels on both sides.
    constexpr int guard = 40;
    for (int offset = 0; offset < 8; ++offset) {
        for (int n = 0; n <= 300; ++n) {
            std::vector<std::uint32_t> buffer(static_cast<std::size_t>(n + 2 * guard + 8),
                                              0xDEADBEEFu);
            std::vector<std::uint32_t> expected = buffer;
            std::uint32_t* const p = buffer.data() + guard + offset;
            for (int i = 0; i < n; ++i) {
                expected[static_cast<std::size_t>(guard + offset + i)] = 0xFF123456u;
            }
            df::raster::fill_pixels(p, n, 0xFF123456u);
            INFO("n " << n << ", offset " << offset);
            REQUIRE(buffer == expected);
            std::fill(buffer.begin(), buffer.end(), 0xDEADBEEFu);
            df::raster::fill_pixels_narrow(p, n, 0xFF123456u);
            REQUIRE(buffer == expected);
#if DF_WIDE_SPAN_STORES
            if (df::raster::wide_span_stores && n >= 8) {
                std::fill(buffer.begin(), buffer.end(), 0xDEADBEEFu);
                df::raster::fill_pixels_wide(p, n, 0xFF123456u);
                REQUIRE(buffer == expected);
            }
#endif
        }
    }
}
