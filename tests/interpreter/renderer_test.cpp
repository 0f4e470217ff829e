// The Renderer's fast paths against the plain path: banded multi-threaded full frames and
// incremental redraw of damaged rectangles give exactly the pixels of df::render.
#include "pipeline/content_bounds.hpp"
#include "pipeline/device_space.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>
#include <df/print.hpp>
#include <df/renderer.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <span>
#include <vector>

using df::Point;

namespace {

// A closed star around centre: `corners` points alternately at the inner and the outer radius,
// the first repeated at the end.
std::vector<Point> star_outline(Point centre, double outer, double inner, int corners) {
    std::vector<Point> outline;
    for (int k = 0; k <= corners; ++k) {
        const double r = k % 2 ? outer : inner;
        const double a = 2 * 3.14159265358979 * (k % corners) / corners;
        outline.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
    }
    return outline;
}

// A random segment's contents: a few primitives of every family, some translucent.
void random_contents(df::DisplayFile& file, std::mt19937_64& rng, int width, int height) {
    auto x = [&] {
        return static_cast<double>(rng() % static_cast<unsigned>(width + 40)) - 20;
    };
    auto y = [&] {
        return static_cast<double>(rng() % static_cast<unsigned>(height + 40)) - 20;
    };
    const int n = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < n; ++k) {
        const std::uint32_t alpha = rng() % 3 == 0 ? 0x80000000u : 0xFF000000u;
        file.set_color(df::Color{alpha | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        file.set_fill(rng() % 2 ? df::FillStyle::Solid : df::FillStyle::Hatch,
                      df::Color{alpha | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        file.set_line_width(1 + static_cast<std::uint32_t>(rng() % 3));
        switch (rng() % 8) {
        case 0:
            file.move({x(), y()});
            file.line({x(), y()});
            break;
        case 1: {
            const std::array<Point, 4> p{{{x(), y()}, {x(), y()}, {x(), y()}, {x(), y()}}};
            file.polygon(p);
            break;
        }
        case 2:
            file.fill_circle({x(), y()}, static_cast<double>(rng() % 30));
            break;
        case 3:
            file.ellipse({x(), y()}, static_cast<double>(rng() % 30), 5);
            break;
        case 4:
            file.text({x(), y()}, "seg");
            break;
        case 5:
            file.pie_slice({x(), y()}, 20, static_cast<double>(rng() % 360), 200);
            break;
        case 6: {
            const std::array<Point, 3> p{{{x(), y()}, {x(), y()}, {x(), y()}}};
            file.bezier(p);
            break;
        }
        default:
            file.mark({x(), y()});
            break;
        }
    }
}

df::View view_of(int width, int height) {
    df::View view;
    view.width = width;
    view.height = height;
    return view;
}

} // namespace

TEST_CASE("A banded multi-threaded full frame equals the single-threaded render") {
    std::mt19937_64 rng(31);
    df::Renderer renderer(df::RenderOptions{4, df::Incremental::Off});
    // Each band draws only the segments whose cached bounds meet it: highlighted ones too.
    for (int i = 0; i < 200; ++i) {
        df::DisplayFile file;
        for (int s = 1; s <= 6; ++s) {
            file.create_segment(s);
            random_contents(file, rng, 160, 120);
            file.close_segment();
            file.set_transform(
                s, df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {80, 60}));
            file.set_priority(s, static_cast<double>(rng() % 3) / 2);
            if (rng() % 4 == 0) {
                file.set_highlighting(s, df::Highlighting::On);
            }
        }
        df::View view = view_of(160, 120);
        if (i % 3 == 0) {
            view.viewport = df::Box{10, 15, 150, 100};
        }
        df::Framebuffer expected;
        df::render(file, view, expected);
        df::Framebuffer actual;
        renderer.render(file, view, actual);
        CAPTURE(i);
        REQUIRE(actual == expected);
        REQUIRE(renderer.render_frame(file, view) == expected);
    }
}

TEST_CASE(
    "Bounds of many changed segments found on several threads give the single-threaded picture") {
    // Past 64 stale segments the Renderer bounds them on its pool, and a full redraw of 512
    // or more finds their content boxes there too: frame after frame every segment moves, and
    // the banded picture and every bound must equal the plain ones; then one segment holds a
    // flood fill (which its pool thread must report: the frame is drawn whole).
    std::mt19937_64 rng(57);
    df::DisplayFile file;
    const int segments = 600;
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(s);
        random_contents(file, rng, 160, 120);
        file.close_segment();
    }
    const df::View view = view_of(160, 120);
    for (const unsigned threads : {2u, 4u}) {
        df::Renderer renderer(df::RenderOptions{threads, df::Incremental::On});
        for (int frame = 0; frame < 12; ++frame) {
            if (frame == 10) {
                file.create_segment(segments + 1);
                file.set_fill(df::FillStyle::Solid, df::colors::red);
                file.flood_fill({1, 1});
                file.close_segment();
                file.set_priority(segments + 1, 0);
            }
            for (int s = 1; s <= segments; ++s) {
                file.set_transform(
                    s, df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {80, 60}));
            }
            df::Framebuffer expected;
            df::render(file, view, expected);
            CAPTURE(threads, frame);
            REQUIRE(renderer.render_frame(file, view) == expected);
            df::Framebuffer actual;
            renderer.render(file, view, actual);
            REQUIRE(actual == expected);
            for (int s = 1; s <= segments; s += 37) {
                CHECK(renderer.bounds(file, view, s) == df::segment_bounds(file, view, s));
            }
        }
        file.delete_segment(segments + 1);
    }
}

