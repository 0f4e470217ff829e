// Line art (a segment's opaque solid 1-pixel strokes recorded in device space, in runs with
// boxes) against the walk: drawn into any clip box it gives the walk's pixels, and it is kept
// only for segments that draw nothing else.
#include "pipeline/bounds_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/line_art.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

using df::Point;

namespace {

constexpr int width = 160;
constexpr int height = 120;

// A segment of strokes only: lines from the pen (with moves between), open and closed polylines,
// rectangles, Bézier and B-spline curves, in opaque colours,
// Bresenham or DDA, some points beyond the frame; `extra` adds one primitive of another kind or
// a stroke the recording must refuse.
void line_art_segment(df::DisplayFile& file, std::mt19937_64& rng, bool extra) {
    const auto coordinate = [&](int extent) {
        return static_cast<double>(rng() % static_cast<unsigned>(extent + 80)) - 40 +
               static_cast<double>(rng() % 8) * 0.125;
    };
    const auto point = [&] {
        return Point{coordinate(width), coordinate(height)};
    };
    const int n = 1 + static_cast<int>(rng() % 10);
    for (int k = 0; k < n; ++k) {
        switch (rng() % 9) {
        case 0:
            file.set_color(df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
            break;
        case 1:
            file.set_line_algorithm(rng() % 2 ? df::LineAlgorithm::Dda
                                              : df::LineAlgorithm::Bresenham);
            break;
        case 2:
            file.move(point());
            break;
        case 3: {
            const int lines = 1 + static_cast<int>(rng() % 14);
            for (int i = 0; i < lines; ++i) {
                file.line(point());
            }
            break;
        }
        case 4: {
            std::vector<Point> p(2 + rng() % 30);
            for (Point& q : p) {
                q = point();
            }
            file.polyline(p);
            break;
        }
        case 5: {
            // A closed outline: the polyline back to its first point.
            std::vector<Point> p(2 + rng() % 20);
            for (Point& q : p) {
                q = point();
            }
            p.push_back(p.front());
            file.polyline(p);
            break;
        }
        case 6:
            file.rect(point(), point());
            break;
        case 7: {
            const std::array<Point, 4> p{point(), point(), point(), point()};
            file.bezier(p);
            break;
        }
        default: {
            const std::array<Point, 3> p{point(), point(), point()};
            file.bspline(3, p);
            break;
        }
        }
    }
    if (!extra) {
        return;
    }
    // Inside the frame, where nothing is culled before it reaches the recording.
    const Point inside{80, 60};
    switch (rng() % 6) {
    case 0:
        file.set_line_style(df::LineStyle::Dashed);
        file.line(inside);
        break;
    case 1:
        file.set_line_width(3);
        file.line(inside);
        break;
    case 2:
        file.set_color(df::Color{0x80FF0000u});
        file.line(inside);
        break;
    case 3:
        file.set_fill(df::FillStyle::Solid, df::colors::green);
        file.fill_circle(inside, 10);
        break;
    case 4:
        file.text(inside, "x");
        break;
    default:
        file.mark(inside);
        break;
    }
}

// The view of the test frame: window and viewport width x height.
df::View frame_view() {
    df::View view;
    view.width = width;
    view.height = height;
    return view;
}

df::Transform2D random_transform(std::mt19937_64& rng) {
    switch (rng() % 4) {
    case 0:
        return df::Transform2D{};
    case 1:
        return df::Transform2D::translate(static_cast<double>(rng() % 41) - 20,
                                          static_cast<double>(rng() % 41) - 20);
    case 2:
        return df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {80, 60});
    default:
        return df::Transform2D::scale(1.5, 0.75) *
               df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {80, 60});
    }
}

} // namespace

