// The usage example of docs/displayfile.md, compiled and run as part of the tests.
#include <df/display_file.hpp>
#include <df/print.hpp>

#include <array>
#include <cassert>
#include <cstdio>

int main() {
    df::DisplayFile file;

    // Segment 1: a red triangle, hatched.
    file.create_segment(1);
    file.set_color(df::colors::red);
    file.set_fill(df::FillStyle::Hatch, df::colors::yellow);
    const std::array<df::Point, 3> triangle{{{100, 100}, {300, 100}, {200, 250}}};
    file.polygon(triangle);
    file.close_segment();

    // Segment 2: a circle, moved by its image transformation (no instruction changes).
    file.create_segment(2);
    file.circle({400, 300}, 50);
    file.close_segment();
    file.set_transform(2, df::Transform2D::rotate_about(30, {200, 200}));
    file.set_priority(2, 0.5);

    // Double buffering by rename: build the next picture of 1 in a spare, then swap names.
    file.create_segment(99);
    file.set_color(df::colors::green);
    file.polygon(triangle);
    file.close_segment();
    file.delete_segment(1);
    file.rename_segment(99, 1);

    // Errors are typed and change nothing.
    try {
        file.delete_segment(7);
    } catch (const df::Error& error) {
        assert(error.code() == df::ErrorCode::NoSuchSegment);
        std::printf("error: %s\n", error.what());
    }

    std::fputs(df::format_segment_table(file).c_str(), stdout);
    std::fputs(df::format_listing(file, 1).c_str(), stdout);
    return file.segment(1)->size == 2 ? 0 : 1;
}