TEST_CASE("Incremental redraw after random edits equals a full redraw, frame after frame") {
    std::mt19937_64 rng(20261213);
    int incremental = 0;
    for (int run = 0; run < 8; ++run) {
        df::Renderer renderer(df::RenderOptions{2, df::Incremental::On});
        df::DisplayFile file;
        const int segments = 30;
        for (int s = 1; s <= segments; ++s) {
            file.create_segment(s);
            random_contents(file, rng, 200, 150);
            file.close_segment();
        }
        df::View view = view_of(200, 150);
        for (int frame = 0; frame < 40; ++frame) {
            // Now and then another view of the same size for one frame or more (the buffers
            // then hold pictures of different views).
            if (rng() % 8 == 0) {
                view.background =
                    view.background == df::colors::black ? df::colors::blue : df::colors::black;
            }
            // A few edits (or none): transforms, visibility, priority, highlight, contents,
            // delete, create, rename, segment 0.
            const int edits = static_cast<int>(rng() % 4);
            for (int e = 0; e < edits; ++e) {
                const df::SegmentName n = 1 + static_cast<df::SegmentName>(rng() % segments);
                const bool exists = file.contains(n);
                switch (rng() % 8) {
                case 0:
                    if (exists) {
                        file.set_transform(
                            n, df::Transform2D::translate(static_cast<double>(rng() % 21) - 10,
                                                          static_cast<double>(rng() % 21) - 10));
                    }
                    break;
                case 1:
                    if (exists) {
                        file.set_visibility(n, rng() % 2 ? df::Visibility::Visible
                                                         : df::Visibility::Invisible);
                    }
                    break;
                case 2:
                    if (exists) {
                        file.set_priority(n, static_cast<double>(rng() % 5) / 4);
                    }
                    break;
                case 3:
                    if (exists) {
                        file.set_highlighting(n, rng() % 2 ? df::Highlighting::On
                                                           : df::Highlighting::Off);
                    }
                    break;
                case 4:
                    if (exists) {
                        file.delete_segment(n);
                    } else {
                        file.create_segment(n);
                        random_contents(file, rng, 200, 150);
                        file.close_segment();
                    }
                    break;
                case 5:
                    if (exists && !file.contains(n + 100)) {
                        file.rename_segment(n, n + 100); // and back later, by delete/create
                    }
                    break;
                case 6:
                    file.new_frame();
                    random_contents(file, rng, 200, 150); // into segment 0
                    break;
                default:
                    if (exists) {
                        file.set_transform(n, df::Transform2D::rotate_about(
                                                  static_cast<double>(rng() % 360), {100, 75}));
                    }
                    break;
                }
            }
            df::Framebuffer expected;
            df::render(file, view, expected);
            const df::Framebuffer& actual = renderer.render_frame(file, view);
            CAPTURE(run, frame);
            REQUIRE(actual == expected);
            incremental += renderer.last_stats().full ? 0 : 1;
        }
    }
    CHECK(incremental > 20); // the incremental path was really taken
}

