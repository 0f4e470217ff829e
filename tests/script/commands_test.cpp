// Each script command does what the same call of the C++ API does: one test per command family,
// comparing the script's display file with one built through the API.
#include "script_checks.hpp"

#include <df/display_file.hpp>
#include <df/names.hpp>
#include <df/print.hpp>

#include <array>
#include <cmath>

using df::Point;
using df_test::load_body;

namespace {

void require_same(const df::DisplayFile& from_script, const df::DisplayFile& expected) {
    INFO("script:\n"
         << df::format_segment_table(from_script) << "expected:\n"
         << df::format_segment_table(expected));
    REQUIRE(from_script == expected);
}

} // namespace

TEST_CASE("An empty script after the header is the default scene") {
    const df::Scene scene = load_body("");
    CHECK(scene.file == df::DisplayFile{});
    CHECK(scene.view == df::View{});
    CHECK(scene.timeline.empty());
    CHECK(scene.frames.empty());
    CHECK(scene.fps == 30.0);
    CHECK(scene.frame_count() == 1);
}

TEST_CASE("Comments, blank lines, tabs, CRLF line ends and a byte order mark are ignored") {
    const df::Scene scene = df::load_scene("\xEF\xBB\xBF# a scene\r\n\r\n  dfs 1 # version\r\n"
                                           "\tcreate\t1   # the house\r\nline 1 2#no space\r\n"
                                           "close\r\n",
                                           "t.dfs");
    df::DisplayFile expected;
    expected.create_segment(1);
    expected.line({1, 2});
    expected.close_segment();
    require_same(scene.file, expected);
}

TEST_CASE("Frame and view commands set the view") {
    const df::Scene scene = load_body("size 320 200\nbackground #102030\nwindow -1 -2 3 4.5\n"
                                      "viewport 10 20 300 180\nclip off\n");
    df::View expected;
    expected.width = 320;
    expected.height = 200;
    expected.background = df::Color{0xFF102030u};
    expected.window = df::Box{-1, -2, 3, 4.5};
    expected.viewport = df::Box{10, 20, 300, 180};
    expected.clipping = df::Clipping::Off;
    CHECK(scene.view == expected);
    CHECK(load_body("clip off\nclip on\n").view.clipping == df::Clipping::On);
    CHECK(load_body("background lightcyan\n").view.background == df::colors::light_cyan);
    CHECK(load_body("background #11223380\n").view.background == df::Color{0x80112233u});
}

TEST_CASE("Segment operations: create, close, delete, rename, newframe") {
    const df::Scene scene = load_body("create 1\npoint 1 1\nclose\ncreate 2\npoint 2 2\nclose\n"
                                      "create 3\npoint 3 3\nclose\ndelete 2\nrename 3 7\n"
                                      "point 9 9\nnewframe\npoint 8 8\ncreate 4\nmove 4 4\n");
    df::DisplayFile expected;
    for (int name : {1, 2, 3}) {
        expected.create_segment(name);
        expected.point({static_cast<double>(name), static_cast<double>(name)});
        expected.close_segment();
    }
    expected.delete_segment(2);
    expected.rename_segment(3, 7);
    expected.point({9, 9});
    expected.new_frame();
    expected.point({8, 8});
    expected.create_segment(4);
    expected.move({4, 4});
    require_same(scene.file, expected);
    CHECK(scene.file.open_segment() == 4);
}

TEST_CASE("Segment attributes: visible, highlight, priority, detectable") {
    const df::Scene scene = load_body("create 5\nclose\nvisible 5 off\nhighlight 5 on\n"
                                      "priority 5 0.75\ndetectable 5 on\n");
    const df::SegmentAttributes a = scene.file.segment(5)->attributes;
    CHECK(a.visibility == df::Visibility::Invisible);
    CHECK(a.highlighting == df::Highlighting::On);
    CHECK(a.priority == 0.75);
    CHECK(a.detectability == df::Detectability::Detectable);
    const df::Scene back = load_body("create 5\nclose\nvisible 5 off\nvisible 5 on\n"
                                     "highlight 5 on\nhighlight 5 off\ndetectable 5 on\n"
                                     "detectable 5 off\n");
    CHECK(back.file.segment(5)->attributes == df::SegmentAttributes{});
}