TEST_CASE("Line art drawn into any clip box gives the walk's pixels") {
    const std::uint64_t seed = 20261213;
    std::mt19937_64 rng(seed);
    CAPTURE(seed);
    const df::View view = frame_view();
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    int kept = 0;
    for (int trial = 0; trial < 400; ++trial) {
        df::DisplayFile file;
        const int segments = 1 + static_cast<int>(rng() % 4);
        for (int s = 1; s <= segments; ++s) {
            file.create_segment(s);
            line_art_segment(file, rng, false);
            file.close_segment();
            file.set_transform(s, random_transform(rng));
        }
        const auto order = df::pipeline::drawing_order(file);
        std::vector<df::pipeline::LineArt> art(order.size());
        std::vector<const df::pipeline::LineArt*> pointers;
        for (std::size_t i = 0; i < order.size(); ++i) {
            const bool recorded = df::pipeline::record_line_art(
                file.view(*order[i]), space->window_to_device * order[i]->attributes.transform,
                view.background, space->clip_rect, art[i]);
            REQUIRE(recorded);
            pointers.push_back(&art[i]);
            ++kept;
        }
        for (int box = 0; box < 4; ++box) {
            const int x0 = static_cast<int>(rng() % width) - 10;
            const int y0 = static_cast<int>(rng() % height) - 10;
            const df::raster::DeviceBox clip{x0, y0, x0 + static_cast<int>(rng() % 90),
                                             y0 + static_cast<int>(rng() % 70)};
            df::Framebuffer walked(width, height, df::colors::black);
            df::Framebuffer from_art(width, height, df::colors::black);
            df::pipeline::draw_segments(file, view.background, *space, order, walked.view(), clip);
            df::pipeline::draw_segments(file, view.background, *space, order, pointers,
                                        from_art.view(), clip);
            CAPTURE(trial, box, clip.x0, clip.y0, clip.x1, clip.y1);
            REQUIRE(from_art == walked);
        }
    }
    CHECK(kept > 400);
}

TEST_CASE("Line art's bounds equal the bounds walk's for the segment it was recorded from") {
    const std::uint64_t seed = 1213;
    std::mt19937_64 rng(seed);
    CAPTURE(seed);
    const df::View view = frame_view();
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    int empty = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        df::DisplayFile file;
        file.create_segment(1);
        line_art_segment(file, rng, false);
        file.close_segment();
        // Some far off the frame, so that clipped and empty bounds are compared too.
        const df::Transform2D to_device =
            space->window_to_device *
            (trial % 5 == 0 ? df::Transform2D::translate(static_cast<double>(rng() % 400) - 200,
                                                         static_cast<double>(rng() % 300) - 150)
                            : random_transform(rng));
        const auto row = file.segment(1);
        REQUIRE(row);
        df::pipeline::LineArt art;
        REQUIRE(df::pipeline::record_line_art(file.view(*row), to_device, view.background,
                                              space->clip_rect, art));
        const df::DeviceBounds walked =
            df::pipeline::bounds_of(file.view(*row), to_device, *space, view.background);
        const df::DeviceBounds from_art = df::pipeline::bounds_of(art, *space);
        CAPTURE(trial, walked.x0, walked.y0, walked.x1, walked.y1);
        REQUIRE(from_art == walked);
        empty += walked.empty();
    }
    CHECK(empty > 0);
}

TEST_CASE("A segment with anything but opaque solid 1-pixel strokes is not line art") {
    std::mt19937_64 rng(4242);
    const df::View view = frame_view();
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    for (int trial = 0; trial < 200; ++trial) {
        df::DisplayFile file;
        file.create_segment(1);
        line_art_segment(file, rng, true);
        file.close_segment();
        const auto row = file.segment(1);
        REQUIRE(row);
        df::pipeline::LineArt art;
        CAPTURE(trial);
        CHECK_FALSE(df::pipeline::record_line_art(file.view(*row), space->window_to_device,
                                                  view.background, space->clip_rect, art));
        CHECK(art.points.empty());
    }
    // Points beyond the lines' exact range are left to the walk too.
    df::DisplayFile file;
    file.create_segment(1);
    file.move({10, 10});
    file.line({1e15, 20});
    file.close_segment();
    df::pipeline::LineArt art;
    CHECK_FALSE(df::pipeline::record_line_art(file.view(*file.segment(1)), space->window_to_device,
                                              view.background, space->clip_rect, art));
}