TEST_CASE("Moving a few segments of many redraws only their damaged rectangles") {
    df::DisplayFile file;
    for (int s = 1; s <= 100; ++s) {
        file.create_segment(s);
        file.set_fill(df::FillStyle::Solid,
                      df::bgi_palette[static_cast<std::size_t>(s % 15 + 1)].color);
        file.fill_circle({static_cast<double>((s * 37) % 600), static_cast<double>((s * 53) % 400)},
                         10);
        file.close_segment();
    }
    const df::View view = view_of(640, 480);
    df::Renderer renderer;
    renderer.render_frame(file, view);
    renderer.render_frame(file, view); // nothing changed: nothing redrawn
    CHECK(renderer.last_stats().damaged_pixels == 0);
    file.set_transform(7, df::Transform2D::translate(5, 0));
    file.set_transform(50, df::Transform2D::translate(0, 5));
    const df::Framebuffer& frame = renderer.render_frame(file, view);
    const df::RenderStats& stats = renderer.last_stats();
    CHECK_FALSE(stats.full);
    CHECK(stats.damaged_pixels < 640u * 480u / 50u);
    df::Framebuffer expected;
    df::render(file, view, expected);
    CHECK(frame == expected);
}

TEST_CASE("render_frame draws every frame into the one framebuffer that front() returns") {
    // A frame patches the last frame's picture in place: the result of the last call is what
    // the next one starts from.
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({40, 40}, 10);
    file.close_segment();
    df::Renderer renderer;
    const df::View view = view_of(100, 80);
    const df::Framebuffer& first = renderer.render_frame(file, view);
    CHECK(&first == &renderer.front());
    for (int frame = 1; frame <= 4; ++frame) {
        file.set_transform(1, df::Transform2D::translate(3.0 * frame, 2.0 * frame));
        const df::Framebuffer& shown = renderer.render_frame(file, view);
        CAPTURE(frame);
        CHECK(&shown == &first);
        CHECK_FALSE(renderer.last_stats().full);
        df::Framebuffer expected;
        df::render(file, view, expected);
        CHECK(shown == expected);
    }
}

TEST_CASE("A flood fill anywhere makes every frame a full single-threaded redraw") {
    df::DisplayFile file;
    file.create_segment(1);
    file.rect({10, 10}, {50, 50});
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.flood_fill({30, 30});
    file.close_segment();
    file.create_segment(2);
    file.circle({100, 100}, 20);
    file.close_segment();
    df::Renderer renderer;
    const df::View view = view_of(160, 160);
    renderer.render_frame(file, view);
    file.set_transform(2, df::Transform2D::translate(3, 3));
    const df::Framebuffer& frame = renderer.render_frame(file, view);
    CHECK(renderer.last_stats().full);
    CHECK(renderer.last_stats().threads == 1);
    df::Framebuffer expected;
    df::render(file, view, expected);
    CHECK(frame == expected);
}

