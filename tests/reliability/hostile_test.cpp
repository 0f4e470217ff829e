// The table of hostile inputs of docs/reliability.md, one row each: non-finite numbers,
// numbers out of range, huge and tiny coordinates, degenerate geometry, huge sizes and counts,
// text that is not UTF-8 or holds NUL bytes. Each is either refused with its error code and
// the display file unchanged, or accepted (and then drawn without harm, see the render rows).
#include "harness.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>
#include <df/print.hpp>
#include <df/renderer.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double huge = std::numeric_limits<double>::max();
constexpr double tiny = std::numeric_limits<double>::denorm_min();

struct Row {
    std::string input;
    std::function<void(df::DisplayFile&)> call;
    std::optional<df::ErrorCode> refused; // nothing: accepted
};

std::vector<df::Point> points_of(std::initializer_list<df::Point> points) {
    return points;
}

std::vector<df::Point> square() {
    return {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
}

std::vector<df::Point> with(std::vector<df::Point> points, std::size_t i, df::Point p) {
    points[i] = p;
    return points;
}

// A display file with segment 1 closed (for the set_* rows) and segment 2 open.
df::DisplayFile starting_file(df::Limits limits = {}) {
    df::DisplayFile file(limits);
    file.create_segment(1);
    file.line({5, 5});
    file.close_segment();
    file.create_segment(2);
    return file;
}

// Views that stress the viewing pipeline: the frame in pixels, a huge and a tiny window, a
// flipped one, a degenerate one, a viewport partly outside the frame, clipping off.
std::vector<df::View> hostile_views() {
    std::vector<df::View> views;
    df::View v;
    v.width = 32;
    v.height = 24;
    views.push_back(v);
    v.window = df::Box{-1e300, -1e300, 1e300, 1e300};
    views.push_back(v);
    v.window = df::Box{0, 0, 1e-300, 1e-300};
    views.push_back(v);
    v.window = df::Box{0, 100, 100, 0};
    views.push_back(v);
    v.window = df::Box{5, 5, 5, 9};
    views.push_back(v);
    v.window = df::Box{0, 0, 100, 100};
    v.viewport = df::Box{-1e9, 10, 1e9, 1e18};
    views.push_back(v);
    v.clipping = df::Clipping::Off;
    views.push_back(v);
    return views;
}

// Draws the file in every hostile view into a guarded 32x24 target (render_guarded aborts if
// a pixel outside the target is written).
void draw_in_every_view(const df::DisplayFile& file) {
    for (const df::View& view : hostile_views()) {
        (void)df::fuzz::render_guarded(file, view, 32, 24, 7);
    }
}

void check_row(const Row& row, df::Limits limits = {}) {
    CAPTURE(row.input);
    df::DisplayFile file = starting_file(limits);
    const df::DisplayFile before = file;
    const std::string table = df::format_segment_table(file);
    const df::AttributeState attributes = file.current_attributes();
    std::optional<df::ErrorCode> got;
    std::string message;
    try {
        row.call(file);
    } catch (const df::Error& error) {
        got = error.code();
        message = error.what();
    }
    CAPTURE(message);
    if (row.refused) {
        REQUIRE(got.has_value());
        CHECK(df::error_code_name(*got) == df::error_code_name(*row.refused));
        CHECK(file == before);
        CHECK(df::format_segment_table(file) == table);
        CHECK(file.current_attributes() == attributes);
    } else {
        CHECK_FALSE(got.has_value());
        draw_in_every_view(file);
    }
}

using df::ErrorCode;
using F = df::DisplayFile;

const std::vector<Row>& non_finite_rows() {
    static const std::vector<Row> rows{
        {"move to NaN",
         [](F& f) {
             f.move({nan, 0});
         },
         ErrorCode::InvalidCoordinate},
        {"line to +inf",
         [](F& f) {
             f.line({0, inf});
         },
         ErrorCode::InvalidCoordinate},
        {"point at -inf",
         [](F& f) {
             f.point({-inf, 0});
         },
         ErrorCode::InvalidCoordinate},
        {"polyline with a NaN vertex",
         [](F& f) {
             f.polyline(with(square(), 3, {nan, nan}));
         },
         ErrorCode::InvalidCoordinate},
        {"polygon with an inf vertex",
         [](F& f) {
             f.polygon(with(square(), 1, {inf, 0}));
         },
         ErrorCode::InvalidCoordinate},
        {"rect with a NaN corner",
         [](F& f) {
             f.rect({0, 0}, {nan, 1});
         },
         ErrorCode::InvalidCoordinate},
        {"bar with an inf corner",
         [](F& f) {
             f.bar({-inf, 0}, {1, 1});
         },
         ErrorCode::InvalidCoordinate},
        {"circle at NaN",
         [](F& f) {
             f.circle({nan, 0}, 1);
         },
         ErrorCode::InvalidCoordinate},
        {"circle of radius inf",
         [](F& f) {
             f.circle({0, 0}, inf);
         },
         ErrorCode::InvalidCoordinate},
        {"fill circle of radius NaN",
         [](F& f) {
             f.fill_circle({0, 0}, nan);
         },
         ErrorCode::InvalidCoordinate},
        {"ellipse of radius NaN",
         [](F& f) {
             f.ellipse({0, 0}, 1, nan);
         },
         ErrorCode::InvalidCoordinate},
        {"fill ellipse of radius inf",
         [](F& f) {
             f.fill_ellipse({0, 0}, inf, 1);
         },
         ErrorCode::InvalidCoordinate},
        {"arc from NaN degrees",
         [](F& f) {
             f.arc({0, 0}, 1, nan, 90);
         },
         ErrorCode::InvalidCoordinate},
        {"elliptical arc to inf degrees",
         [](F& f) {
             f.elliptical_arc({0, 0}, 1, 2, 0, inf);
         },
         ErrorCode::InvalidCoordinate},
        {"pie slice to -inf degrees",
         [](F& f) {
             f.pie_slice({0, 0}, 1, 0, -inf);
         },
         ErrorCode::InvalidCoordinate},
        {"sector from NaN degrees",
         [](F& f) {
             f.sector({0, 0}, 1, 2, nan, 0);
         },
         ErrorCode::InvalidCoordinate},
        {"bezier with a NaN control point",
         [](F& f) {
             f.bezier(with(square(), 2, {0, nan}));
         },
         ErrorCode::InvalidCoordinate},
        {"bspline with an inf control point",
         [](F& f) {
             f.bspline(3, with(square(), 0, {inf, 0}));
         },
         ErrorCode::InvalidCoordinate},
        {"bspline of a bad order with a NaN control point",
         [](F& f) {
             f.bspline(9, with(square(), 0, {nan, 0}));
         },
         ErrorCode::InvalidCoordinate},
        {"hermite with an inf tangent",
         [](F& f) {
             f.hermite({0, 0}, {1, 1}, {inf, 0}, {0, 0});
         },
         ErrorCode::InvalidCoordinate},
        {"text at NaN",
         [](F& f) {
             f.text({nan, 0}, "x");
         },
         ErrorCode::InvalidCoordinate},
        {"marker at inf",
         [](F& f) {
             f.mark({0, inf});
         },
         ErrorCode::InvalidCoordinate},
        {"flood fill from NaN",
         [](F& f) {
             f.flood_fill({nan, nan});
         },
         ErrorCode::InvalidCoordinate},
        {"boundary fill from -inf",
         [](F& f) {
             f.boundary_fill({-inf, 0}, df::colors::red);
         },
         ErrorCode::InvalidCoordinate},
        {"transform with a NaN entry",
         [](F& f) { f.set_transform(1, df::Transform2D::matrix(1, 0, nan, 0, 1, 0)); },
         ErrorCode::InvalidCoordinate},
        {"transform with an inf entry",
         [](F& f) { f.set_transform(1, df::Transform2D::scale(inf, 1)); },
         ErrorCode::InvalidCoordinate},
        {"priority NaN", [](F& f) { f.set_priority(1, nan); }, ErrorCode::InvalidPriority},
    };
    return rows;
}

const std::vector<Row>& out_of_range_rows() {
    static const std::vector<Row> rows{
        {"priority -0.1", [](F& f) { f.set_priority(1, -0.1); }, ErrorCode::InvalidPriority},
        {"priority 1.5", [](F& f) { f.set_priority(1, 1.5); }, ErrorCode::InvalidPriority},
        {"priority -0 (equal to 0)", [](F& f) { f.set_priority(1, -0.0); }, std::nullopt},
        {"radius -1",
         [](F& f) {
             f.circle({0, 0}, -1);
         },
         ErrorCode::InvalidArgument},
        {"radius -1e-300",
         [](F& f) {
             f.ellipse({0, 0}, 1, -1e-300);
         },
         ErrorCode::InvalidArgument},
        {"radius -0 (equal to 0)",
         [](F& f) {
             f.circle({0, 0}, -0.0);
         },
         std::nullopt},
        {"line width 0", [](F& f) { f.set_line_width(0); }, ErrorCode::InvalidArgument},
        {"line width 4096 (the limit)", [](F& f) { f.set_line_width(4096); }, std::nullopt},
        {"line width 4097", [](F& f) { f.set_line_width(4097); }, ErrorCode::LimitExceeded},
        {"line width 2^32-1", [](F& f) { f.set_line_width(UINT32_MAX); }, ErrorCode::LimitExceeded},
        {"text size 0", [](F& f) { f.set_text_size(0); }, ErrorCode::InvalidArgument},
        {"text size 1024 (the limit)", [](F& f) { f.set_text_size(1024); }, std::nullopt},
        {"text size 2^32-1", [](F& f) { f.set_text_size(UINT32_MAX); }, ErrorCode::LimitExceeded},
        {"segment name 0", [](F& f) { f.set_visibility(0, df::Visibility::Invisible); },
         ErrorCode::InvalidName},
        {"segment name -1", [](F& f) { f.delete_segment(-1); }, ErrorCode::InvalidName},
        {"segment name 2^31", [](F& f) { f.set_priority(2147483648, 0.5); },
         ErrorCode::InvalidName},
        {"segment name INT64_MIN", [](F& f) { f.rename_segment(INT64_MIN, 3); },
         ErrorCode::InvalidNames},
        {"segment name 2^31-1 (the largest)",
         [](F& f) {
             f.close_segment();
             f.create_segment(2147483647);
         },
         std::nullopt},
        {"bspline of order 0", [](F& f) { f.bspline(0, square()); }, ErrorCode::InvalidArgument},
        {"bspline of order 1", [](F& f) { f.bspline(1, square()); }, ErrorCode::InvalidArgument},
        {"bspline of order 5 on 4 points", [](F& f) { f.bspline(5, square()); },
         ErrorCode::InvalidArgument},
        {"bspline of order 2^32-1", [](F& f) { f.bspline(UINT32_MAX, square()); },
         ErrorCode::InvalidArgument},
        {"line style 5 (no such style)", [](F& f) { f.set_line_style(df::LineStyle{5}); },
         ErrorCode::InvalidArgument},
        {"fill style 200", [](F& f) { f.set_fill(df::FillStyle{200}, df::colors::red); },
         ErrorCode::InvalidArgument},
        {"line algorithm 2", [](F& f) { f.set_line_algorithm(df::LineAlgorithm{2}); },
         ErrorCode::InvalidArgument},
        {"text direction 9", [](F& f) { f.set_text_direction(df::TextDirection{9}); },
         ErrorCode::InvalidArgument},
        {"marker type 5", [](F& f) { f.set_marker(df::MarkerType{5}); },
         ErrorCode::InvalidArgument},
        {"visibility 2", [](F& f) { f.set_visibility(1, df::Visibility{2}); },
         ErrorCode::InvalidArgument},
        {"highlighting 255", [](F& f) { f.set_highlighting(1, df::Highlighting{255}); },
         ErrorCode::InvalidArgument},
        {"detectability 7", [](F& f) { f.set_detectability(1, df::Detectability{7}); },
         ErrorCode::InvalidArgument},
        {"arc angles of 1e300 degrees (finite)",
         [](F& f) {
             f.arc({0, 0}, 5, -1e300, 1e300);
         },
         std::nullopt},
    };
    return rows;
}

const std::vector<Row>& huge_tiny_degenerate_rows() {
    static const std::vector<Row> rows{
        {"move to (1e300, -1e300)",
         [](F& f) {
             f.move({1e300, -1e300});
         },
         std::nullopt},
        {"line to (DBL_MAX, -DBL_MAX)",
         [](F& f) {
             f.line({huge, -huge});
         },
         std::nullopt},
        {"point at the smallest denormal",
         [](F& f) {
             f.point({tiny, -tiny});
         },
         std::nullopt},
        {"polygon with DBL_MAX vertices",
         [](F& f) {
             f.polygon(points_of({{-huge, -huge}, {huge, 0}, {0, huge}}));
         },
         std::nullopt},
        {"circle of radius 1e308",
         [](F& f) {
             f.circle({0, 0}, 1e308);
         },
         std::nullopt},
        {"ellipse of radii 1e-300 and 1e300",
         [](F& f) {
             f.fill_ellipse({0, 0}, 1e-300, 1e300);
         },
         std::nullopt},
        {"text at (-1e18, 1e18)",
         [](F& f) {
             f.text({-1e18, 1e18}, "far");
         },
         std::nullopt},
        {"transform scaling by 1e300",
         [](F& f) { f.set_transform(1, df::Transform2D::scale(1e300, 1e300)); }, std::nullopt},
        {"transform to a point (all zero)",
         [](F& f) { f.set_transform(1, df::Transform2D::matrix(0, 0, 0, 0, 0, 0)); }, std::nullopt},
        {"polygon of three equal points",
         [](F& f) {
             f.polygon(points_of({{5, 5}, {5, 5}, {5, 5}}));
         },
         std::nullopt},
        {"polygon of three collinear points",
         [](F& f) {
             f.polygon(points_of({{0, 0}, {5, 5}, {10, 10}}));
         },
         std::nullopt},
        {"polygon of 2 points",
         [](F& f) {
             f.polygon(points_of({{0, 0}, {5, 5}}));
         },
         ErrorCode::InvalidArgument},
        {"polygon of no points", [](F& f) { f.polygon(std::vector<df::Point>{}); },
         ErrorCode::InvalidArgument},
        {"polyline of 1 point",
         [](F& f) {
             f.polyline(points_of({{1, 1}}));
         },
         ErrorCode::InvalidArgument},
        {"bezier of 1 point",
         [](F& f) {
             f.bezier(points_of({{1, 1}}));
         },
         ErrorCode::InvalidArgument},
        {"rect of zero area",
         [](F& f) {
             f.rect({3, 3}, {3, 3});
         },
         std::nullopt},
        {"circle of radius 0",
         [](F& f) {
             f.circle({3, 3}, 0);
         },
         std::nullopt},
        {"ellipse with one radius 0",
         [](F& f) {
             f.ellipse({3, 3}, 0, 9);
         },
         std::nullopt},
        {"arc from 30 to 30 degrees",
         [](F& f) {
             f.arc({3, 3}, 9, 30, 30);
         },
         std::nullopt},
        {"pie slice over 10^6 degrees",
         [](F& f) {
             f.pie_slice({3, 3}, 9, 0, 1e6);
         },
         std::nullopt},
        {"hermite with all points equal",
         [](F& f) {
             f.hermite({1, 1}, {1, 1}, {0, 0}, {0, 0});
         },
         std::nullopt},
        {"flood fill far outside any frame",
         [](F& f) {
             f.flood_fill({-1e15, 1e15});
         },
         std::nullopt},
    };
    return rows;
}

} // namespace

