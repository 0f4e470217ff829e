// draw_segments_banded (recorded geometry replayed band by band, each band cleared as it is
// drawn) against the plain path: the frame cleared, then draw_segments on the whole of it.
#include "pipeline/banded_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>
#include <df/renderer.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using df::Point;

namespace {

// Every primitive family with random attributes: patterned, wide and translucent strokes,
// fill patterns, lines that run on the pattern from the pen, far points (beyond the lines' exact
// range too), and now and then a flood or boundary fill (which reads the picture drawn so far).
void random_segment(df::DisplayFile& file, std::mt19937_64& rng, int width, int height) {
    const auto coordinate = [&](int extent) {
        if (rng() % 40 == 0) {
            const double far[] = {-1e9, 1e9, 1e15, -2e12, 3e5};
            return far[rng() % 5];
        }
        return static_cast<double>(rng() % static_cast<unsigned>(extent + 60)) - 30 +
               static_cast<double>(rng() % 4) * 0.25;
    };
    const auto point = [&] {
        return Point{coordinate(width), coordinate(height)};
    };
    const auto colour = [&] {
        const std::uint32_t alpha = rng() % 4 == 0 ? 0x80000000u : 0xFF000000u;
        return df::Color{alpha | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
    };
    const int n = 1 + static_cast<int>(rng() % 8);
    for (int k = 0; k < n; ++k) {
        switch (rng() % 6) {
        case 0:
            file.set_color(colour());
            break;
        case 1: {
            const df::LineStyle styles[] = {df::LineStyle::Solid, df::LineStyle::Dotted,
                                            df::LineStyle::Dashed, df::LineStyle::Center,
                                            df::LineStyle::Pattern};
            file.set_line_style(styles[rng() % 5], static_cast<std::uint16_t>(rng()));
            break;
        }
        case 2:
            file.set_line_width(rng() % 3 == 0 ? 1 + static_cast<std::uint32_t>(rng() % 5) : 1);
            break;
        case 3:
            file.set_fill(static_cast<df::FillStyle>(rng() % 14), colour(), rng());
            break;
        case 4:
            file.set_line_algorithm(rng() % 2 ? df::LineAlgorithm::Bresenham
                                              : df::LineAlgorithm::Dda);
            break;
        default:
            file.set_text_size(1 + static_cast<std::uint32_t>(rng() % 2));
            file.set_text_direction(rng() % 2 ? df::TextDirection::Horizontal
                                              : df::TextDirection::Vertical);
            file.set_marker(static_cast<df::MarkerType>(rng() % 5));
            break;
        }
        const double radius = static_cast<double>(rng() % 60);
        switch (rng() % 22) {
        case 0:
        case 1:
            file.line(point()); // from the pen: the pattern runs on
            break;
        case 2:
            file.move(point());
            file.line(point());
            break;
        case 3: {
            const std::array<Point, 5> p{{point(), point(), point(), point(), point()}};
            file.polyline(p);
            break;
        }
        case 4:
        case 5: {
            std::vector<Point> p(3 + rng() % 6);
            for (Point& q : p) {
                q = point();
            }
            file.polygon(p);
            break;
        }
        case 6:
            file.rect(point(), point());
            break;
        case 7:
            file.bar(point(), point());
            break;
        case 8:
            file.circle(point(), radius);
            break;
        case 9:
            file.fill_circle(point(), radius);
            break;
        case 10:
            file.ellipse(point(), radius, static_cast<double>(rng() % 40));
            break;
        case 11:
            file.fill_ellipse(point(), radius, static_cast<double>(rng() % 40));
            break;
        case 12:
            file.arc(point(), radius, static_cast<double>(rng() % 360),
                     static_cast<double>(rng() % 720));
            break;
        case 13:
            file.pie_slice(point(), radius, static_cast<double>(rng() % 360),
                           static_cast<double>(rng() % 360));
            break;
        case 14:
            file.sector(point(), radius, static_cast<double>(rng() % 40),
                        static_cast<double>(rng() % 360), static_cast<double>(rng() % 360));
            break;
        case 15: {
            const std::array<Point, 4> p{{point(), point(), point(), point()}};
            file.bezier(p);
            break;
        }
        case 16:
            file.text(point(), "band");
            break;
        case 17:
            file.mark(point());
            break;
        case 18:
            file.point(point());
            break;
        case 19:
            file.hermite(point(), point(), point(), point());
            break;
        case 20:
            if (rng() % 3 == 0) {
                file.flood_fill(point());
            }
            break;
        default:
            if (rng() % 3 == 0) {
                file.boundary_fill(point(), colour());
            }
            break;
        }
    }
}

df::DisplayFile random_file(std::mt19937_64& rng, int width, int height) {
    df::DisplayFile file;
    const int segments = 1 + static_cast<int>(rng() % 6);
    for (int s = 1; s <= segments; ++s) {
        const auto name = static_cast<df::SegmentName>(s);
        file.create_segment(name);
        random_segment(file, rng, width, height);
        file.close_segment();
        switch (rng() % 4) {
        case 0:
            file.set_transform(name, df::Transform2D::rotate_about(static_cast<double>(rng() % 360),
                                                                   {width / 2.0, height / 2.0}));
            break;
        case 1:
            file.set_transform(
                name, df::Transform2D::scale_about(0.5 + static_cast<double>(rng() % 4) * 0.5, 1.5,
                                                   {width / 3.0, height / 3.0}));
            break;
        default:
            break;
        }
        if (rng() % 5 == 0) {
            file.set_highlighting(name, df::Highlighting::On);
        }
        if (rng() % 3 == 0) {
            file.set_priority(name, static_cast<double>(rng() % 3) * 0.5);
        }
    }
    return file;
}

// Mostly opaque fills, the commands a band paints front to back (bars, polygons, whole filled
// circles and ellipses, solid or patterned, outlined or not), piled up so that they cover the
// frame many times over, with now and then what is not painted so: a translucent fill, a line,
// a text, a pie slice, a hollow circle.
df::DisplayFile fill_heavy_file(std::mt19937_64& rng, int width, int height) {
    const auto coordinate = [&](int extent) {
        return static_cast<double>(rng() % static_cast<unsigned>(extent + 40)) - 20 +
               static_cast<double>(rng() % 4) * 0.25;
    };
    const auto point = [&] {
        return Point{coordinate(width), coordinate(height)};
    };
    const auto opaque = [&] {
        return df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
    };
    df::DisplayFile file;
    const int segments = 1 + static_cast<int>(rng() % 3);
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(static_cast<df::SegmentName>(s));
        const int n = 5 + static_cast<int>(rng() % 40);
        for (int k = 0; k < n; ++k) {
            const auto roll = rng() % 20;
            if (roll < 2) {
                file.set_fill(static_cast<df::FillStyle>(3 + rng() % 11), opaque(), rng());
            } else if (roll == 2) {
                file.set_fill(df::FillStyle::Solid,
                              df::Color{0x80000000u | (opaque().argb & 0xFFFFFF)});
            } else {
                file.set_fill(df::FillStyle::Solid, opaque());
            }
            if (rng() % 6 == 0) {
                file.set_color(opaque());
                file.set_line_width(rng() % 4 == 0 ? 3 : 1);
            }
            const double radius = static_cast<double>(rng() % static_cast<unsigned>(width + 1));
            switch (rng() % 16) {
            case 0:
            case 1:
            case 2:
            case 3: {
                const Point a = point();
                file.bar(a, {a.x + coordinate(width) / 2, a.y + coordinate(height) / 2});
                break;
            }
            case 4:
            case 5:
            case 6: {
                std::vector<Point> p(3 + rng() % 6);
                for (Point& q : p) {
                    q = point();
                }
                file.polygon(p);
                break;
            }
            case 7:
            case 8:
            case 9:
                file.fill_circle(point(), radius / 2);
                break;
            case 10:
            case 11:
                file.fill_ellipse(point(), radius / 2, static_cast<double>(rng() % 50));
                break;
            case 12:
                file.move(point());
                file.line(point());
                break;
            case 13:
                file.text(point(), "behind");
                break;
            case 14:
                file.pie_slice(point(), radius / 3, static_cast<double>(rng() % 360),
                               static_cast<double>(rng() % 360));
                break;
            default:
                file.circle(point(), radius / 3);
                break;
            }
        }
        file.close_segment();
        if (rng() % 3 == 0) {
            file.set_transform(static_cast<df::SegmentName>(s),
                               df::Transform2D::rotate_about(static_cast<double>(rng() % 360),
                                                             {width / 2.0, height / 2.0}));
        }
        if (rng() % 5 == 0) {
            file.set_highlighting(static_cast<df::SegmentName>(s), df::Highlighting::On);
        }
    }
    return file;
}

// A frame of 1 … max_width x 1 … max_height pixels on a random background, one in four with a
// viewport inside it (the clip box then smaller than the bands' rows).
df::View random_view(std::mt19937_64& rng, int max_width, int max_height) {
    df::View view;
    view.width = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_width));
    view.height = 1 + static_cast<int>(rng() % static_cast<unsigned>(max_height));
    view.background = df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
    if (rng() % 4 == 0) {
        const double w = view.width;
        const double h = view.height;
        view.viewport = df::Box{w * 0.1, h * 0.2, w * 0.8, h * 0.9};
        view.window = df::Box{0, 0, w, h};
    }
    return view;
}