TEST_CASE("Renderer bounds equal segment_bounds and follow changes") {
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({50, 50}, 10);
    file.close_segment();
    df::Renderer renderer;
    const df::View view = view_of(100, 100);
    CHECK(renderer.bounds(file, view, 1) == df::segment_bounds(file, view, 1));
    file.set_transform(1, df::Transform2D::translate(20, 0));
    CHECK(renderer.bounds(file, view, 1) == df::segment_bounds(file, view, 1));
    CHECK(renderer.bounds(file, view, 9).empty());
}

TEST_CASE("Conservative bounds from the content box hold the exact segment bounds") {
    // Random contents of every family, under random rotations, scales, shears and far
    // translations: the box found without a walk holds segment_bounds.
    std::mt19937_64 rng(20261214);
    int bounded = 0;
    for (int i = 0; i < 400; ++i) {
        df::DisplayFile file;
        file.create_segment(1);
        if (i % 5 == 0) {
            file.set_text_size(1 + static_cast<std::uint32_t>(rng() % 3));
        }
        random_contents(file, rng, 160, 120);
        if (i % 7 == 0) {
            file.set_line_width(1 + static_cast<std::uint32_t>(rng() % 9));
            const std::array<Point, 4> p{{{10, 10}, {60, 30}, {40, 90}, {5, 70}}};
            file.bspline(3, p);
            file.hermite({20, 20}, {100, 40}, {300, -200}, {-150, 80});
            file.arc({80, 60}, 30, 10, 100);
            file.set_marker(df::MarkerType::Circle);
            file.mark({150, 5});
        }
        file.close_segment();
        const double scale = i % 4 == 0 ? 0.25 + static_cast<double>(rng() % 300) / 100 : 1.0;
        const double far = i % 9 == 0 ? 1e6 : 0.0;
        df::Transform2D t =
            df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {80, 60}) *
            df::Transform2D::scale(scale, i % 3 == 0 ? 1.0 / scale : scale);
        t = df::Transform2D::translate(static_cast<double>(rng() % 81) - 40 + far, 0) * t;
        if (i % 6 == 0) {
            t = df::Transform2D::matrix(1, 0.5, 0, 0.25, 1, 0) * t; // a shear
        }
        file.set_transform(1, t);
        df::View view = view_of(160, 120);
        if (i % 2 == 0) {
            view.viewport = df::Box{10, 15, 150, 100};
        }
        const auto space = df::pipeline::device_space(view);
        REQUIRE(space);
        const auto row = file.segment(1);
        REQUIRE(row);
        const df::pipeline::ContentBox contents = df::pipeline::content_box(file.view(*row));
        const auto loose = df::pipeline::conservative_bounds(
            contents, space->window_to_device * row->attributes.transform, *space);
        const df::DeviceBounds exact = df::segment_bounds(file, view, 1);
        CAPTURE(i, exact.x0, exact.y0, exact.x1, exact.y1);
        if (!loose) {
            continue;
        }
        ++bounded;
        if (exact.empty()) {
            continue;
        }
        CAPTURE(loose->x0, loose->y0, loose->x1, loose->y1);
        CAPTURE(df::format_listing(file, 1), contents.x0, contents.y0, contents.x1, contents.y1,
                contents.pad);
        CAPTURE(t.a(), t.b(), t.c(), t.d(), t.e(), t.f(), view.viewport.has_value());
        REQUIRE_FALSE(loose->empty());
        CHECK(loose->x0 <= exact.x0);
        CHECK(loose->y0 <= exact.y0);
        CHECK(loose->x1 >= exact.x1);
        CHECK(loose->y1 >= exact.y1);
    }
    CHECK(bounded > 300);
}