TEST_CASE("Hostile input: non-finite numbers are refused as InvalidCoordinate, nothing changed",
          "[reliability][hostile]") {
    for (const Row& row : non_finite_rows()) {
        check_row(row);
    }
}

TEST_CASE("Hostile input: numbers out of range are refused, nothing changed; the bounds pass",
          "[reliability][hostile]") {
    for (const Row& row : out_of_range_rows()) {
        check_row(row);
    }
}

TEST_CASE("Hostile input: huge, tiny and degenerate geometry is accepted unless the contract "
          "forbids it",
          "[reliability][hostile]") {
    for (const Row& row : huge_tiny_degenerate_rows()) {
        check_row(row);
    }
}

TEST_CASE("Hostile input: a 100000-vertex polygon is accepted; one vertex over the limit is "
          "refused",
          "[reliability][hostile][large]") {
    std::vector<df::Point> points(100000);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double a = static_cast<double>(i) * 0.001;
        points[i] = {400 + 300 * std::cos(a), 300 + 250 * std::sin(3 * a)};
    }
    check_row({"polygon of 100000 vertices", [&](F& f) { f.polygon(points); }, std::nullopt});
    df::Limits limits;
    limits.max_points_per_primitive = 100000;
    check_row(
        {"polygon of 100000 vertices, the limit", [&](F& f) { f.polygon(points); }, std::nullopt},
        limits);
    limits.max_points_per_primitive = 99999;
    check_row({"polygon of 100000 vertices, over the limit", [&](F& f) { f.polygon(points); },
               ErrorCode::LimitExceeded},
              limits);
    check_row({"polyline of 100000 vertices, over the limit", [&](F& f) { f.polyline(points); },
               ErrorCode::LimitExceeded},
              limits);
    check_row({"bezier of 100000 control points, over the limit", [&](F& f) { f.bezier(points); },
               ErrorCode::LimitExceeded},
              limits);
}

