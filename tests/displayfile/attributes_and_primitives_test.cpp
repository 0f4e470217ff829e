// Attribute binding (an attribute is recorded only where it changes the segment's state, each
// segment starts from the defaults) and the validation of primitive operands.
#include "display_file_checks.hpp"

#include <df/display_file.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using df::ErrorCode;
using df::Point;
using df_test::flat_instructions;
using df_test::require_fails_unchanged;
using Lines = std::vector<std::string>;

TEST_CASE("An attribute equal to the segment's current state records nothing") {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_color(df::colors::white); // the default: nothing
    file.set_line_width(1);
    file.set_fill(df::FillStyle::Solid, df::colors::white);
    file.set_line_style(df::LineStyle::Solid);
    file.set_marker(df::MarkerType::Star);
    file.set_pick_id(0);
    file.set_text_size(1);
    file.set_text_direction(df::TextDirection::Horizontal);
    file.set_line_algorithm(df::LineAlgorithm::Bresenham);
    CHECK(file.segment(1)->size == 0);
    file.set_color(df::colors::red);
    file.set_color(df::colors::red);
    file.line({1, 1});
    file.set_color(df::colors::red);
    CHECK(flat_instructions(file) == Lines{"color red", "line 1 1"});
}

TEST_CASE("Every segment starts from the default attribute state") {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_color(df::colors::red);
    file.set_line_width(3);
    file.line({1, 1});
    file.close_segment();
    CHECK(file.current_attributes() == df::AttributeState{});
    file.create_segment(2);
    CHECK(file.current_attributes() == df::AttributeState{});
    file.set_color(df::colors::red); // differs from 2's state (white): recorded again
    file.line({2, 2});
    file.close_segment();
    CHECK(flat_instructions(file) ==
          Lines{"color red", "linewidth 3", "line 1 1", "color red", "line 2 2"});
}

TEST_CASE("Each attribute records its instruction with its operands") {
    df::DisplayFile file;
    file.set_line_style(df::LineStyle::Pattern, 0xF0F0);
    file.set_line_style(df::LineStyle::Dashed, 0x1234); // the pattern is ignored but for Pattern
    file.set_fill(df::FillStyle::Pattern, df::Color{0xFF123456u}, 0x8142241818244281ull);
    file.set_fill(df::FillStyle::Hatch, df::colors::blue, 77);
    file.set_line_algorithm(df::LineAlgorithm::Dda);
    file.set_text_size(2);
    file.set_text_direction(df::TextDirection::Vertical);
    file.set_marker(df::MarkerType::Cross);
    file.set_pick_id(12);
    file.set_color(df::Color{0x80FF0000u});
    CHECK(flat_instructions(file) ==
          Lines{"linestyle pattern 0xF0F0", "linestyle dashed",
                "fill pattern 0x8142241818244281 #123456", "fill hatch blue", "linealgo dda",
                "textsize 2", "textdir vertical", "marker cross", "pickid 12", "color #ff000080"});
    const df::AttributeState& s = file.current_attributes();
    CHECK(s.fill_pattern == 0); // not a Pattern fill
    CHECK(s.line_pattern == 0xFFFF);
    CHECK(s.pick_id == 12);
}

TEST_CASE("Each primitive records one instruction with its operands") {
    df::DisplayFile file;
    const std::array<Point, 3> tri{{{0, 0}, {4, 0}, {2, 3}}};
    file.move({1, 2});
    file.line({3, 4});
    file.point({5, 6});
    file.polyline(std::span(tri).first(2));
    file.polygon(tri);
    file.rect({0, 0}, {2, 2});
    file.bar({1, 1}, {3, 3});
    file.circle({5, 5}, 2);
    file.fill_circle({5, 5}, 2.5);
    file.ellipse({1, 1}, 3, 2);
    file.fill_ellipse({1, 1}, 3, 2);
    file.arc({0, 0}, 5, 0, 90);
    file.elliptical_arc({0, 0}, 5, 3, 45, 270);
    file.pie_slice({0, 0}, 5, 10, 20);
    file.sector({0, 0}, 5, 4, 30, 60);
    file.bezier(tri);
    file.bspline(3, tri);
    file.hermite({0, 0}, {1, 1}, {2, 0}, {0, 2});
    file.text({10, 20}, "say \"hi\"");
    file.mark({3, 3});
    file.flood_fill({4, 4});
    file.boundary_fill({5, 5}, df::colors::yellow);
    CHECK(flat_instructions(file) == Lines{"move 1 2",
                                           "line 3 4",
                                           "point 5 6",
                                           "polyline 0 0 4 0",
                                           "polygon 0 0 4 0 2 3",
                                           "rect 0 0 2 2",
                                           "bar 1 1 3 3",
                                           "circle 5 5 2",
                                           "fillcircle 5 5 2.5",
                                           "ellipse 1 1 3 2",
                                           "fillellipse 1 1 3 2",
                                           "arc 0 0 5 0 90",
                                           "ellarc 0 0 5 3 45 270",
                                           "pieslice 0 0 5 10 20",
                                           "sector 0 0 5 4 30 60",
                                           "bezier 0 0 4 0 2 3",
                                           "bspline 3 0 0 4 0 2 3",
                                           "hermite 0 0 1 1 2 0 0 2",
                                           "text 10 20 \"say \\\"hi\\\"\"",
                                           "mark 3 3",
                                           "floodfill 4 4",
                                           "boundaryfill 5 5 yellow"});
}

