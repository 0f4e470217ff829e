// Tests of polymarkers: each shape as pixel art, one write per pixel, clipping at the edges.
#include "raster/marker.hpp"

#include <catch2/catch.hpp>

#include <climits>
#include <string>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::MarkerType;
using df::raster::Canvas;
using df::raster::DeviceBox;
using df::raster::draw_marker;

namespace {

constexpr Color background = df::colors::black;
constexpr Color ink = df::colors::yellow;

std::string art(const Framebuffer& framebuffer) {
    std::string out;
    for (int r = 0; r < framebuffer.height(); ++r) {
        for (int x = 0; x < framebuffer.width(); ++x) {
            out += framebuffer.at(x, r) == background.argb ? '.' : '#';
        }
        out += '\n';
    }
    return out;
}

// A marker centred on (4, 4) of a 9x9 canvas.
std::string marker_art(MarkerType type) {
    Framebuffer framebuffer(9, 9, background);
    Canvas canvas(framebuffer.view());
    draw_marker(canvas, 4, 4, type, ink);
    return art(framebuffer);
}

struct Shape {
    MarkerType type;
    std::vector<std::string> rows; // 7 rows, top first, around the centre
};

const std::vector<Shape>& shapes() {
    static const std::vector<Shape> all{
        {MarkerType::Dot,
         {".......", ".......", ".......", "...#...", ".......", ".......", "......."}},
        {MarkerType::Plus,
         {"...#...", "...#...", "...#...", "#######", "...#...", "...#...", "...#..."}},
        {MarkerType::Star,
         {"#..#..#", ".#.#.#.", "..###..", "#######", "..###..", ".#.#.#.", "#..#..#"}},
        {MarkerType::Circle,
         {"..###..", ".#...#.", "#.....#", "#.....#", "#.....#", ".#...#.", "..###.."}},
        {MarkerType::Cross,
         {"#.....#", ".#...#.", "..#.#..", "...#...", "..#.#..", ".#...#.", "#.....#"}},
    };
    return all;
}

} // namespace

TEST_CASE("A dot marker is its centre pixel", "[marker]") {
    CHECK(marker_art(MarkerType::Dot) == ".........\n"
                                         ".........\n"
                                         ".........\n"
                                         ".........\n"
                                         "....#....\n"
                                         ".........\n"
                                         ".........\n"
                                         ".........\n"
                                         ".........\n");
}

TEST_CASE("A plus marker is 7 pixels across and 7 down through the centre", "[marker]") {
    CHECK(marker_art(MarkerType::Plus) == ".........\n"
                                          "....#....\n"
                                          "....#....\n"
                                          "....#....\n"
                                          ".#######.\n"
                                          "....#....\n"
                                          "....#....\n"
                                          "....#....\n"
                                          ".........\n");
}

TEST_CASE("A star marker is a plus and a cross together", "[marker]") {
    CHECK(marker_art(MarkerType::Star) == ".........\n"
                                          ".#..#..#.\n"
                                          "..#.#.#..\n"
                                          "...###...\n"
                                          ".#######.\n"
                                          "...###...\n"
                                          "..#.#.#..\n"
                                          ".#..#..#.\n"
                                          ".........\n");
}

TEST_CASE("A circle marker is the midpoint circle of radius 3", "[marker]") {
    CHECK(marker_art(MarkerType::Circle) == ".........\n"
                                            "...###...\n"
                                            "..#...#..\n"
                                            ".#.....#.\n"
                                            ".#.....#.\n"
                                            ".#.....#.\n"
                                            "..#...#..\n"
                                            "...###...\n"
                                            ".........\n");
}

TEST_CASE("A cross marker is the two 7-pixel diagonals", "[marker]") {
    CHECK(marker_art(MarkerType::Cross) == ".........\n"
                                           ".#.....#.\n"
                                           "..#...#..\n"
                                           "...#.#...\n"
                                           "....#....\n"
                                           "...#.#...\n"
                                           "..#...#..\n"
                                           ".#.....#.\n"
                                           ".........\n");
}

TEST_CASE("A translucent marker blends each of its pixels exactly once", "[marker]") {
    const Color translucent = Color::rgba(0, 200, 255, 100);
    const std::uint32_t once = df::raster::blend_over(background.argb, translucent.argb);
    for (const Shape& shape : shapes()) {
        CAPTURE(static_cast<int>(shape.type));
        Framebuffer framebuffer(9, 9, background);
        Canvas canvas(framebuffer.view());
        draw_marker(canvas, 4, 4, shape.type, translucent);
        for (int r = 0; r < 9; ++r) {
            for (int x = 0; x < 9; ++x) {
                const bool in_shape =
                    r >= 1 && r <= 7 && x >= 1 && x <= 7 &&
                    shape.rows[static_cast<std::size_t>(r - 1)][static_cast<std::size_t>(x - 1)] ==
                        '#';
                CAPTURE(x, r);
                CHECK(framebuffer.at(x, r) == (in_shape ? once : background.argb));
            }
        }
    }
}

TEST_CASE("Markers at and beyond the canvas edges are clipped per pixel", "[marker]") {
    const int width = 12;
    const int height = 10;
    const DeviceBox clips[] = {{0, 0, width - 1, height - 1}, {2, 1, 8, 7}};
    for (const DeviceBox& clip : clips) {
        for (const Shape& shape : shapes()) {
            for (int cy = -4; cy <= height + 3; ++cy) {
                for (int cx = -4; cx <= width + 3; ++cx) {
                    CAPTURE(static_cast<int>(shape.type), cx, cy, clip.x0, clip.y0);
                    Framebuffer actual(width, height, background);
                    Canvas canvas(actual.view(), clip);
                    draw_marker(canvas, cx, cy, shape.type, ink);
                    // The reference: each '#' of the shape, plotted when inside the clip box.
                    Framebuffer expected(width, height, background);
                    for (int r = 0; r < 7; ++r) {
                        for (int c = 0; c < 7; ++c) {
                            const int px = cx - 3 + c;
                            const int py = cy + 3 - r;
                            if (shape.rows[static_cast<std::size_t>(r)]
                                          [static_cast<std::size_t>(c)] == '#' &&
                                clip.contains(px, py)) {
                                expected.view().at(px, height - 1 - py) = ink.argb;
                            }
                        }
                    }
                    CHECK(art(actual) == art(expected));
                }
            }
        }
    }
}

TEST_CASE("Markers centred at extreme coordinates write nothing outside the canvas", "[marker]") {
    const int positions[] = {INT_MIN, INT_MIN + 2, -4, 0, 5, INT_MAX - 2, INT_MAX};
    for (const Shape& shape : shapes()) {
        for (const int x : positions) {
            for (const int y : positions) {
                CAPTURE(static_cast<int>(shape.type), x, y);
                Framebuffer framebuffer(6, 6, background);
                Canvas canvas(framebuffer.view());
                draw_marker(canvas, x, y, shape.type, ink);
                const bool far = x < -4 || x > 9 || y < -4 || y > 9;
                if (far) {
                    CHECK(art(framebuffer) == art(Framebuffer(6, 6, background)));
                }
            }
        }
    }
}
