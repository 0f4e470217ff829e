// dfinfo: builds the built-in demo display file and prints its segment table and the listing
// of every segment (the project's main job until the viewer plays the demo).
#include <df/display_file.hpp>
#include <df/print.hpp>

#include <fmt/core.h>

#include <array>

namespace {

// A house (segment 1), a sun (segment 2, highlighted, on top), a tree (segment 3, rotated),
// a label in the unnamed segment, and a spare segment 9 renamed into place (double buffering).
df::DisplayFile build_demo() {
    using df::Point;
    df::DisplayFile file;
    file.create_segment(1);
    file.set_color(df::colors::light_gray);
    file.set_fill(df::FillStyle::Hatch, df::colors::brown);
    const std::array<Point, 5> house{{{100, 100}, {300, 100}, {300, 250}, {200, 330}, {100, 250}}};
    file.polygon(house);
    file.set_fill(df::FillStyle::Solid, df::colors::blue);
    file.bar({170, 100}, {230, 190});
    file.close_segment();

    file.create_segment(2);
    file.set_color(df::colors::yellow);
    file.set_fill(df::FillStyle::Solid, df::colors::yellow);
    file.fill_circle({650, 500}, 60);
    file.close_segment();
    file.set_priority(2, 0.9);
    file.set_highlighting(2, df::Highlighting::On);

    file.create_segment(9);
    file.set_color(df::colors::green);
    file.set_fill(df::FillStyle::Solid, df::colors::green);
    const std::array<Point, 3> crown{{{460, 200}, {560, 200}, {510, 320}}};
    file.polygon(crown);
    file.set_color(df::colors::brown);
    file.set_line_width(5);
    file.move({510, 100});
    file.line({510, 200});
    file.close_segment();
    file.rename_segment(9, 3);
    file.set_transform(3, df::Transform2D::rotate_about(10, {510, 100}));
    file.set_detectability(3, df::Detectability::Detectable);

    file.set_color(df::colors::white);
    file.text({20, 580}, "A display file in three segments");
    return file;
}

} // namespace

int main() {
    const df::DisplayFile file = build_demo();
    fmt::print("{}\n", df::format_segment_table(file));
    for (const df::Segment& row : file.segments()) {
        fmt::print("{}\n", df::format_listing(file, row.name));
    }
    return 0;
}
