// Every segment operation of the contract and every row of its error table.
#include "display_file_checks.hpp"

#include <df/display_file.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using df::ErrorCode;
using df_test::require_fails_unchanged;

namespace {

df::DisplayFile file_with_two_closed_segments() {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({10, 10});
    file.line({20, 0});
    file.close_segment();
    file.create_segment(2);
    file.circle({5, 5}, 3);
    file.close_segment();
    return file;
}

} // namespace

TEST_CASE("A new display file holds only the empty unnamed segment 0") {
    const df::DisplayFile file;
    REQUIRE(file.segments().size() == 1);
    const df::Segment& zero = file.segments()[0];
    CHECK(zero.name == 0);
    CHECK(zero.start == 0);
    CHECK(zero.size == 0);
    CHECK(file.free_index() == 0);
    CHECK_FALSE(file.open_segment());
}

TEST_CASE("create makes the free index the start of a segment of size 0 with default attributes") {
    df::DisplayFile file;
    file.line({1, 1});
    file.line({2, 2});
    file.create_segment(7);
    const auto row = file.segment(7);
    REQUIRE(row);
    CHECK(row->start == 2);
    CHECK(row->size == 0);
    CHECK(row->attributes == df::SegmentAttributes{});
    CHECK(row->attributes.visibility == df::Visibility::Visible);
    CHECK(row->attributes.transform.is_identity());
    CHECK(row->attributes.highlighting == df::Highlighting::Off);
    CHECK(row->attributes.priority == 0.0);
    CHECK(row->attributes.detectability == df::Detectability::Undetectable);
    CHECK(file.open_segment() == 7);
}

TEST_CASE("Primitives go into the open segment, or into segment 0 when none is open") {
    df::DisplayFile file;
    file.line({1, 1});
    CHECK(file.segment(0)->size == 1);
    file.create_segment(3);
    file.line({2, 2});
    file.line({3, 3});
    CHECK(file.segment(3)->size == 2);
    CHECK(file.segment(0)->size == 1);
}

TEST_CASE("create while a named segment is open fails with SegmentStillOpen") {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({1, 2});
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.create_segment(2); }, ErrorCode::SegmentStillOpen,
        "Segment is still open");
}

TEST_CASE("create with a name that is not valid fails with InvalidName") {
    df::DisplayFile file;
    file.line({1, 2});
    for (df::SegmentName bad : {df::SegmentName{0}, df::SegmentName{-1},
                                df::SegmentName{2147483648LL}, df::SegmentName{-2147483648LL}}) {
        CAPTURE(bad);
        require_fails_unchanged(
            file, [bad](df::DisplayFile& f) { f.create_segment(bad); }, ErrorCode::InvalidName,
            "Segment name is not a valid name");
    }
    file.create_segment(2147483647); // the largest valid name
    CHECK(file.contains(2147483647));
}

TEST_CASE("create with an existing name fails with NameExists") {
    df::DisplayFile file = file_with_two_closed_segments();
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.create_segment(2); }, ErrorCode::NameExists,
        "Segment name already exists in name list");
}

TEST_CASE("create past Limits::max_segments fails with LimitExceeded; segment 0 is not counted") {
    df::Limits limits;
    limits.max_segments = 2;
    df::DisplayFile file(limits);
    file.line({1, 1}); // into segment 0
    file.create_segment(1);
    file.close_segment();
    file.create_segment(2);
    file.close_segment();
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.create_segment(3); }, ErrorCode::LimitExceeded,
        "Display file has too many segments (2)");
    file.delete_segment(1);
    file.create_segment(3); // room again after a delete
    CHECK(file.contains(3));
}