TEST_CASE("A non-finite coordinate fails with InvalidCoordinate and records nothing") {
    const double nan = std::nan("");
    const double inf = std::numeric_limits<double>::infinity();
    df::DisplayFile file;
    file.create_segment(1);
    file.line({1, 1});
    const std::string message = "Coordinate is not a finite number";
    const auto code = ErrorCode::InvalidCoordinate;
    const std::array<Point, 3> bad_tri{{{0, 0}, {nan, 0}, {2, 3}}};
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.move({nan, 0});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.line({0, inf});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.point({-inf, 0});
        },
        code, message);
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.polygon(bad_tri); }, code, message);
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.polyline(bad_tri); }, code, message);
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.bezier(bad_tri); }, code, message);
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.bspline(2, bad_tri); }, code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.rect({0, 0}, {nan, 1});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.bar({0, 0}, {1, inf});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.circle({0, 0}, inf);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.fill_circle({nan, 0}, 1);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.ellipse({0, 0}, 1, nan);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.fill_ellipse({0, 0}, nan, 1);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.arc({0, 0}, 1, 0, inf);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.elliptical_arc({0, 0}, 1, 1, nan, 0);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.pie_slice({0, 0}, 1, 0, nan);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.sector({0, 0}, 1, 1, inf, 0);
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.hermite({0, 0}, {1, 1}, {nan, 0}, {0, 0});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.text({nan, 0}, "x");
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.mark({0, nan});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.flood_fill({inf, 0});
        },
        code, message);
    require_fails_unchanged(
        file,
        [&](df::DisplayFile& f) {
            f.boundary_fill({0, inf}, df::colors::red);
        },
        code, message);
}

TEST_CASE("Out-of-range operands fail with InvalidArgument and record nothing") {
    df::DisplayFile file;
    file.line({1, 1});
    const std::array<Point, 3> tri{{{0, 0}, {4, 0}, {2, 3}}};
    const auto code = ErrorCode::InvalidArgument;
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_line_width(0); }, code,
        "Line width must be at least 1");
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_text_size(0); }, code, "Text size must be at least 1");
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.polygon(std::span(tri).first(2)); }, code,
        "polygon needs at least 3 points");
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.polyline(std::span(tri).first(1)); }, code,
        "polyline needs at least 2 points");
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.bezier(std::span(tri).first(1)); }, code,
        "bezier needs at least 2 points");
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.bspline(4, tri); }, code,
        "bspline order must be between 2 and the number of control points");
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.bspline(1, tri); }, code,
        "bspline order must be between 2 and the number of control points");
    require_fails_unchanged(
        file,
        [](df::DisplayFile& f) {
            f.circle({0, 0}, -1);
        },
        code, "Radius must not be negative");
    require_fails_unchanged(
        file,
        [](df::DisplayFile& f) {
            f.ellipse({0, 0}, 1, -2);
        },
        code, "Radius must not be negative");
}

TEST_CASE("Limits fail with LimitExceeded and record nothing") {
    df::Limits limits;
    limits.max_instructions = 3;
    limits.max_points_per_primitive = 4;
    limits.max_text_length = 5;
    df::DisplayFile file(limits);
    file.line({1, 1});
    const std::array<Point, 5> five{{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}};
    require_fails_unchanged(
        file, [&](df::DisplayFile& f) { f.polyline(five); }, ErrorCode::LimitExceeded,
        "polyline has more than 4 points");
    require_fails_unchanged(
        file,
        [](df::DisplayFile& f) {
            f.text({0, 0}, "123456");
        },
        ErrorCode::LimitExceeded, "Text is longer than 5 bytes");
    file.line({2, 2});
    file.line({3, 3});
    require_fails_unchanged(
        file,
        [](df::DisplayFile& f) {
            f.line({4, 4});
        },
        ErrorCode::LimitExceeded, "Display file is full (3 instructions)");
}

TEST_CASE("Pool operands survive deleting the segments before them") {
    df::DisplayFile file;
    const std::array<Point, 3> a{{{0, 0}, {1, 0}, {0, 1}}};
    const std::array<Point, 4> b{{{5, 5}, {6, 5}, {6, 6}, {5, 6}}};
    file.create_segment(1);
    file.polygon(a);
    file.text({0, 0}, "first");
    file.close_segment();
    file.create_segment(2);
    file.polygon(b);
    file.text({1, 1}, "second");
    file.close_segment();
    file.delete_segment(1);
    CHECK(flat_instructions(file) == Lines{"polygon 5 5 6 5 6 6 5 6", "text 1 1 \"second\""});
}