TEST_CASE("Hostile input: text that is not UTF-8 or holds NUL bytes is kept byte for byte",
          "[reliability][hostile]") {
    for (const std::string& text :
         {std::string("\xff\xfe\xc0\xaf\xed\xa0\x80\x80"), std::string("a\0b\0", 4), std::string(),
          std::string("\x1b[31m\r\n\t")}) {
        CAPTURE(text);
        df::DisplayFile file;
        file.text({1, 2}, text);
        const df::SegmentView view = file.view(df::unnamed_segment);
        REQUIRE(view.instructions.size() == 1);
        CHECK(view.text == text);
        CHECK_FALSE(df::format_listing(file, df::unnamed_segment).empty());
    }
}

TEST_CASE("Hostile input: text and instruction counts over their limits are refused, nothing "
          "changed",
          "[reliability][hostile]") {
    df::Limits limits;
    limits.max_text_length = 1000;
    const std::string at_limit(1000, 'x');
    const std::string over(1001, 'x');
    check_row({"text of 1000 bytes, the limit",
               [&](F& f) {
                   f.text({0, 0}, at_limit);
               },
               std::nullopt},
              limits);
    check_row({"text of 1001 bytes",
               [&](F& f) {
                   f.text({0, 0}, over);
               },
               ErrorCode::LimitExceeded},
              limits);
    const std::string mebibyte(std::size_t{1} << 20, '\0');
    check_row({"text of 1 MiB of NUL bytes, the default limit",
               [&](F& f) {
                   f.text({0, 0}, mebibyte);
               },
               std::nullopt});
    check_row({"text of 1 MiB + 1 byte",
               [&](F& f) {
                   f.text({0, 0}, mebibyte + "x");
               },
               ErrorCode::LimitExceeded});

    limits = {};
    limits.max_instructions = 2; // the starting file holds one already
    check_row({"a second instruction, the limit",
               [](F& f) {
                   f.point({1, 1});
               },
               std::nullopt},
              limits);
    limits.max_instructions = 1; // full already
    for (const Row& row :
         {Row{"a polygon into a full display file", [](F& f) { f.polygon(square()); },
              ErrorCode::LimitExceeded},
          Row{"text into a full display file",
              [](F& f) {
                  f.text({0, 0}, "x");
              },
              ErrorCode::LimitExceeded},
          Row{"a color change into a full display file", [](F& f) { f.set_color(df::colors::red); },
              ErrorCode::LimitExceeded}}) {
        check_row(row, limits);
    }
}