// The plain path: every row cleared, then the segments drawn on the whole clip box.
df::Framebuffer whole(const df::DisplayFile& file, const df::View& view) {
    df::Framebuffer frame(view.width, view.height, view.background);
    const auto space = df::pipeline::device_space(view);
    if (space) {
        const auto order = df::pipeline::drawing_order(file);
        df::pipeline::draw_segments(file, view.background, *space, order, frame.view(),
                                    space->clip_pixels);
    }
    return frame;
}

df::Framebuffer banded(const df::DisplayFile& file, const df::View& view,
                       const df::pipeline::BandedDraw& how) {
    // Garbage first: every pixel must be written by the bands' clears or the drawing.
    df::Framebuffer frame(view.width, view.height, df::Color{0x12345678});
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    const auto order = df::pipeline::drawing_order(file);
    df::pipeline::draw_segments_banded(file, view.background, *space, order, frame.view(),
                                       space->clip_pixels, how);
    return frame;
}

std::size_t differing(const df::Framebuffer& a, const df::Framebuffer& b) {
    std::size_t n = 0;
    for (int r = 0; r < a.height(); ++r) {
        for (int x = 0; x < a.width(); ++x) {
            n += a.at(x, r) != b.at(x, r);
        }
    }
    return n;
}

} // namespace