TEST_CASE(
    "Segments stay findable by name through long sequences of create, close, rename and delete") {
    // Rows are found by a key that only grows along the table; check every name after each step.
    df::DisplayFile file;
    std::vector<df::SegmentName> live;
    df::SegmentName next = 1;
    for (int step = 0; step < 600; ++step) {
        if (step % 3 != 2 || live.empty()) {
            file.create_segment(next);
            file.line({static_cast<double>(next), 1});
            file.close_segment();
            live.push_back(next++);
        } else if (step % 2 == 0) {
            const std::size_t victim = static_cast<std::size_t>(step) % live.size();
            file.delete_segment(live[victim]);
            live.erase(live.begin() + static_cast<std::ptrdiff_t>(victim));
        } else {
            const std::size_t which = static_cast<std::size_t>(step) % live.size();
            file.rename_segment(live[which], 10000 + next);
            live[which] = 10000 + next++;
        }
        const auto rows = file.segments();
        REQUIRE(rows.size() == live.size() + 1);
        for (const df::SegmentName name : live) {
            const auto row = file.segment(name);
            REQUIRE(row.has_value());
            CHECK(row->name == name);
            CHECK(file.view(name).segment->name == name);
        }
        CHECK(rows.back().name == df::unnamed_segment);
    }
}

TEST_CASE("close with no named segment open fails with NoSegmentOpen") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.line({4, 4});
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.close_segment(); }, ErrorCode::NoSegmentOpen,
        "No segment is open now");
}

TEST_CASE("close drops segment 0's instructions and starts it afresh at the free index") {
    df::DisplayFile file;
    file.line({1, 1}); // into segment 0
    file.line({2, 2});
    file.create_segment(5);
    file.line({3, 3});
    file.close_segment();
    const auto zero = file.segment(0);
    REQUIRE(zero);
    CHECK(zero->size == 0);
    CHECK(zero->start == file.free_index());
    CHECK(file.segment(5)->start == 0); // shifted down over segment 0's old instructions
    CHECK(file.segment(5)->size == 1);
    CHECK(file.free_index() == 1);
    CHECK_FALSE(file.open_segment());
}

TEST_CASE("delete with a name that is not valid fails with InvalidName") {
    df::DisplayFile file = file_with_two_closed_segments();
    for (df::SegmentName bad : {df::SegmentName{0}, df::SegmentName{-5}}) {
        require_fails_unchanged(
            file, [bad](df::DisplayFile& f) { f.delete_segment(bad); }, ErrorCode::InvalidName,
            "Segment name is not a valid name");
    }
}

TEST_CASE("delete of the open segment fails with DeleteOpenSegment") {
    df::DisplayFile file;
    file.create_segment(4);
    file.line({1, 1});
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.delete_segment(4); }, ErrorCode::DeleteOpenSegment,
        "Can't delete an open segment");
}

TEST_CASE("delete of a segment that does not exist fails with NoSuchSegment") {
    df::DisplayFile file = file_with_two_closed_segments();
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.delete_segment(3); }, ErrorCode::NoSuchSegment,
        "Segment does not exist");
}

TEST_CASE("delete shifts the following segments down and lowers their starts by its size") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.create_segment(3);
    file.point({1, 1});
    file.close_segment();
    REQUIRE(file.segment(2)->start == 2);
    REQUIRE(file.segment(3)->start == 3);
    file.delete_segment(1);
    CHECK_FALSE(file.contains(1));
    CHECK(file.segment(2)->start == 0);
    CHECK(file.segment(3)->start == 1);
    CHECK(file.free_index() == 2);
    CHECK(df_test::flat_instructions(file) ==
          std::vector<std::string>{"circle 5 5 3", "point 1 1"});
}

TEST_CASE("delete of an empty segment needs no shifting") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.create_segment(9);
    file.close_segment();
    const auto before = df_test::flat_instructions(file);
    file.delete_segment(9);
    CHECK(df_test::flat_instructions(file) == before);
    CHECK(file.segment(2)->start == 2);
}

TEST_CASE("rename with a name that is not valid fails with InvalidNames") {
    df::DisplayFile file = file_with_two_closed_segments();
    for (auto [a, b] : std::array<std::pair<df::SegmentName, df::SegmentName>, 4>{
             {{0, 5}, {1, 0}, {-1, 5}, {1, 2147483648LL}}}) {
        CAPTURE(a, b);
        require_fails_unchanged(
            file, [a = a, b = b](df::DisplayFile& f) { f.rename_segment(a, b); },
            ErrorCode::InvalidNames, "Segment names are not valid names");
    }
}