TEST_CASE("Bands cut by estimated work give the single-threaded picture, empty bands too") {
    // The work of a picture crowded into a few rows (or into none: everything off the frame)
    // puts several band edges on one row, so that some bands are empty.
    std::mt19937_64 rng(91);
    for (int i = 0; i < 60; ++i) {
        df::DisplayFile file;
        const int rows = 1 + static_cast<int>(rng() % 12);
        const double base = static_cast<double>(rng() % 160) - 20;
        for (int s = 1; s <= 40; ++s) {
            file.create_segment(s);
            file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            const double x = static_cast<double>(rng() % 200);
            const double y = base + static_cast<double>(rng() % static_cast<unsigned>(rows));
            file.move({x, y});
            file.line({x + static_cast<double>(rng() % 60) - 30, y});
            if (s % 5 == 0) {
                file.fill_circle({x, y}, static_cast<double>(rng() % 6));
            }
            file.close_segment();
        }
        const df::View view = view_of(200, 140);
        df::Framebuffer expected;
        df::render(file, view, expected);
        for (const unsigned threads : {2u, 3u, 4u}) {
            df::Renderer renderer(df::RenderOptions{threads, df::Incremental::Off});
            df::Framebuffer actual;
            renderer.render(file, view, actual);
            CAPTURE(i, threads);
            REQUIRE(actual == expected);
        }
    }
}

