// The seed's worked cases (UNIT 4, "Segments"): the creation figure, delete shifting the
// segments that follow, close clearing segment 0, rename used for double buffering.
#include "display_file_checks.hpp"

#include <df/display_file.hpp>

#include <catch2/catch.hpp>

TEST_CASE("Seed Fig. 2: a new segment 2 after 14 instructions starts at 14 with size 0") {
    df::DisplayFile file;
    file.create_segment(1);
    for (int i = 0; i < 14; ++i) {
        file.line({static_cast<double>(i), 0});
    }
    file.close_segment();
    file.create_segment(2);
    const auto two = file.segment(2);
    REQUIRE(two);
    CHECK(two->start == 14);
    CHECK(two->size == 0);
    CHECK(two->attributes.visibility == df::Visibility::Visible);
    CHECK(file.open_segment() == 2);
}

TEST_CASE("Seed delete: the segments after the deleted one move down by its size") {
    df::DisplayFile file;
    const int sizes[] = {3, 5, 2, 4};
    for (int s = 0; s < 4; ++s) {
        file.create_segment(s + 1);
        for (int i = 0; i < sizes[s]; ++i) {
            file.point({static_cast<double>(s), static_cast<double>(i)});
        }
        file.close_segment();
    }
    CHECK(file.segment(3)->start == 8);
    CHECK(file.segment(4)->start == 10);
    file.delete_segment(2); // size 5
    CHECK(file.segment(1)->start == 0);
    CHECK(file.segment(3)->start == 3);
    CHECK(file.segment(4)->start == 5);
    CHECK(file.free_index() == 9); // the free index recovered (step 6)
    // The instructions of 3 and 4 are the same as before, only lower in the store.
    const df::SegmentView three = file.view(3);
    CHECK(std::get<df::op::Dot>(three.instructions[0]).at == df::Point{2, 0});
}

TEST_CASE("Seed close: closing a segment clears the unnamed segment") {
    df::DisplayFile file;
    file.move({0, 0});
    file.line({10, 0}); // unnamed: drawn immediately, not kept
    file.create_segment(1);
    file.rect({1, 1}, {5, 5});
    file.close_segment();
    CHECK(file.segment(0)->size == 0);
    CHECK(df_test::flat_instructions(file) == std::vector<std::string>{"rect 1 1 5 5"});
}

TEST_CASE("Seed rename: double buffering builds the next picture in a spare and renames it") {
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({10, 10}, 5); // picture shown
    file.close_segment();
    file.set_priority(1, 0.5);

    file.create_segment(2); // spare: the next picture, built while 1 is shown
    file.circle({12, 10}, 5);
    file.close_segment();
    file.delete_segment(1);
    file.rename_segment(2, 1);

    REQUIRE(file.contains(1));
    CHECK_FALSE(file.contains(2));
    CHECK(df_test::flat_instructions(file) == std::vector<std::string>{"circle 12 10 5"});
    CHECK(file.segment(1)->start == 0);
    // The renamed row is the spare's row: its own attributes (defaults), not the old one's.
    CHECK(file.segment(1)->attributes.priority == 0.0);
}
