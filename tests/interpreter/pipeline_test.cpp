// The interpreter's pipeline: priority order, visibility, per-segment attribute state, image
// transformation, window-to-viewport, clipping, conics under transformations, raster
// operations in drawing order, and that nothing is ever written outside the target.
#include "render_ascii.hpp"

#include "raster/canvas.hpp"
#include "raster/conic.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using df::Point;
using df_test::ascii;
using df_test::rendered;
using df_test::small_view;

namespace {

const std::uint32_t red = df::colors::red.argb;
const std::uint32_t green = df::colors::green.argb;
const std::uint32_t blue = df::colors::blue.argb;

void solid_bar(df::DisplayFile& file, df::Color color, Point a, Point b) {
    file.set_fill(df::FillStyle::Solid, color);
    file.bar(a, b);
}

} // namespace

TEST_CASE("Segments are drawn in priority order and equal priorities in creation order") {
    df::DisplayFile file;
    file.create_segment(1);
    solid_bar(file, df::colors::red, {0, 0}, {4, 4});
    file.close_segment();
    file.create_segment(2);
    solid_bar(file, df::colors::green, {2, 0}, {6, 4});
    file.close_segment();
    const df::View view = small_view(8, 4);
    // Equal priorities: 2 was created later, so it is on top.
    CHECK(ascii(rendered(file, view), df::colors::black, {{red, 'r'}, {green, 'g'}}) ==
          "rrgggg..\n"
          "rrgggg..\n"
          "rrgggg..\n"
          "rrgggg..\n");
    file.set_priority(1, 0.5);
    CHECK(ascii(rendered(file, view), df::colors::black, {{red, 'r'}, {green, 'g'}}) ==
          "rrrrgg..\n"
          "rrrrgg..\n"
          "rrrrgg..\n"
          "rrrrgg..\n");
}

TEST_CASE("An invisible segment is kept but not drawn") {
    df::DisplayFile file;
    file.create_segment(1);
    solid_bar(file, df::colors::red, {0, 0}, {2, 2});
    file.close_segment();
    file.set_visibility(1, df::Visibility::Invisible);
    CHECK(ascii(rendered(file, small_view(3, 2))) == "...\n...\n");
    file.set_visibility(1, df::Visibility::Visible);
    CHECK(ascii(rendered(file, small_view(3, 2))) == "##.\n##.\n");
}

TEST_CASE("Every segment is drawn from the default attribute state") {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_color(df::colors::red);
    file.set_line_width(3);
    file.close_segment();
    file.create_segment(2);
    file.move({0.5, 0.5});
    file.line({3.5, 0.5}); // white, 1 pixel wide: segment 1's attributes do not leak
    file.close_segment();
    const df::Framebuffer fb = rendered(file, small_view(5, 3));
    CHECK(ascii(fb, df::colors::black, {{df::colors::white.argb, 'w'}}) == ".....\n"
                                                                           ".....\n"
                                                                           "wwww.\n");
}

TEST_CASE("The image transformation moves a segment's primitives in world coordinates") {
    df::DisplayFile file;
    file.create_segment(1);
    solid_bar(file, df::colors::blue, {0, 0}, {2, 1});
    file.close_segment();
    file.set_transform(1, df::Transform2D::translate(3, 2));
    CHECK(ascii(rendered(file, small_view(6, 4))) == "......\n"
                                                     "...##.\n"
                                                     "......\n"
                                                     "......\n");
}

TEST_CASE("The window is mapped to the viewport: here scaled by 2 and moved by (1, 1)") {
    df::DisplayFile file;
    solid_bar(file, df::colors::red, {0, 0}, {1, 1});
    df::View view = small_view(6, 4);
    view.window = df::Box{0, 0, 2, 1};
    view.viewport = df::Box{1, 1, 5, 3};
    CHECK(ascii(rendered(file, view)) == "......\n"
                                         ".##...\n"
                                         ".##...\n"
                                         "......\n");
}

TEST_CASE("A window with ymin > ymax flips y: world y = 0 is the top row") {
    df::DisplayFile file;
    solid_bar(file, df::colors::red, {0, 0}, {3, 1});
    df::View view = small_view(4, 3);
    view.window = df::Box{0, 3, 4, 0};
    CHECK(ascii(rendered(file, view)) == "###.\n"
                                         "....\n"
                                         "....\n");
}

TEST_CASE("With clipping on nothing is drawn outside the viewport; off, the frame still holds") {
    df::DisplayFile file;
    file.move({-100.5, 2.5});
    file.line({100.5, 2.5});
    df::View view = small_view(8, 4);
    view.viewport = df::Box{2, 0, 6, 4};
    view.window = df::Box{2, 0, 6, 4};
    CHECK(ascii(rendered(file, view)) == "........\n"
                                         "..####..\n"
                                         "........\n"
                                         "........\n");
    view.clipping = df::Clipping::Off;
    CHECK(ascii(rendered(file, view)) == "........\n"
                                         "########\n"
                                         "........\n"
                                         "........\n");
}