TEST_CASE("Many small segments cut among several threads give the single-threaded picture") {
    // One job a frame: each thread bounds its share of the segments, the last to meet the
    // others cuts the bands. Small stars, some holding fills, some far off or highlighted, in
    // frames cut among 2, 3 and 5 threads (more than the cores), two frames each.
    const std::uint64_t seed = 20261213;
    std::mt19937_64 rng(seed);
    for (int trial = 0; trial < 12; ++trial) {
        CAPTURE(seed, trial);
        const int width = 160 + static_cast<int>(rng() % 200);
        const int height = 40 + static_cast<int>(rng() % 80);
        df::DisplayFile file;
        const int segments = 80 + static_cast<int>(rng() % 200);
        for (int s = 1; s <= segments; ++s) {
            file.create_segment(s);
            file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            const double r = 3 + static_cast<double>(rng() % 12);
            const std::vector<Point> star = star_outline({0, 0}, r, r / 2, 12);
            if (s % 7 == 0) {
                file.set_fill(
                    df::FillStyle::Solid,
                    df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
                file.polygon(std::span<const Point>(star).first(12));
            } else {
                file.polyline(star);
            }
            file.close_segment();
            const double x = static_cast<double>(rng() % static_cast<unsigned>(width + 20)) - 10;
            const double y = static_cast<double>(rng() % static_cast<unsigned>(height + 20)) - 10;
            file.set_transform(s, df::Transform2D::translate(x, y) *
                                      df::Transform2D::rotate(static_cast<double>(rng() % 360)));
            if (rng() % 10 == 0) {
                file.set_highlighting(s, df::Highlighting::On);
            }
        }
        const df::View view = view_of(width, height);
        df::Framebuffer expected;
        df::render(file, view, expected);
        for (const unsigned threads : {2u, 3u, 5u}) {
            df::Renderer renderer(df::RenderOptions{threads, df::Incremental::Off});
            df::Framebuffer actual;
            for (int frame = 0; frame < 2; ++frame) {
                renderer.render(file, view, actual);
                CAPTURE(threads, frame);
                REQUIRE(actual == expected);
            }
            REQUIRE(renderer.last_stats().threads == threads);
        }
    }
}

TEST_CASE("Bands whose edges follow the threads' times draw every frame of an animation as one "
          "thread does") {
    // The cut between the bands moves with the time each band took (band_balance.hpp), which
    // differs from frame to frame; wherever the edges fall, the picture is the single-threaded
    // one. Most of the work in the lower third of the frame, so that the edges sit off centre
    // and move through crowded rows; every star turns each frame (a full redraw).
    const std::uint64_t seed = 20261214;
    std::mt19937_64 rng(seed);
    const int width = 300;
    const int height = 150;
    df::DisplayFile file;
    const int segments = 240;
    std::vector<Point> places;
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(s);
        file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        const double r = 4 + static_cast<double>(rng() % 14);
        const std::vector<Point> star = star_outline({0, 0}, r, r / 2, 10);
        if (s % 9 == 0) {
            file.set_fill(df::FillStyle::Solid,
                          df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            file.polygon(std::span<const Point>(star).first(10));
        } else {
            file.polyline(star);
        }
        file.close_segment();
        const double x = static_cast<double>(rng() % static_cast<unsigned>(width));
        const double y = s % 4 == 0
                             ? static_cast<double>(rng() % static_cast<unsigned>(height))
                             : static_cast<double>(rng() % static_cast<unsigned>(height / 3));
        places.push_back({x, y});
    }
    const df::View view = view_of(width, height);
    for (const unsigned threads : {2u, 3u}) {
        df::Renderer renderer(df::RenderOptions{threads, df::Incremental::Off});
        df::Framebuffer actual;
        df::Framebuffer expected;
        for (int frame = 0; frame < 40; ++frame) {
            for (int s = 1; s <= segments; ++s) {
                const Point at = places[static_cast<std::size_t>(s - 1)];
                file.set_transform(s, df::Transform2D::translate(at.x, at.y) *
                                          df::Transform2D::rotate(7.0 * frame + s));
            }
            renderer.render(file, view, actual);
            df::render(file, view, expected);
            CAPTURE(seed, threads, frame);
            REQUIRE(renderer.last_stats().threads == threads);
            REQUIRE(actual == expected);
        }
    }
}

TEST_CASE("A crowded scene with a few segments moving per frame equals a full redraw each frame") {
    // W7 in small: closed jagged polylines over each other, a few rotating per frame (some the
    // same as the frame before, so that this frame's damage overlaps the back buffer's
    // catch-up), now and then all of them, drawn incrementally on one and two threads.
    std::mt19937_64 rng(4711);
    df::DisplayFile file;
    const int segments = 150;
    std::vector<Point> centres;
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(s);
        file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        const Point c{static_cast<double>(rng() % 220) - 10, static_cast<double>(rng() % 170) - 10};
        centres.push_back(c);
        const double radius = 6 + static_cast<double>(rng() % 20);
        file.polyline(star_outline(c, radius, radius / 2, 12));
        file.close_segment();
    }
    const df::View view = view_of(200, 150);
    for (const unsigned threads : {1u, 2u}) {
        df::Renderer renderer(df::RenderOptions{threads, df::Incremental::On});
        int incremental = 0;
        for (int frame = 0; frame < 50; ++frame) {
            // Now and then all move (a full redraw, with conservative bounds for the next
            // frame's damage), else a few.
            const bool all = frame % 10 == 4 || frame % 10 == 5;
            const int moving = all ? segments : 1 + static_cast<int>(rng() % 4);
            for (int m = 0; m < moving; ++m) {
                const int s = all                        ? 1 + m
                              : frame % 3 == 0 && m == 0 ? 1 + (frame * 7) % segments
                                                         : 1 + static_cast<int>(rng() % segments);
                file.set_transform(
                    s, df::Transform2D::rotate_about(static_cast<double>(rng() % 360),
                                                     centres[static_cast<std::size_t>(s - 1)]));
            }
            df::Framebuffer expected;
            df::render(file, view, expected);
            CAPTURE(threads, frame);
            REQUIRE(renderer.render_frame(file, view) == expected);
            incremental += renderer.last_stats().full ? 0 : 1;
        }
        CHECK(incremental > 30);
    }
}