TEST_CASE("A picture drawn in bands of recorded geometry equals the picture drawn whole") {
    const std::uint64_t seed = 20261213;
    std::mt19937_64 rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        CAPTURE(seed, trial);
        const df::View view = random_view(rng, 160, 120);
        const int width = view.width;
        const int height = view.height;
        const df::DisplayFile file = random_file(rng, width, height);
        const df::Framebuffer expected = whole(file, view);
        for (const int rows : {1, 2, 7, 16, 64, 1000}) {
            CAPTURE(width, height, rows);
            df::pipeline::BandedDraw how;
            how.band_rows = rows;
            how.banding = df::pipeline::Banding::Always;
            CHECK(differing(banded(file, view, how), expected) == 0);
            how.front_to_back_from = 0.0;
            CHECK(differing(banded(file, view, how), expected) == 0);
        }
        df::pipeline::BandedDraw automatic;
        automatic.band_rows = 1 + static_cast<int>(rng() % 40);
        automatic.probe = rng() % 6;
        CAPTURE(automatic.band_rows, automatic.probe);
        CHECK(differing(banded(file, view, automatic), expected) == 0);
        df::Framebuffer rendered;
        df::render(file, view, rendered);
        CHECK(differing(rendered, expected) == 0);
    }
}

TEST_CASE("Opaque fills painted front to back through a coverage mask equal the fills drawn in "
          "order") {
    const std::uint64_t seed = 20261215;
    std::mt19937_64 rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        CAPTURE(seed, trial);
        const df::View view = random_view(rng, 200, 120);
        const int width = view.width;
        const int height = view.height;
        const df::DisplayFile file = fill_heavy_file(rng, width, height);
        const df::Framebuffer expected = whole(file, view);
        for (const int rows : {1, 3, 16, 64, 1000}) {
            CAPTURE(width, height, rows);
            df::pipeline::BandedDraw how;
            how.band_rows = rows;
            how.banding = df::pipeline::Banding::Always;
            how.front_to_back_from = 0.0; // whenever a band's list ends in opaque fills
            CHECK(differing(banded(file, view, how), expected) == 0);
            how.front_to_back_from = df::pipeline::BandedDraw{}.front_to_back_from;
            CHECK(differing(banded(file, view, how), expected) == 0);
        }
        // One thread's rows of a frame drawn on several, front to back.
        df::pipeline::BandedDraw part;
        part.first_row = static_cast<int>(rng() % static_cast<unsigned>(height));
        part.last_row = part.first_row + static_cast<int>(rng() % static_cast<unsigned>(height));
        part.band_rows = 1 + static_cast<int>(rng() % 24);
        part.front_to_back_from = 0.0;
        CAPTURE(part.first_row, part.last_row, part.band_rows);
        const df::Framebuffer got = banded(file, view, part);
        std::size_t wrong = 0;
        for (int y = part.first_row; y <= std::min(part.last_row, height - 1); ++y) {
            for (int x = 0; x < width; ++x) {
                wrong += got.at(x, height - 1 - y) != expected.at(x, height - 1 - y);
            }
        }
        CHECK(wrong == 0);
    }
}