TEST_CASE("rename of an open segment, or onto the open one, fails with SegmentsStillOpen") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.create_segment(3);
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.rename_segment(3, 8); }, ErrorCode::SegmentsStillOpen,
        "Segments are still open");
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.rename_segment(1, 3); }, ErrorCode::SegmentsStillOpen,
        "Segments are still open");
}

TEST_CASE("rename onto an existing name fails with NameExists") {
    df::DisplayFile file = file_with_two_closed_segments();
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.rename_segment(1, 2); }, ErrorCode::NameExists,
        "Segment name already exists");
}

TEST_CASE("rename of a segment that does not exist fails with NoSuchSegment") {
    df::DisplayFile file = file_with_two_closed_segments();
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.rename_segment(6, 7); }, ErrorCode::NoSuchSegment,
        "Segment does not exist");
}

TEST_CASE("rename moves the table row to the new name and leaves the instructions in place") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.set_priority(1, 0.5);
    const auto before = df_test::flat_instructions(file);
    const df::Segment old_row = *file.segment(1);
    file.rename_segment(1, 10);
    CHECK_FALSE(file.contains(1));
    const df::Segment new_row = *file.segment(10);
    CHECK(new_row.start == old_row.start);
    CHECK(new_row.size == old_row.size);
    CHECK(new_row.attributes == old_row.attributes);
    CHECK(df_test::flat_instructions(file) == before);
    CHECK(file.segments()[0].name == 10); // same place in the table
}

TEST_CASE("set_* of a segment that does not exist fails with NoSuchSegment") {
    df::DisplayFile file = file_with_two_closed_segments();
    const std::string message = "Segment does not exist";
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_visibility(5, df::Visibility::Invisible); },
        ErrorCode::NoSuchSegment, message);
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_highlighting(5, df::Highlighting::On); },
        ErrorCode::NoSuchSegment, message);
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_priority(5, 0.5); }, ErrorCode::NoSuchSegment,
        message);
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_detectability(5, df::Detectability::Detectable); },
        ErrorCode::NoSuchSegment, message);
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_transform(5, df::Transform2D::translate(1, 1)); },
        ErrorCode::NoSuchSegment, message);
}

TEST_CASE("Segment 0's attributes cannot be set: its name is not a valid name") {
    df::DisplayFile file;
    file.line({1, 1});
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_visibility(0, df::Visibility::Invisible); },
        ErrorCode::InvalidName, "Segment name is not a valid name");
    require_fails_unchanged(
        file, [](df::DisplayFile& f) { f.set_priority(0, 1.0); }, ErrorCode::InvalidName,
        "Segment name is not a valid name");
}