TEST_CASE("Double buffering by rename for hundreds of frames keeps equal to a full redraw") {
    // A new segment name every frame (the old one deleted): the renderer's per-segment memory of
    // names long gone is dropped along the way, and what it keeps still matches the file.
    df::DisplayFile file;
    for (int s = 1; s <= 20; ++s) {
        file.create_segment(s);
        file.set_color(df::bgi_palette[static_cast<std::size_t>(s % 15 + 1)].color);
        file.move({static_cast<double>(s * 9), 5});
        file.line({static_cast<double>(200 - s * 9), 145});
        file.close_segment();
    }
    const df::View view = view_of(200, 150);
    df::Renderer renderer(df::RenderOptions{1, df::Incremental::On});
    df::SegmentName shown = 0;
    for (int frame = 0; frame < 400; ++frame) {
        const df::SegmentName next = static_cast<df::SegmentName>(1000 + frame);
        file.create_segment(next);
        file.set_color(df::colors::yellow);
        const double x = static_cast<double>(frame % 180);
        const std::array<Point, 4> outline{{{x, 20}, {x + 15, 40}, {x, 60}, {x, 20}}};
        file.polyline(outline);
        file.close_segment();
        if (shown != 0) {
            file.delete_segment(shown);
        }
        shown = next;
        if (frame % 7 == 3) {
            file.set_transform(1 + frame % 20, df::Transform2D::translate(1, 0));
        }
        df::Framebuffer expected;
        df::render(file, view, expected);
        CAPTURE(frame);
        REQUIRE(renderer.render_frame(file, view) == expected);
    }
}

TEST_CASE("Damaged rectangles drawn on two threads equal a full redraw") {
    // Large stars far apart, a few rotating per frame: several damaged rectangles of enough
    // pixels to be drawn on the pool's threads, over static stars drawn from their line art.
    std::mt19937_64 rng(8080);
    df::DisplayFile file;
    const int segments = 60;
    std::vector<Point> centres;
    for (int s = 1; s <= segments; ++s) {
        file.create_segment(s);
        file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        const Point c{static_cast<double>(rng() % 640), static_cast<double>(rng() % 480)};
        centres.push_back(c);
        const double radius = 40 + static_cast<double>(rng() % 60);
        file.polyline(star_outline(c, radius, radius / 3, 30));
        if (s % 5 == 0) {
            file.set_fill(df::FillStyle::Solid, df::colors::cyan);
            file.fill_circle(c, 8); // not line art: walked
        }
        file.close_segment();
    }
    const df::View view = view_of(640, 480);
    df::Renderer renderer(df::RenderOptions{2, df::Incremental::On});
    int parallel = 0;
    for (int frame = 0; frame < 40; ++frame) {
        for (int m = 0; m < 3; ++m) {
            const int s = 1 + static_cast<int>(rng() % segments);
            file.set_transform(
                s, df::Transform2D::rotate_about(static_cast<double>(rng() % 360),
                                                 centres[static_cast<std::size_t>(s - 1)]));
        }
        df::Framebuffer expected;
        df::render(file, view, expected);
        CAPTURE(frame);
        REQUIRE(renderer.render_frame(file, view) == expected);
        const df::RenderStats& stats = renderer.last_stats();
        parallel += !stats.full && stats.threads == 2 ? 1 : 0;
    }
    CHECK(parallel > 10);
}

