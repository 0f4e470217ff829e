// Golden PNGs of whole scenes through the whole pipeline, one per primitive family and
// attribute, compared exactly (tests/golden/scenes/). Regenerate on purpose with
// UPDATE_GOLDEN=1 (see tests/golden/README.md).
#include "golden.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using df::Point;

namespace {

df::View scene_view() {
    df::View view;
    view.width = 320;
    view.height = 240;
    return view;
}

void check_scene(const std::string& name, const df::DisplayFile& file,
                 const df::View& view = scene_view()) {
    df::Framebuffer fb;
    df::render(file, view, fb);
    df::test::check_golden("scenes/" + name, fb);
}

} // namespace

TEST_CASE("Golden: lines in every slope, style, width and algorithm") {
    df::DisplayFile file;
    const df::LineStyle styles[] = {df::LineStyle::Solid, df::LineStyle::Dotted,
                                    df::LineStyle::Dashed, df::LineStyle::Center};
    // Four quadrants around (80, 120): a fan of lines in every octant, one style per quadrant.
    for (int i = 0; i < 24; ++i) {
        const double angle = i * 15.0 * std::numbers::pi / 180.0;
        file.set_line_style(styles[(i / 6) % 4]);
        file.set_color(df::bgi_palette[9 + i % 7].color);
        file.move({80, 120});
        file.line({80 + 70 * std::cos(angle), 120 + 70 * std::sin(angle)});
    }
    file.set_line_style(df::LineStyle::Pattern, 0xF0F0);
    file.set_color(df::colors::white);
    const std::array<Point, 5> zigzag{{{170, 20}, {200, 80}, {230, 20}, {260, 80}, {290, 20}}};
    file.polyline(zigzag);
    file.set_line_style(df::LineStyle::Solid);
    for (std::uint32_t w = 1; w <= 5; ++w) {
        file.set_line_width(w);
        file.move({170, 100 + 20.0 * w});
        file.line({300, 130 + 20.0 * w});
    }
    file.set_line_width(1);
    file.set_line_algorithm(df::LineAlgorithm::Dda);
    file.set_color(df::colors::yellow);
    file.move({170, 225});
    file.line({310, 232});
    check_scene("lines", file);
}

TEST_CASE("Golden: circles, ellipses, arcs, pie slices and sectors") {
    df::DisplayFile file;
    file.set_color(df::colors::white);
    file.circle({60, 180}, 40);
    file.circle({60, 180}, 1);
    file.set_color(df::colors::light_green);
    file.ellipse({160, 180}, 50, 25);
    file.set_color(df::colors::yellow);
    file.arc({260, 180}, 40, 30, 300);
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.set_color(df::colors::white);
    file.fill_circle({60, 70}, 35);
    file.set_fill(df::FillStyle::Hatch, df::colors::cyan);
    file.fill_ellipse({160, 70}, 45, 30);
    file.set_fill(df::FillStyle::Solid, df::colors::magenta);
    file.pie_slice({250, 60}, 40, 45, 135);
    file.set_fill(df::FillStyle::LtSlash, df::colors::light_blue);
    file.sector({260, 90}, 50, 25, 200, 340);
    file.set_color(df::colors::light_red);
    file.set_line_width(3);
    file.elliptical_arc({160, 120}, 60, 15, 0, 180);
    check_scene("conics", file);
}