TEST_CASE("A polygon clipped by the window is filled right and outlined without the window's "
          "edges") {
    // A U shape whose bottom sticks out below the viewport: the clipped outline must not draw
    // along the viewport's bottom edge.
    df::DisplayFile file;
    file.set_fill(df::FillStyle::Hollow, df::colors::white);
    const std::array<Point, 8> u{{{1.5, -3.5},
                                  {10.5, -3.5},
                                  {10.5, 6.5},
                                  {7.5, 6.5},
                                  {7.5, 2.5},
                                  {4.5, 2.5},
                                  {4.5, 6.5},
                                  {1.5, 6.5}}};
    file.polygon(u);
    df::View view = small_view(12, 8);
    view.viewport = df::Box{0, 1, 12, 8};
    view.window = view.viewport;
    CHECK(ascii(rendered(file, view)) == "............\n"
                                         ".####..####.\n"
                                         ".#..#..#..#.\n"
                                         ".#..#..#..#.\n"
                                         ".#..#..#..#.\n"
                                         ".#..####..#.\n"
                                         ".#........#.\n"
                                         "............\n");
    // Solid: filled, not outlined. Pixel centres on the left and top edges are inside, on the
    // right edge outside (the top-left rule), so the white outline shows only on the right.
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.polygon(u);
    CHECK(ascii(rendered(file, view), df::colors::black, {{red, 'r'}}) == "............\n"
                                                                          ".rrr#..rrr#.\n"
                                                                          ".rrr#..rrr#.\n"
                                                                          ".rrr#..rrr#.\n"
                                                                          ".rrr#..rrr#.\n"
                                                                          ".rrrrrrrrr#.\n"
                                                                          ".rrrrrrrrr#.\n"
                                                                          "............\n");
}

TEST_CASE("A line clipped by the window covers exactly the unclipped line's pixels inside it") {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-60, 120);
    for (int i = 0; i < 300; ++i) {
        df::DisplayFile file;
        file.move({u(rng), u(rng)});
        file.line({u(rng), u(rng)});
        df::View full = small_view(64, 64);
        full.clipping = df::Clipping::Off;
        df::View clipped = small_view(64, 64);
        clipped.viewport = df::Box{10, 12, 50, 40};
        clipped.window = clipped.viewport;
        const df::Framebuffer a = rendered(file, full);
        const df::Framebuffer b = rendered(file, clipped);
        CAPTURE(i);
        int differing = 0;
        for (int r = 0; r < 64; ++r) {
            for (int x = 0; x < 64; ++x) {
                const int y = 63 - r;
                const bool inside = x >= 10 && x < 50 && y >= 12 && y < 40;
                differing += b.at(x, r) != (inside ? a.at(x, r) : df::colors::black.argb);
            }
        }
        REQUIRE(differing == 0);
    }
}

TEST_CASE("A circle under a uniform scale is the exact midpoint circle of the scaled radius") {
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({10, 10}, 6);
    file.close_segment();
    file.set_transform(1, df::Transform2D::scale(2, 2));
    const df::Framebuffer a = rendered(file, small_view(40, 40));
    df::Framebuffer b(40, 40);
    df::raster::Canvas canvas(b.view());
    df::raster::stroke_circle(canvas, 20, 20, 12, df::colors::white);
    CHECK(a == b);
}

TEST_CASE("A circle under rotation with unequal scales is flattened within a pixel") {
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({0, 0}, 20);
    file.close_segment();
    const df::Transform2D t = df::Transform2D::scale(2, 1)
                                  .then(df::Transform2D::rotate(30))
                                  .then(df::Transform2D::translate(60, 40));
    file.set_transform(1, t);
    const df::Framebuffer fb = rendered(file, small_view(120, 80));
    const df::Transform2D back = *t.inverse();
    int lit = 0;
    for (int r = 0; r < 80; ++r) {
        for (int x = 0; x < 120; ++x) {
            if (fb.at(x, r) == df::colors::black.argb) {
                continue;
            }
            ++lit;
            // The pixel centre, taken back to the circle's own space, lies within about a
            // pixel of radius 20 (a device pixel is at most 1 unit there: the scales are ≥ 1).
            const Point p = back.apply({x + 0.5, (79 - r) + 0.5});
            CHECK(std::fabs(std::hypot(p.x, p.y) - 20.0) <= 1.3);
        }
    }
    CHECK(lit > 150);
}