TEST_CASE("Frames patched from the journal equal a full redraw across files, copies and moves") {
    // The renderer asks the display file's journal what changed since its last frame: handed
    // other files, copies of one (the same revisions, another history), a file moved into or
    // out of, a burst of more edits than the journal keeps, a full render or bounds under
    // another view between two frames, it must take the full pass; edits of transforms,
    // highlight, segment 0's contents are patched; visibility and priority moves in the
    // drawing order, create, delete and rename fall back.
    const std::uint64_t seed = 909;
    std::mt19937_64 rng(seed);
    const int segments = 40;
    std::vector<df::DisplayFile> files(3);
    for (df::DisplayFile& file : files) {
        for (int s = 1; s <= segments; ++s) {
            file.create_segment(s);
            random_contents(file, rng, 200, 150);
            file.close_segment();
        }
    }
    const df::View view = view_of(200, 150);
    df::View other = view_of(200, 150);
    other.background = df::colors::blue;
    for (const unsigned threads : {1u, 2u}) {
        df::Renderer renderer(df::RenderOptions{threads, df::Incremental::On});
        std::size_t current = 0;
        int journaled = 0;
        for (int frame = 0; frame < 160; ++frame) {
            CAPTURE(seed, threads, frame);
            df::DisplayFile* file = &files[current];
            const auto edit = [&](df::DisplayFile& f) {
                const df::SegmentName n = 1 + static_cast<df::SegmentName>(rng() % segments);
                const bool exists = f.contains(n);
                switch (rng() % 10) {
                case 0:
                case 1:
                case 2:
                    if (exists) {
                        f.set_transform(n, df::Transform2D::rotate_about(
                                               static_cast<double>(rng() % 360), {100, 75}));
                    }
                    break;
                case 3:
                    if (exists) {
                        f.set_highlighting(n, rng() % 2 ? df::Highlighting::On
                                                        : df::Highlighting::Off);
                    }
                    break;
                case 4:
                    if (exists) {
                        f.set_visibility(n, rng() % 2 ? df::Visibility::Visible
                                                      : df::Visibility::Invisible);
                    }
                    break;
                case 5:
                    if (exists) {
                        f.set_priority(n, static_cast<double>(rng() % 3) / 2);
                    }
                    break;
                case 6:
                    f.new_frame();
                    random_contents(f, rng, 200, 150); // into segment 0
                    break;
                case 7:
                    if (rng() % 3 == 0) {
                        if (exists) {
                            f.delete_segment(n);
                        } else {
                            f.create_segment(n);
                            random_contents(f, rng, 200, 150);
                            f.close_segment();
                        }
                    }
                    break;
                case 8:
                    if (exists && rng() % 3 == 0 && !f.contains(n + 100)) {
                        f.rename_segment(n, n + 100);
                        f.rename_segment(n + 100, n);
                    }
                    break;
                default:
                    if (exists) {
                        f.set_transform(
                            n, df::Transform2D::translate(static_cast<double>(rng() % 11) - 5, 0));
                    }
                    break;
                }
            };
            switch (rng() % 16) {
            case 0: // another file
                current = (current + 1 + rng() % 2) % files.size();
                file = &files[current];
                break;
            case 1: { // a copy of this one, shown in its place (the same revisions)
                const std::size_t to = (current + 1) % files.size();
                files[to] = files[current];
                current = to;
                file = &files[current];
                break;
            }
            case 2: { // this one moved into another; the moved-from one shown once, then refilled
                const std::size_t to = (current + 1) % files.size();
                files[to] = std::move(files[current]);
                df::Framebuffer expected;
                df::render(files[current], view, expected);
                REQUIRE(renderer.render_frame(files[current], view) == expected);
                files[current] = files[to];
                current = to;
                file = &files[current];
                break;
            }
            case 3: // more edits than the journal keeps
                for (int e = 0; e < 300; ++e) {
                    const df::SegmentName n = 1 + (e * 7) % segments;
                    if (file->contains(n)) {
                        file->set_transform(
                            n, df::Transform2D::translate(static_cast<double>(e % 5), 0));
                    }
                }
                break;
            case 4: { // the renderer used for something else between two frames
                df::Framebuffer elsewhere;
                renderer.render(*file, other, elsewhere);
                df::Framebuffer plain;
                df::render(*file, other, plain);
                REQUIRE(elsewhere == plain);
                break;
            }
            case 5:
                (void)renderer.bounds(*file, other, 1 + static_cast<df::SegmentName>(rng() % 5));
                break;
            default:
                break;
            }
            const int edits = static_cast<int>(rng() % 4);
            for (int e = 0; e < edits; ++e) {
                edit(*file);
            }
            df::Framebuffer expected;
            df::render(*file, view, expected);
            REQUIRE(renderer.render_frame(*file, view) == expected);
            journaled += renderer.last_stats().from_journal ? 1 : 0;
        }
        CHECK(journaled > 40); // the journal's path was really taken
    }
}