TEST_CASE("Golden: polygon fill styles, concave and self-intersecting polygons") {
    df::DisplayFile file;
    const df::FillStyle styles[] = {
        df::FillStyle::Hollow,   df::FillStyle::Empty,      df::FillStyle::Solid,
        df::FillStyle::Line,     df::FillStyle::LtSlash,    df::FillStyle::Slash,
        df::FillStyle::BkSlash,  df::FillStyle::LtBkSlash,  df::FillStyle::Hatch,
        df::FillStyle::XHatch,   df::FillStyle::Interleave, df::FillStyle::WideDot,
        df::FillStyle::CloseDot, df::FillStyle::Pattern};
    for (int i = 0; i < 14; ++i) {
        const double x = 10 + (i % 7) * 44.0;
        const double y = 190 - (i / 7) * 50.0;
        file.set_fill(styles[i], df::bgi_palette[1 + i % 14].color, 0x183C7EFFFF7E3C18ull);
        file.set_color(df::colors::white);
        file.bar({x, y}, {x + 36, y + 40});
        file.rect({x, y}, {x + 36, y + 40});
    }
    file.set_fill(df::FillStyle::Solid, df::colors::light_green);
    const std::array<Point, 8> concave{
        {{20, 20}, {120, 20}, {120, 110}, {90, 110}, {90, 50}, {50, 50}, {50, 110}, {20, 110}}};
    file.polygon(concave);
    file.set_fill(df::FillStyle::XHatch, df::colors::yellow);
    std::vector<Point> star;
    for (int k = 0; k < 5; ++k) {
        const double a = (90 + k * 144) * std::numbers::pi / 180.0;
        star.push_back({220 + 70 * std::cos(a), 65 + 50 * std::sin(a)});
    }
    file.polygon(star);
    check_scene("fills", file);
}

TEST_CASE("Golden: Bezier, B-spline and Hermite curves with their control polygons") {
    df::DisplayFile file;
    const std::array<Point, 5> control{{{20, 20}, {60, 200}, {160, 220}, {200, 40}, {300, 120}}};
    file.set_color(df::colors::dark_gray);
    file.set_line_style(df::LineStyle::Dotted);
    file.polyline(control);
    file.set_line_style(df::LineStyle::Solid);
    file.set_color(df::colors::yellow);
    file.bezier(control);
    file.set_color(df::colors::light_cyan);
    file.bspline(3, control);
    file.set_color(df::colors::light_red);
    file.bspline(2, std::span(control).subspan(2));
    file.set_color(df::colors::light_green);
    file.hermite({20, 120}, {300, 20}, {300, 300}, {0, -300});
    file.set_marker(df::MarkerType::Circle);
    file.set_color(df::colors::white);
    for (const Point& p : control) {
        file.mark(p);
    }
    check_scene("curves", file);
}

TEST_CASE("Golden: text in sizes and directions, and every marker") {
    df::DisplayFile file;
    file.set_color(df::colors::white);
    file.text({8, 232}, "The quick brown fox");
    file.set_text_size(2);
    file.set_color(df::colors::yellow);
    file.text({8, 210}, "jumps over");
    file.set_text_size(3);
    file.set_color(df::colors::light_green);
    file.text({8, 180}, "the dog!");
    file.set_text_size(2);
    file.set_text_direction(df::TextDirection::Vertical);
    file.set_color(df::colors::light_cyan);
    file.text({290, 40}, "UPWARD");
    file.set_text_direction(df::TextDirection::Horizontal);
    file.set_text_size(1);
    const df::MarkerType markers[] = {df::MarkerType::Dot, df::MarkerType::Plus,
                                      df::MarkerType::Star, df::MarkerType::Circle,
                                      df::MarkerType::Cross};
    for (int i = 0; i < 5; ++i) {
        file.set_marker(markers[i]);
        file.set_color(df::bgi_palette[10 + i].color);
        file.mark({30 + 40.0 * i, 60});
    }
    file.set_color(df::Color{0x80FFFFFFu}); // translucent
    file.set_text_size(4);
    file.text({8, 120}, "alpha");
    check_scene("text-markers", file);
}

TEST_CASE("Golden: flood fill and boundary fill over drawn outlines") {
    df::DisplayFile file;
    file.set_color(df::colors::white);
    file.circle({80, 120}, 60);
    file.set_color(df::colors::light_red);
    file.rect({50, 90}, {110, 150});
    file.set_fill(df::FillStyle::Solid, df::colors::blue);
    file.flood_fill({80, 120});
    file.set_fill(df::FillStyle::Hatch, df::colors::yellow);
    file.flood_fill({80, 70});
    file.set_color(df::colors::light_green);
    const std::array<Point, 6> hexagon{
        {{200, 60}, {260, 60}, {290, 120}, {260, 180}, {200, 180}, {170, 120}}};
    file.set_fill(df::FillStyle::Hollow, df::colors::white);
    file.polygon(hexagon);
    file.set_color(df::colors::white);
    file.move({230, 60});
    file.line({230, 180});
    file.set_fill(df::FillStyle::Solid, df::colors::magenta);
    file.boundary_fill({210, 120}, df::colors::light_green);
    check_scene("floods", file);
}