TEST_CASE("Bands of a range of rows draw those rows as the whole picture has them and leave "
          "the other rows alone") {
    // One thread's share of a frame drawn on several (the Renderer's bands).
    const std::uint64_t seed = 20261214;
    std::mt19937_64 rng(seed);
    int compared = 0;
    for (int trial = 0; trial < 200; ++trial) {
        CAPTURE(seed, trial);
        const int width = 1 + static_cast<int>(rng() % 120);
        const int height = 1 + static_cast<int>(rng() % 100);
        df::View view;
        view.width = width;
        view.height = height;
        view.background = df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
        const df::DisplayFile file = random_file(rng, width, height);
        // A flood or boundary fill depends on the clip box: such pictures are drawn whole.
        bool raster_operation = false;
        for (const df::Segment& row : file.segments()) {
            raster_operation =
                raster_operation || df::pipeline::has_raster_operation(file.view(row));
        }
        if (raster_operation) {
            continue;
        }
        const df::Framebuffer expected = whole(file, view);
        df::pipeline::BandedDraw how;
        how.first_row = static_cast<int>(rng() % static_cast<unsigned>(height));
        how.last_row = how.first_row + static_cast<int>(rng() % static_cast<unsigned>(height));
        how.band_rows = 1 + static_cast<int>(rng() % 24);
        how.banding = rng() % 2 ? df::pipeline::Banding::Always : df::pipeline::Banding::Auto;
        CAPTURE(width, height, how.first_row, how.last_row, how.band_rows);
        const df::Color garbage{0x12345678};
        df::Framebuffer frame(width, height, garbage);
        const auto space = df::pipeline::device_space(view);
        REQUIRE(space);
        const auto order = df::pipeline::drawing_order(file);
        df::pipeline::draw_segments_banded(file, view.background, *space, order, frame.view(),
                                           space->clip_pixels, how);
        std::size_t wrong = 0;
        for (int y = 0; y < height; ++y) { // device row y is memory row height - 1 - y
            const bool drawn = y >= how.first_row && y <= how.last_row;
            for (int x = 0; x < width; ++x) {
                const std::uint32_t got = frame.at(x, height - 1 - y);
                wrong += got != (drawn ? expected.at(x, height - 1 - y) : garbage.argb);
            }
        }
        CHECK(wrong == 0);
        ++compared;
    }
    CHECK(compared > 50);
}