TEST_CASE("Hostile input: huge line widths and text sizes draw only inside the target",
          "[reliability][hostile][render]") {
    df::DisplayFile file;
    file.set_line_width(4096);
    file.move({-1e9, 12});
    file.line({1e9, 12});
    file.polygon(points_of({{-1e6, -1e6}, {1e6, 3}, {16, 1e6}}));
    file.circle({16, 12}, 5000);
    file.set_text_size(1024);
    file.text({-3000, 5000}, "W\xff\x00W");
    file.set_text_direction(df::TextDirection::Vertical);
    file.text({10, 20}, std::string(256, 'M'));
    file.set_marker(df::MarkerType::Circle);
    file.mark({31, 23});
    draw_in_every_view(file);
}

TEST_CASE("Hostile input: a 100000-vertex polygon and polyline render",
          "[reliability][hostile][render]") {
    std::vector<df::Point> points(100000);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double a = static_cast<double>(i) * 0.001;
        points[i] = {16 + 40 * std::cos(a), 12 + 30 * std::sin(7 * a)};
    }
    df::DisplayFile file;
    file.polygon(points);
    file.set_fill(df::FillStyle::Hollow, df::colors::red);
    file.set_line_width(3);
    file.polyline(points);
    file.bezier(std::span<const df::Point>(points).first(2000));
    draw_in_every_view(file);
}