TEST_CASE("Golden: one object translated, rotated about a point, scaled, reflected, sheared") {
    df::DisplayFile file;
    const auto house = [&](df::SegmentName name, df::Color color) {
        file.create_segment(name);
        file.set_color(color);
        file.set_fill(df::FillStyle::Hollow, color);
        const std::array<Point, 5> outline{{{0, 0}, {40, 0}, {40, 30}, {20, 50}, {0, 30}}};
        file.polygon(outline);
        file.close_segment();
    };
    house(1, df::colors::white);
    file.set_transform(1, df::Transform2D::translate(20, 170));
    house(2, df::colors::yellow);
    file.set_transform(2, df::Transform2D::translate(120, 170).then(
                              df::Transform2D::rotate_about(30, {140, 170})));
    house(3, df::colors::light_green);
    file.set_transform(3,
                       df::Transform2D::scale(1.5, 0.7).then(df::Transform2D::translate(210, 170)));
    house(4, df::colors::light_cyan);
    file.set_transform(4, df::Transform2D::translate(20, 40)
                              .then(df::Transform2D::reflect_x_axis())
                              .then(df::Transform2D::translate(0, 150)));
    house(5, df::colors::light_magenta);
    file.set_transform(5, df::Transform2D::shear(0.8, 0).then(df::Transform2D::translate(120, 40)));
    house(6, df::colors::light_red);
    file.set_transform(6, df::Transform2D::rotate(-20)
                              .then(df::Transform2D::scale(1, 1.6))
                              .then(df::Transform2D::translate(230, 40)));
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.create_segment(7);
    file.fill_ellipse({0, 0}, 12, 6);
    file.close_segment();
    file.set_transform(7, df::Transform2D::rotate(35).then(df::Transform2D::translate(290, 200)));
    check_scene("transforms", file);
}

TEST_CASE("Golden: window to viewport with clipping on and off and a flipped window") {
    df::DisplayFile file;
    file.set_color(df::colors::white);
    file.set_fill(df::FillStyle::Hatch, df::colors::cyan);
    const std::array<Point, 4> kite{{{-20, 50}, {60, -30}, {140, 50}, {60, 130}}};
    file.polygon(kite);
    file.set_color(df::colors::yellow);
    file.circle({60, 50}, 70);
    file.move({-50, -50});
    file.line({170, 150});
    file.set_color(df::colors::light_green);
    file.text({0, 100}, "y-down?");
    df::View view = scene_view();
    view.window = df::Box{0, 0, 120, 100};
    view.viewport = df::Box{20, 20, 140, 120};
    check_scene("viewing-clip-on", file, view);
    view.clipping = df::Clipping::Off;
    check_scene("viewing-clip-off", file, view);
    view.clipping = df::Clipping::On;
    view.window = df::Box{0, 100, 120, 0}; // ymin > ymax: y grows downward
    view.viewport = df::Box{160, 20, 300, 220};
    check_scene("viewing-flipped", file, view);
}

TEST_CASE("Golden: priorities, highlighting, invisibility and translucent colors") {
    df::DisplayFile file;
    const df::Color colors[] = {df::Color{0xC0FF0000u}, df::Color{0xC000FF00u},
                                df::Color{0xC00000FFu}};
    for (int i = 0; i < 3; ++i) {
        file.create_segment(i + 1);
        file.set_fill(df::FillStyle::Solid, colors[i]);
        file.fill_circle({120 + 40.0 * i, 120 + 20.0 * (i % 2)}, 60);
        file.close_segment();
    }
    file.set_priority(1, 1.0);
    file.set_highlighting(2, df::Highlighting::On);
    file.create_segment(4);
    file.set_fill(df::FillStyle::Solid, df::colors::white);
    file.bar({0, 0}, {320, 240});
    file.close_segment();
    file.set_visibility(4, df::Visibility::Invisible);
    check_scene("segments", file);
}