TEST_CASE("Line art keeps a drawing of connected lines as runs of a few segments with boxes") {
    const df::View view = frame_view();
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    df::DisplayFile file;
    file.create_segment(1);
    file.move({0, 0});
    for (int i = 1; i <= 20; ++i) {
        file.line({static_cast<double>(5 * i), static_cast<double>(i % 2)});
    }
    file.close_segment();
    df::pipeline::LineArt art;
    REQUIRE(df::pipeline::record_line_art(file.view(*file.segment(1)), space->window_to_device,
                                          view.background, space->clip_rect, art));
    // 20 connected lines: runs of 8, 8 and 4 segments sharing their end points.
    REQUIRE(art.runs.size() == 3);
    CHECK(art.runs[0].count == 9);
    CHECK(art.runs[1].count == 9);
    CHECK(art.runs[2].count == 5);
    CHECK(art.points.size() == 23);
    CHECK(art.runs[0].box.x0 == 0);
    CHECK(art.runs[0].box.x1 == 40);
    CHECK(art.runs[2].box.x1 == 100);
}

TEST_CASE("Line art of colours and polylines, recorded without the walk, is the walk's recording") {
    const std::uint64_t seed = 7;
    std::mt19937_64 rng(seed);
    CAPTURE(seed);
    const df::View view = frame_view();
    const auto space = df::pipeline::device_space(view);
    REQUIRE(space);
    const auto same = [](const df::pipeline::LineArt& a, const df::pipeline::LineArt& b) {
        if (a.points.size() != b.points.size() || a.runs.size() != b.runs.size()) {
            return false;
        }
        for (std::size_t i = 0; i < a.points.size(); ++i) {
            const auto& p = a.points[i];
            const auto& q = b.points[i];
            if (p.x != q.x || p.y != q.y || p.walk != q.walk || p.form != q.form) {
                return false;
            }
        }
        for (std::size_t i = 0; i < a.runs.size(); ++i) {
            const auto& r = a.runs[i];
            const auto& s = b.runs[i];
            if (r.first != s.first || r.count != s.count || r.argb != s.argb ||
                r.algorithm != s.algorithm || !(r.box == s.box)) {
                return false;
            }
        }
        return true;
    };
    for (int trial = 0; trial < 500; ++trial) {
        // W6's stars and other polylines (some beyond the frame, some far beyond the range a
        // recording keeps), in several colours; the same segment with a final instruction the
        // direct path leaves to the walk (a line algorithm that changes nothing after the
        // last polyline).
        df::DisplayFile direct;
        df::DisplayFile walked;
        for (df::DisplayFile* file : {&direct, &walked}) {
            file->create_segment(1);
        }
        const int shapes = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < shapes; ++k) {
            const df::Color color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)};
            const bool coloured = rng() % 3 != 0;
            std::vector<Point> p(2 + rng() % 60);
            const double far = rng() % 50 == 0 ? 2e9 : 1.0;
            const Point centre{static_cast<double>(rng() % 240) - 40,
                               static_cast<double>(rng() % 200) - 40};
            for (std::size_t i = 0; i < p.size(); ++i) {
                const double radius = far * static_cast<double>(20 + rng() % 41);
                const double angle =
                    6.283185307179586 * static_cast<double>(i) / static_cast<double>(p.size());
                p[i] = {centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)};
            }
            if (rng() % 2 == 0) {
                p.push_back(p.front());
            }
            for (df::DisplayFile* file : {&direct, &walked}) {
                if (coloured) {
                    file->set_color(color);
                }
                file->polyline(p);
            }
        }
        walked.set_line_algorithm(df::LineAlgorithm::Bresenham);
        for (df::DisplayFile* file : {&direct, &walked}) {
            file->close_segment();
        }
        const df::Transform2D to_device = space->window_to_device * random_transform(rng);
        df::pipeline::LineArt from_direct;
        df::pipeline::LineArt from_walk;
        const bool kept =
            df::pipeline::record_line_art(direct.view(*direct.segment(1)), to_device,
                                          view.background, space->clip_rect, from_direct);
        const bool walk_kept =
            df::pipeline::record_line_art(walked.view(*walked.segment(1)), to_device,
                                          view.background, space->clip_rect, from_walk);
        CAPTURE(trial);
        REQUIRE(kept == walk_kept);
        REQUIRE(same(from_direct, from_walk));
    }
}
