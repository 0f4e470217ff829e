// Pick (top-most visible, detectable segment within the aperture, with the primitive's pick
// id, honouring transformations and clipping) and device-space segment bounds.
#include "render_ascii.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <random>

using df::Point;

namespace {

// Two overlapping detectable squares: 1 (pick ids 10 then 11) and 2 on top of it.
df::DisplayFile two_squares() {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_pick_id(10);
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.bar({10, 10}, {50, 50});
    file.set_pick_id(11);
    file.move({60, 10});
    file.line({90, 10});
    file.close_segment();
    file.create_segment(2);
    file.set_pick_id(20);
    file.set_fill(df::FillStyle::Solid, df::colors::green);
    const std::array<Point, 4> square{{{30, 30}, {70, 30}, {70, 70}, {30, 70}}};
    file.polygon(square);
    file.close_segment();
    file.set_detectability(1, df::Detectability::Detectable);
    file.set_detectability(2, df::Detectability::Detectable);
    return file;
}

df::View view_100() {
    return df_test::small_view(100, 100);
}

} // namespace

TEST_CASE("Pick returns the top-most segment under the point and the primitive's pick id") {
    const df::DisplayFile file = two_squares();
    CHECK(df::pick(file, view_100(), {40, 40}, 0) == df::PickResult{2, 20});
    CHECK(df::pick(file, view_100(), {20, 20}, 0) == df::PickResult{1, 10});
    CHECK(df::pick(file, view_100(), {75, 10.5}, 1) == df::PickResult{1, 11});
    CHECK_FALSE(df::pick(file, view_100(), {95, 95}, 2));
}

TEST_CASE("Pick follows the priority order, not the creation order") {
    df::DisplayFile file = two_squares();
    file.set_priority(1, 1.0);
    CHECK(df::pick(file, view_100(), {40, 40}, 0) == df::PickResult{1, 10});
}

TEST_CASE("Only visible, detectable segments are picked") {
    df::DisplayFile file = two_squares();
    file.set_detectability(2, df::Detectability::Undetectable);
    CHECK(df::pick(file, view_100(), {40, 40}, 0) == df::PickResult{1, 10});
    file.set_visibility(1, df::Visibility::Invisible);
    CHECK_FALSE(df::pick(file, view_100(), {40, 40}, 0));
}

TEST_CASE("The aperture widens the pick around a line") {
    const df::DisplayFile file = two_squares();
    CHECK_FALSE(df::pick(file, view_100(), {75, 16}, 2));
    CHECK(df::pick(file, view_100(), {75, 16}, 6) == df::PickResult{1, 11});
}

TEST_CASE("Pick honours the image transformation") {
    df::DisplayFile file = two_squares();
    file.set_transform(2, df::Transform2D::translate(25, 0));
    CHECK(df::pick(file, view_100(), {35, 35}, 0) == df::PickResult{1, 10});
    CHECK(df::pick(file, view_100(), {90, 60}, 0) == df::PickResult{2, 20});
}

TEST_CASE("What the window clips away cannot be picked") {
    const df::DisplayFile file = two_squares();
    df::View view = view_100();
    view.viewport = df::Box{0, 0, 35, 100};
    view.window = view.viewport;
    CHECK(df::pick(file, view, {20, 20}, 0) == df::PickResult{1, 10});
    CHECK_FALSE(df::pick(file, view, {40, 40}, 0)); // outside the viewport
}

TEST_CASE("Picking a lit pixel of a random segment finds a segment drawn there") {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 50; ++i) {
        df::DisplayFile file;
        file.create_segment(1);
        const Point a{static_cast<double>(rng() % 100), static_cast<double>(rng() % 100)};
        file.circle(a, 5 + static_cast<double>(rng() % 30));
        file.close_segment();
        file.set_detectability(1, df::Detectability::Detectable);
        const df::Framebuffer fb = df_test::rendered(file, view_100());
        for (int r = 0; r < 100; r += 3) {
            for (int x = 0; x < 100; x += 3) {
                if (fb.at(x, r) != df::colors::black.argb) {
                    CAPTURE(i, x, r);
                    CHECK(df::pick(file, view_100(), {x + 0.5, 99 - r + 0.5}, 0.5));
                }
            }
        }
    }
}

TEST_CASE("Segment bounds contain every pixel the segment draws") {
    std::mt19937_64 rng(8);
    for (int i = 0; i < 100; ++i) {
        df::DisplayFile file;
        file.create_segment(1);
        const auto c = [&] {
            return static_cast<double>(rng() % 140) - 20.0;
        };
        file.set_line_width(1 + static_cast<std::uint32_t>(rng() % 5));
        switch (rng() % 5) {
        case 0:
            file.move({c(), c()});
            file.line({c(), c()});
            break;
        case 1:
            file.fill_circle({c(), c()}, static_cast<double>(rng() % 30));
            break;
        case 2:
            file.text({c(), c()}, "bounds");
            break;
        case 3: {
            const std::array<Point, 3> t{{{c(), c()}, {c(), c()}, {c(), c()}}};
            file.polygon(t);
            break;
        }
        default:
            file.mark({c(), c()});
            break;
        }
        file.close_segment();
        file.set_transform(
            1, df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {50, 50}));
        const df::DeviceBounds b = df::segment_bounds(file, view_100(), 1);
        const df::Framebuffer fb = df_test::rendered(file, view_100());
        CAPTURE(i);
        int outside = 0;
        for (int r = 0; r < 100; ++r) {
            for (int x = 0; x < 100; ++x) {
                const int y = 99 - r;
                if (fb.at(x, r) != df::colors::black.argb &&
                    !(x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1)) {
                    ++outside;
                }
            }
        }
        CHECK(outside == 0);
    }
}

TEST_CASE("Bounds follow a segment's transformation and are empty when nothing is drawn") {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.bar({10, 10}, {20, 20});
    file.close_segment();
    const df::DeviceBounds before = df::segment_bounds(file, view_100(), 1);
    file.set_transform(1, df::Transform2D::translate(30, 5));
    const df::DeviceBounds after = df::segment_bounds(file, view_100(), 1);
    CHECK(after.x0 == before.x0 + 30);
    CHECK(after.y1 == before.y1 + 5);
    file.set_transform(1, df::Transform2D::translate(500, 500));
    CHECK(df::segment_bounds(file, view_100(), 1).empty());
    CHECK(df::segment_bounds(file, view_100(), 7).empty());
}