TEST_CASE("set_priority outside [0, 1] fails with InvalidPriority") {
    df::DisplayFile file = file_with_two_closed_segments();
    for (double p : {-0.01, 1.01, 2.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        CAPTURE(p);
        require_fails_unchanged(
            file, [p](df::DisplayFile& f) { f.set_priority(1, p); }, ErrorCode::InvalidPriority,
            "Segment priority is outside [0,1]");
    }
    file.set_priority(1, 0.0);
    file.set_priority(1, 1.0);
    CHECK(file.segment(1)->attributes.priority == 1.0);
}

TEST_CASE("Segment attributes are set on the row and change no instruction") {
    df::DisplayFile file = file_with_two_closed_segments();
    const auto before = df_test::flat_instructions(file);
    file.set_visibility(2, df::Visibility::Invisible);
    file.set_highlighting(2, df::Highlighting::On);
    file.set_priority(2, 0.25);
    file.set_detectability(2, df::Detectability::Detectable);
    file.set_transform(2, df::Transform2D::rotate_about(30, {1, 2}));
    const df::SegmentAttributes a = file.segment(2)->attributes;
    CHECK(a.visibility == df::Visibility::Invisible);
    CHECK(a.highlighting == df::Highlighting::On);
    CHECK(a.priority == 0.25);
    CHECK(a.detectability == df::Detectability::Detectable);
    CHECK(a.transform == df::Transform2D::rotate_about(30, {1, 2}));
    CHECK(df_test::flat_instructions(file) == before);
    CHECK(file.segment(1)->attributes == df::SegmentAttributes{});
}

TEST_CASE("A transformation with a non-finite entry fails with InvalidCoordinate") {
    df::DisplayFile file = file_with_two_closed_segments();
    require_fails_unchanged(
        file,
        [](df::DisplayFile& f) { f.set_transform(1, df::Transform2D::translate(std::nan(""), 0)); },
        ErrorCode::InvalidCoordinate, "Coordinate is not a finite number");
}

TEST_CASE("new_frame clears segment 0 and leaves named segments alone") {
    df::DisplayFile file = file_with_two_closed_segments();
    file.line({7, 7});
    file.set_color(df::colors::red);
    file.line({8, 8});
    REQUIRE(file.segment(0)->size == 3);
    file.new_frame();
    CHECK(file.segment(0)->size == 0);
    CHECK(file.segment(0)->start == 3);
    CHECK(file.free_index() == 3);
    CHECK(file.current_attributes() == df::AttributeState{}); // segment 0 starts afresh
    CHECK(file.segment(1)->size == 2);
    CHECK(file.segment(2)->size == 1);
}

TEST_CASE("new_frame while a named segment is open clears segment 0 only") {
    df::DisplayFile file;
    file.line({1, 1});
    file.create_segment(1);
    file.set_color(df::colors::red);
    file.line({2, 2});
    file.new_frame();
    CHECK(file.segment(0)->size == 0);
    CHECK(file.segment(1)->start == 0);
    CHECK(file.segment(1)->size == 2);
    CHECK(file.open_segment() == 1);
    CHECK(file.current_attributes().color == df::colors::red); // still segment 1's state
    file.line({3, 3});
    CHECK(file.segment(1)->size == 3);
}

TEST_CASE("Every successful operation changes the revision; a failed one does not") {
    df::DisplayFile file;
    auto r = file.revision();
    file.create_segment(1);
    CHECK(file.revision() != r);
    r = file.revision();
    CHECK_THROWS_AS(file.create_segment(2), df::Error);
    CHECK(file.revision() == r);
}

TEST_CASE("The contents revision changes with a segment's instructions, not its attributes") {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({1, 1});
    file.close_segment();
    const auto contents = file.segment(1)->contents_revision;
    const auto revision = file.segment(1)->revision;
    file.set_transform(1, df::Transform2D::translate(3, 4));
    file.set_priority(1, 0.5);
    file.set_highlighting(1, df::Highlighting::On);
    file.set_visibility(1, df::Visibility::Invisible);
    file.rename_segment(1, 2);
    CHECK(file.segment(2)->revision != revision);
    CHECK(file.segment(2)->contents_revision == contents);
    // Other segments' contents coming and going leave it alone too.
    file.create_segment(3);
    file.line({2, 2});
    file.close_segment();
    file.delete_segment(3);
    CHECK(file.segment(2)->contents_revision == contents);
    // New contents: a new segment, appending to segment 0, clearing it.
    file.create_segment(4);
    const auto empty = file.segment(4)->contents_revision;
    CHECK(empty != contents);
    file.line({5, 5});
    CHECK(file.segment(4)->contents_revision != empty);
    file.close_segment();
    const auto zero = file.segment(df::unnamed_segment)->contents_revision;
    file.line({6, 6});
    const auto appended = file.segment(df::unnamed_segment)->contents_revision;
    CHECK(appended != zero);
    file.new_frame();
    CHECK(file.segment(df::unnamed_segment)->contents_revision != appended);
}