TEST_CASE("transform composes its ops left to right with the Transform2D builders") {
    using T = df::Transform2D;
    const auto transform_of = [](const std::string& ops) {
        return load_body("create 1\nclose\ntransform 1 " + ops + "\n")
            .file.segment(1)
            ->attributes.transform;
    };
    CHECK(transform_of("identity") == T::identity());
    CHECK(transform_of("translate 10 -5") == T::translate(10, -5));
    CHECK(transform_of("scale 2 3") == T::scale(2, 3));
    CHECK(transform_of("scale 2 3 about 10 20") == T::scale_about(2, 3, {10, 20}));
    CHECK(transform_of("rotate 30") == T::rotate(30));
    CHECK(transform_of("rotate 30 about 5 6") == T::rotate_about(30, {5, 6}));
    CHECK(transform_of("reflect x") == T::reflect_x_axis());
    CHECK(transform_of("reflect y") == T::reflect_y_axis());
    CHECK(transform_of("reflect origin") == T::reflect_origin());
    CHECK(transform_of("reflect diagonal") == T::reflect_diagonal());
    CHECK(transform_of("reflect line 1 -1 2") == *T::reflect_line(1, -1, 2));
    CHECK(transform_of("shear 0.5 0") == T::shear(0.5, 0));
    CHECK(transform_of("shear 0.5 0.25 ref 3 4") == T::shear(0.5, 0.25, {3, 4}));
    CHECK(transform_of("matrix 1 2 3 4 5 6") == T::matrix(1, 2, 3, 4, 5, 6));
    // Left to right: first translate, then rotate (the script's order is Transform2D::then's).
    const T composed = transform_of("translate 10 0 rotate 90 scale 2 2");
    CHECK(composed == T::translate(10, 0).then(T::rotate(90)).then(T::scale(2, 2)));
    CHECK(composed.apply({0, 0}) == Point{0, 20});
    CHECK(transform_of("translate 1 2 then rotate 90") == T::translate(1, 2).then(T::rotate(90)));
}

TEST_CASE("Attribute commands record the same attribute instructions as the API") {
    const df::Scene scene =
        load_body("color red\nlinestyle dotted\nlinestyle pattern 0xF0F0\nlinewidth 3\n"
                  "fill hatch #00ff00\nfill pattern 0xAA55AA55AA55AA55 blue\nfill hollow white\n"
                  "linealgo dda\ntextsize 2\ntextdir vertical\nmarker circle\npickid -7\n"
                  "color red\nlinewidth 3\n");
    df::DisplayFile expected;
    expected.set_color(df::colors::red);
    expected.set_line_style(df::LineStyle::Dotted);
    expected.set_line_style(df::LineStyle::Pattern, 0xF0F0);
    expected.set_line_width(3);
    expected.set_fill(df::FillStyle::Hatch, df::Color{0xFF00FF00u});
    expected.set_fill(df::FillStyle::Pattern, df::colors::blue, 0xAA55AA55AA55AA55u);
    expected.set_fill(df::FillStyle::Hollow, df::colors::white);
    expected.set_line_algorithm(df::LineAlgorithm::Dda);
    expected.set_text_size(2);
    expected.set_text_direction(df::TextDirection::Vertical);
    expected.set_marker(df::MarkerType::Circle);
    expected.set_pick_id(-7);
    require_same(scene.file, expected);
    // A repeated attribute records nothing (the API's rule): 12 instructions, not 14.
    CHECK(scene.file.instructions().size() == 12);
}

TEST_CASE("Every linestyle, fill style, algorithm, direction and marker word is read") {
    for (const char* style : {"solid", "dotted", "dashed", "center"}) {
        CAPTURE(style);
        CHECK(load_body(std::string("linestyle ") + style + "\n")
                  .file.current_attributes()
                  .line_style == *df::parse_line_style(style));
    }
    for (const char* style :
         {"hollow", "empty", "solid", "line", "ltslash", "slash", "bkslash", "ltbkslash", "hatch",
          "xhatch", "interleave", "widedot", "closedot"}) {
        CAPTURE(style);
        CHECK(load_body(std::string("fill ") + style + " yellow\n")
                  .file.current_attributes()
                  .fill_style == *df::parse_fill_style(style));
    }
    CHECK(load_body("fill pattern 0x1 red\n").file.current_attributes().fill_pattern == 1);
    for (const char* marker : {"dot", "plus", "star", "circle", "cross"}) {
        CAPTURE(marker);
        CHECK(load_body(std::string("marker ") + marker + "\n").file.current_attributes().marker ==
              *df::parse_marker(marker));
    }
    CHECK(load_body("linealgo dda\nlinealgo bresenham\n").file.instructions().size() == 2);
    CHECK(load_body("textdir horizontal\n").file.instructions().empty());
}