TEST_CASE("Flood fill acts on the picture as it stands at its place in the drawing order") {
    df::DisplayFile file;
    file.create_segment(1);
    file.rect({0.5, 0.5}, {5.5, 4.5});
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.flood_fill({2, 2});
    file.close_segment();
    CHECK(ascii(rendered(file, small_view(7, 5)), df::colors::black, {{red, 'r'}}) == "######.\n"
                                                                                      "#rrrr#.\n"
                                                                                      "#rrrr#.\n"
                                                                                      "#rrrr#.\n"
                                                                                      "######.\n");
}

TEST_CASE("A highlighted segment is framed by a dashed rectangle around its bounds") {
    df::DisplayFile file;
    file.create_segment(1);
    solid_bar(file, df::colors::red, {10, 10}, {14, 14});
    file.close_segment();
    const df::Framebuffer plain = rendered(file, small_view(30, 30));
    file.set_highlighting(1, df::Highlighting::On);
    const df::Framebuffer highlighted = rendered(file, small_view(30, 30));
    CHECK_FALSE(plain == highlighted);
    int frame_pixels = 0;
    for (int r = 0; r < 30; ++r) {
        for (int x = 0; x < 30; ++x) {
            if (highlighted.at(x, r) == df::colors::light_magenta.argb) {
                ++frame_pixels;
                CHECK(plain.at(x, r) == df::colors::black.argb);
            }
        }
    }
    CHECK(frame_pixels > 10);
}

TEST_CASE("Random hostile display files never write outside the target") {
    std::mt19937_64 rng(20261213);
    const double huge[] = {1e12, -1e12, 1e300, -1e300, 3e9, -3e9, 0.0, 5.0, 2147483648.0};
    auto coordinate = [&]() {
        return rng() % 3 == 0 ? huge[rng() % 9] : static_cast<double>(rng() % 200) - 60.0;
    };
    constexpr int width = 64;
    constexpr int height = 48;
    constexpr int guard = 16;
    constexpr std::uint32_t guard_value = 0xDEADBEEFu;
    for (int i = 0; i < 300; ++i) {
        df::DisplayFile file;
        for (int k = 0; k < 12; ++k) {
            const Point a{coordinate(), coordinate()};
            const Point b{coordinate(), coordinate()};
            const Point c{coordinate(), coordinate()};
            const std::array<Point, 3> tri{{a, b, c}};
            switch (rng() % 12) {
            case 0:
                file.line(a);
                break;
            case 1:
                file.polygon(tri);
                break;
            case 2:
                file.circle(a, std::fabs(b.x));
                break;
            case 3:
                file.fill_ellipse(a, std::fabs(b.x), std::fabs(b.y));
                break;
            case 4:
                file.pie_slice(a, std::fabs(b.x), b.y, c.x);
                break;
            case 5:
                file.text(a, "hostile");
                break;
            case 6:
                file.bezier(tri);
                break;
            case 7:
                file.bar(a, b);
                break;
            case 8:
                file.flood_fill(a);
                break;
            case 9:
                file.set_line_width(1 + static_cast<std::uint32_t>(rng() % 9));
                break;
            case 10:
                file.mark(a);
                break;
            default:
                file.arc(a, std::fabs(b.x), b.y, c.x);
                break;
            }
        }
        df::View view = small_view(width, height);
        if (rng() % 2) {
            view.clipping = df::Clipping::Off;
        }
        if (rng() % 2) {
            view.window = df::Box{coordinate(), coordinate(), coordinate(), coordinate()};
        }
        std::vector<std::uint32_t> memory((width + 2 * guard) * (height + 2 * guard), guard_value);
        const std::ptrdiff_t stride = width + 2 * guard;
        df::PixelView target{memory.data() + guard * stride + guard, width, height, stride};
        df::render(file, view, target);
        CAPTURE(i);
        int overwritten = 0;
        for (int r = 0; r < height + 2 * guard; ++r) {
            for (int x = 0; x < width + 2 * guard; ++x) {
                const bool inside =
                    r >= guard && r < guard + height && x >= guard && x < guard + width;
                overwritten +=
                    !inside && memory[static_cast<std::size_t>(r * stride + x)] != guard_value;
            }
        }
        REQUIRE(overwritten == 0);
    }
}

TEST_CASE("render into a target smaller than the view draws the top-left part") {
    df::DisplayFile file;
    solid_bar(file, df::colors::red, {0, 0}, {8, 8});
    std::vector<std::uint32_t> memory(4 * 4, 0);
    df::PixelView target{memory.data(), 4, 4, 4};
    df::render(file, small_view(8, 8), target);
    for (std::uint32_t p : memory) {
        CHECK((p == red || p == df::colors::black.argb));
    }
}