TEST_CASE("A recording that fills up is drawn and goes on, with the same pixels") {
    // More primitives than one recording holds (2^17), in bands of 3 rows: several flushes.
    df::DisplayFile file;
    file.create_segment(1);
    std::mt19937_64 rng(7);
    for (int i = 0; i < 140000; ++i) {
        file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        file.move({static_cast<double>(rng() % 64), static_cast<double>(rng() % 48)});
        file.line({static_cast<double>(rng() % 64), static_cast<double>(rng() % 48)});
    }
    file.close_segment();
    df::View view;
    view.width = 64;
    view.height = 48;
    df::pipeline::BandedDraw how;
    how.band_rows = 3;
    how.banding = df::pipeline::Banding::Always;
    CHECK(differing(banded(file, view, how), whole(file, view)) == 0);
}

TEST_CASE("A picture sent to the direct path inside a segment goes on from the walk's state") {
    // Patterned lines from the pen across the switch (after 32 instructions): the pen, the
    // colour, the style and the pattern phase carry over to the direct walk.
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        CAPTURE(trial);
        df::DisplayFile file;
        file.create_segment(1);
        file.set_line_style(df::LineStyle::Pattern, static_cast<std::uint16_t>(rng()));
        file.move({static_cast<double>(rng() % 90), static_cast<double>(rng() % 70)});
        for (int i = 0; i < 120; ++i) {
            if (rng() % 7 == 0) {
                file.set_color(
                    df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            }
            if (rng() % 11 == 0) {
                file.set_line_width(1 + static_cast<std::uint32_t>(rng() % 3));
            }
            file.line({static_cast<double>(rng() % 90), static_cast<double>(rng() % 70)});
        }
        file.close_segment();
        df::View view;
        view.width = 90;
        view.height = 70;
        df::pipeline::BandedDraw how;
        how.band_rows = 1 + static_cast<int>(rng() % 20);
        how.probe = 1 + rng() % 40;
        CAPTURE(how.band_rows, how.probe);
        CHECK(differing(banded(file, view, how), whole(file, view)) == 0);
    }
}

TEST_CASE("The one-thread Renderer's banded full frame equals df::render") {
    std::mt19937_64 rng(99);
    for (int trial = 0; trial < 20; ++trial) {
        CAPTURE(trial);
        df::View view;
        view.width = 50 + static_cast<int>(rng() % 300);
        view.height = 40 + static_cast<int>(rng() % 300);
        const df::DisplayFile file = random_file(rng, view.width, view.height);
        df::Renderer renderer(df::RenderOptions{1, df::Incremental::Off});
        df::Framebuffer a;
        df::Framebuffer b;
        renderer.render(file, view, a);
        CHECK(differing(a, whole(file, view)) == 0);
        df::render(file, view, b);
        CHECK(differing(b, whole(file, view)) == 0);
    }
}