TEST_CASE("Primitive commands record the same primitives as the API") {
    const df::Scene scene = load_body(
        "move 1 2\nline 3.5 -4\npoint 5 6\npolyline 0 0 10 0 10 10\n"
        "polygon 0 0 10 0 5 8\nrect 1 1 9 9\nbar 2 2 8 8\ncircle 50 50 20\n"
        "fillcircle 50 50 10\nellipse 60 40 30 20\nfillellipse 60 40 15 10\n"
        "arc 10 10 5 0 90\nellarc 10 10 8 4 45 270\npieslice 20 20 6 30 120\n"
        "sector 20 20 6 3 -30 30\nbezier 0 0 10 20 30 20 40 0\n"
        "bspline 3 0 0 10 10 20 0 30 10\nhermite 0 0 10 0 5 5 -5 5\n"
        "text 10 90 \"Hi \\\"there\\\" \\\\ \\n\\t\\r\\x41 \xc3\xa9\"\nmark 7 7\nfloodfill 5 5\n"
        "boundaryfill 6 6 lightred\n");
    df::DisplayFile e;
    e.move({1, 2});
    e.line({3.5, -4});
    e.point({5, 6});
    const std::array<Point, 3> polyline{{{0, 0}, {10, 0}, {10, 10}}};
    e.polyline(polyline);
    const std::array<Point, 3> polygon{{{0, 0}, {10, 0}, {5, 8}}};
    e.polygon(polygon);
    e.rect({1, 1}, {9, 9});
    e.bar({2, 2}, {8, 8});
    e.circle({50, 50}, 20);
    e.fill_circle({50, 50}, 10);
    e.ellipse({60, 40}, 30, 20);
    e.fill_ellipse({60, 40}, 15, 10);
    e.arc({10, 10}, 5, 0, 90);
    e.elliptical_arc({10, 10}, 8, 4, 45, 270);
    e.pie_slice({20, 20}, 6, 30, 120);
    e.sector({20, 20}, 6, 3, -30, 30);
    const std::array<Point, 4> bezier{{{0, 0}, {10, 20}, {30, 20}, {40, 0}}};
    e.bezier(bezier);
    const std::array<Point, 4> spline{{{0, 0}, {10, 10}, {20, 0}, {30, 10}}};
    e.bspline(3, spline);
    e.hermite({0, 0}, {10, 0}, {5, 5}, {-5, 5});
    e.text({10, 90}, "Hi \"there\" \\ \n\t\rA \xc3\xa9");
    e.mark({7, 7});
    e.flood_fill({5, 5});
    e.boundary_fill({6, 6}, df::colors::light_red);
    require_same(scene.file, e);
}

TEST_CASE("Numbers take a sign, a fraction and an exponent") {
    const df::Scene scene =
        load_body("point -1.5e3 +2.25\npoint .5 7.\npoint 1E-2 -0\npoint 4.9e-324 1e308\n");
    df::DisplayFile e;
    e.point({-1500, 2.25});
    e.point({0.5, 7});
    e.point({0.01, -0.0});
    e.point({4.9e-324, 1e308});
    require_same(scene.file, e);
    const auto* dot = std::get_if<df::op::Dot>(&scene.file.instructions()[2]);
    REQUIRE(dot);
    CHECK(std::signbit(dot->at.y));
}

TEST_CASE("Colors are BGI names, #rrggbb or #rrggbbaa; a '#' after a color starts a comment") {
    const df::Scene scene = load_body("color #AbCdEf # a comment\nboundaryfill 1 1 #00000080\n");
    df::DisplayFile e;
    e.set_color(df::Color{0xFFABCDEFu});
    e.boundary_fill({1, 1}, df::Color{0x80000000u});
    require_same(scene.file, e);
}

TEST_CASE("Animation commands: fps, duration, ease, key, keyvisible, frame") {
    const df::Scene scene = load_body("create 1\nclose\nfps 24\nduration 3\n"
                                      "key 1 0 translate 0 0\nease inout\n"
                                      "key 1 2 translate 100 0\nkeyvisible 1 1.5 off\nframe\n"
                                      "frame\n");
    CHECK(scene.fps == 24.0);
    CHECK(scene.duration() == 3.0);
    REQUIRE(scene.timeline.transform_tracks().contains(1));
    const df::KeyframeTrack& track = scene.timeline.transform_tracks().at(1);
    REQUIRE(track.keys().size() == 2);
    CHECK(track.keys()[0].ease == df::Ease::Linear);
    CHECK(track.keys()[1].ease == df::Ease::InOut);
    CHECK(track.keys()[1].ops == std::vector{df::TransformOp::translate(100, 0)});
    REQUIRE(scene.timeline.visibility_tracks().contains(1));
    CHECK(scene.timeline.visibility_tracks().at(1).switches()[0] ==
          df::VisibilitySwitch{1.5, df::Visibility::Invisible});
    REQUIRE(scene.frames.size() == 2);
    CHECK(scene.frames[0] == df::FrameMark{10, 0.0});
    CHECK(scene.frames[1] == df::FrameMark{11, 1.0 / 24});
}