TEST_CASE("Hostile input: frame sizes 0, negative and huge give frames within the limit",
          "[reliability][hostile][render]") {
    df::DisplayFile file;
    file.bar({-10, -10}, {1e6, 1e6});
    for (const auto& [width, height, expected_width, expected_height] :
         std::vector<std::array<int, 4>>{{0, 0, 0, 0},
                                         {0, 600, 0, 600},
                                         {-5, 7, 0, 7},
                                         {INT_MIN, INT_MIN, 0, 0},
                                         {100000, 1, df::max_frame_dimension, 1},
                                         {1, INT_MAX, 1, df::max_frame_dimension}}) {
        CAPTURE(width, height);
        df::View view;
        view.width = width;
        view.height = height;
        df::Framebuffer frame(2, 2);
        df::render(file, view, frame);
        CHECK(frame.width() == expected_width);
        CHECK(frame.height() == expected_height);
        // Into a small target of the caller's the view is cut to the target.
        (void)df::fuzz::render_guarded(file, view, 5, 3, 11);
        // The Renderer allocates its frames within the same limit, and draws the same pixels.
        df::Renderer renderer(df::RenderOptions{2, df::Incremental::On});
        const df::Framebuffer& shown = renderer.render_frame(file, view);
        CHECK(shown == frame);
        df::Framebuffer target;
        renderer.render(file, view, target);
        CHECK(target == frame);
    }
}

TEST_CASE("Hostile input: a Bézier of degree 2159 renders, its flattening work bounded",
          "[reliability][hostile][render][large]") {
    // Found by fuzz/run.sh render as a 23-byte input that took 11 s under ASan and coverage
    // (50 ms at -O2): subdividing a degree-n piece costs n² interpolations, and the flattener
    // stops at max_flatten_work (2^26) of them. Not a bug, but the slowest input known; the
    // fuzzer's Béziers now have at most 64 control points so that it does not stall on them.
    std::vector<df::Point> control(2160, df::Point{-27, 360});
    control[0] = {-27, 360};
    control[1] = {-0.0, 0};
    control[2] = {0, -9.875};
    control[3] = {26.625, 0};
    df::DisplayFile file;
    file.bezier(control);
    df::View view;
    view.width = 2;
    view.height = 8;
    (void)df::fuzz::render_guarded(file, view, 2, 8, 3);
}