TEST_CASE("A pile of discs, polygons and bars deep enough for the front-to-back rule renders as "
          "drawn in order, on one thread and two") {
    // 1,200 opaque fills of 40-120 pixels on 360x240: the frame is covered ~60 times over in
    // spans of ~60 pixels, far past BandedDraw's default rule, as W3 and W4f are.
    std::mt19937_64 rng(31);
    df::DisplayFile file;
    file.create_segment(1);
    for (int i = 0; i < 1200; ++i) {
        file.set_fill(i % 9 == 0 ? df::FillStyle::Hatch : df::FillStyle::Solid,
                      df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        const Point c{static_cast<double>(rng() % 400) - 20, static_cast<double>(rng() % 280) - 20};
        const double r = 20 + static_cast<double>(rng() % 40);
        switch (i % 3) {
        case 0:
            file.fill_circle(c, r);
            break;
        case 1: {
            const std::array<Point, 5> p{{{c.x - r, c.y},
                                          {c.x, c.y + r},
                                          {c.x + r, c.y - r / 3},
                                          {c.x - r / 2, c.y - r},
                                          {c.x + r / 2, c.y + r / 2}}};
            file.polygon(p);
            break;
        }
        default:
            file.bar({c.x - r, c.y - r}, {c.x + r, c.y + r / 2});
            break;
        }
    }
    file.close_segment();
    df::View view;
    view.width = 360;
    view.height = 240;
    view.background = df::Color{0xFF203040u};
    const df::Framebuffer expected = whole(file, view);
    df::pipeline::BandedDraw in_order;
    in_order.front_to_back_from = std::numeric_limits<double>::infinity();
    CHECK(differing(banded(file, view, df::pipeline::BandedDraw{}), expected) == 0);
    CHECK(differing(banded(file, view, in_order), expected) == 0);
    df::Framebuffer rendered;
    df::render(file, view, rendered);
    CHECK(differing(rendered, expected) == 0);
    df::Renderer two(df::RenderOptions{2, df::Incremental::Off});
    df::Framebuffer two_threads;
    two.render(file, view, two_threads);
    CHECK(differing(two_threads, expected) == 0);
}

namespace {

// Many short lines (most of them opaque, solid and thin: recorded as ThinLines once the picture
// is banded), some across band edges, some partly or wholly outside the clip box, now and then
// a translucent, patterned or wide one, a box (a command between the lines of a band), and
// with Raster::Flood a flood fill half-way (a flush: the lines after it are drawn in bands
// already cleared).
enum class Raster : std::uint8_t { None, Flood };
df::DisplayFile short_lines(std::mt19937_64& rng, int width, int height, int count, Raster raster) {
    df::DisplayFile file;
    file.create_segment(1);
    const auto near = [&](int extent) {
        return static_cast<double>(static_cast<int>(rng() % static_cast<unsigned>(extent + 8)) -
                                   4) +
               static_cast<double>(rng() % 4) * 0.25;
    };
    for (int i = 0; i < count; ++i) {
        const std::uint32_t alpha = rng() % 16 == 0 ? 0x80000000u : 0xFF000000u;
        file.set_color(df::Color{alpha | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        switch (rng() % 24) {
        case 0:
            file.set_line_algorithm(rng() % 2 ? df::LineAlgorithm::Bresenham
                                              : df::LineAlgorithm::Dda);
            break;
        case 1:
            file.set_line_style(rng() % 2 ? df::LineStyle::Solid : df::LineStyle::Dashed);
            break;
        case 2:
            file.set_line_width(rng() % 2 ? 1 : 3);
            break;
        case 3:
            file.set_fill(df::FillStyle::Solid,
                          df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            file.bar({near(width), near(height)}, {near(width), near(height)});
            break;
        case 4:
            if (raster == Raster::Flood && i > count / 2) {
                raster = Raster::None;
                file.set_fill(df::FillStyle::Solid, df::Color{0xFF123456u});
                file.flood_fill({near(width), near(height)});
            }
            break;
        case 5: {
            const double far[] = {-1e9, 1e15, -3e12};
            file.move({near(width), near(height)});
            file.line({far[rng() % 3], near(height)});
            break;
        }
        default:
            break;
        }
        const Point from{near(width), near(height)};
        const int reach = rng() % 8 == 0 ? 60 : 12;
        const auto step = [&] {
            return static_cast<double>(
                static_cast<int>(rng() % static_cast<unsigned>(2 * reach + 1)) - reach);
        };
        if (rng() % 4 != 0) {
            file.move(from);
        }
        file.line({from.x + step(), from.y + step()});
    }
    file.close_segment();
    return file;
}

} // namespace

TEST_CASE("Short lines recorded per band and replayed in each band equal the lines drawn whole") {
    const std::uint64_t seed = 20261215;
    std::mt19937_64 rng(seed);
    for (int trial = 0; trial < 120; ++trial) {
        CAPTURE(seed, trial);
        const int width = 1 + static_cast<int>(rng() % 200);
        const int height = 1 + static_cast<int>(rng() % 150);
        df::View view;
        view.width = width;
        view.height = height;
        view.background = df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
        if (rng() % 4 == 0) {
            view.viewport = df::Box{width * 0.1, height * 0.2, width * 0.8, height * 0.9};
            view.window = df::Box{0, 0, static_cast<double>(width), static_cast<double>(height)};
        }
        const df::DisplayFile file =
            short_lines(rng, width, height, 1 + static_cast<int>(rng() % 400),
                        rng() % 3 == 0 ? Raster::Flood : Raster::None);
        const df::Framebuffer expected = whole(file, view);
        for (const int rows : {1, 3, 8, 17, 96}) {
            CAPTURE(width, height, rows);
            df::pipeline::BandedDraw how;
            how.band_rows = rows;
            how.banding = df::pipeline::Banding::Always;
            CHECK(differing(banded(file, view, how), expected) == 0);
            how.banding = df::pipeline::Banding::Auto;
            how.probe = rng() % 20;
            CAPTURE(how.probe);
            CHECK(differing(banded(file, view, how), expected) == 0);
        }
    }
}

TEST_CASE("A band that holds more lines than its storage is drawn and goes on, with the same "
          "pixels") {
    // 300,000 lines in one band (2^18 fit): a flush, after which lines across the bands' edges
    // are clipped in every band (the rows are cleared already).
    df::DisplayFile file;
    file.create_segment(1);
    std::mt19937_64 rng(11);
    for (int i = 0; i < 300000; ++i) {
        file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        file.move({static_cast<double>(rng() % 40), static_cast<double>(rng() % 30)});
        file.line({static_cast<double>(rng() % 40), static_cast<double>(32 + rng() % 8)});
    }
    file.close_segment();
    df::View view;
    view.width = 40;
    view.height = 40;
    df::pipeline::BandedDraw how;
    how.band_rows = 32; // the lines start in the lower band and end in the upper one
    how.banding = df::pipeline::Banding::Always;
    CHECK(differing(banded(file, view, how), whole(file, view)) == 0);
}

TEST_CASE("The probe bands a picture of short lines and draws one of long lines directly") {
    df::Framebuffer frame(400, 300);
    const df::raster::DeviceBox clip{0, 0, 399, 299};
    const df::clip::ClipRect clip_rect{0, 0, 400, 300};
    const df::raster::Stroke stroke{df::Color{0xFF336699u}, 0xFFFF, 1,
                                    df::LineAlgorithm::Bresenham};
    std::mt19937_64 rng(3);
    for (const int reach : {20, 200}) {
        CAPTURE(reach);
        df::pipeline::BandedSink sink(frame.view(), clip, clip_rect, df::Color{0xFF000000u},
                                      df::pipeline::BandedDraw{});
        for (int i = 0; i < 16; ++i) {
            const Point a{static_cast<double>(100 + rng() % 200),
                          static_cast<double>(50 + rng() % 200)};
            const Point ends[2] = {a, {a.x + reach / 2, a.y - reach / 3}};
            int phase = 0;
            sink.polyline(ends, df::raster::PolylineClosure::Open, stroke, phase);
        }
        CHECK(sink.drawing_directly() == (reach > 32));
        sink.finish();
    }
}
