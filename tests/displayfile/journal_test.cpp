// The change journal (DisplayFile::changes_since): what it lists against the difference of two
// snapshots of the segment table, when it says it does not know, and its copies and moves.
#include <df/display_file.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace {

struct RowState {
    df::SegmentName name = 0;
    std::uint64_t revision = 0;
};

// A remembered revision: the stamp a renderer keeps, the table as it was then, and what was
// done since (table changes, and an upper bound on the journal's entries).
struct Remembered {
    std::uint64_t epoch = 0;
    std::uint64_t revision = 0;
    std::vector<RowState> rows;
    bool table_changed = false;
    std::size_t changes = 0;
    // Appends to one segment in a row share an entry: a revision taken right after an append
    // is lost when the next change appends to the same segment.
    std::optional<df::SegmentName> appended_to;
    bool changed_since = false;
    bool joined = false;
};

std::vector<RowState> table_of(const df::DisplayFile& file) {
    std::vector<RowState> rows;
    for (const df::Segment& row : file.segments()) {
        rows.push_back({row.name, row.revision});
    }
    return rows;
}

Remembered remember(const df::DisplayFile& file) {
    Remembered then;
    then.epoch = file.journal_epoch();
    then.revision = file.revision();
    then.rows = table_of(file);
    return then;
}

bool lists(std::span<const std::size_t> listed, std::size_t row) {
    return std::find(listed.begin(), listed.end(), row) != listed.end();
}

// Whether the journal's answer for `then` holds: the table has the same names in the same
// places, every row whose revision changed is listed, and a listed row that did not change
// can only be segment 0 (new_frame notes it even when it was empty).
void check_answer(const df::DisplayFile& file, const Remembered& then,
                  std::span<const std::size_t> listed) {
    const std::vector<RowState> now = table_of(file);
    REQUIRE(now.size() == then.rows.size());
    for (std::size_t i = 0; i < now.size(); ++i) {
        CAPTURE(i);
        REQUIRE(now[i].name == then.rows[i].name);
        if (now[i].revision != then.rows[i].revision) {
            REQUIRE(lists(listed, i));
        }
    }
    for (const std::size_t i : listed) {
        REQUIRE(i < now.size());
        if (now[i].revision == then.rows[i].revision) {
            REQUIRE(now[i].name == df::unnamed_segment);
        }
    }
}

} // namespace

TEST_CASE("The journal lists every row changed since a revision it remembers, on random edits") {
    const std::uint64_t seed = 20261213;
    std::mt19937_64 rng(seed);
    df::DisplayFile file;
    for (df::SegmentName n = 1; n <= 12; ++n) {
        file.create_segment(n);
        file.line({static_cast<double>(n), 0});
        file.close_segment();
    }
    std::vector<Remembered> remembered;
    std::size_t answered = 0;
    std::size_t refused = 0;
    std::optional<df::SegmentName> last_append; // when the last change was an append
    for (int step = 0; step < 4000; ++step) {
        CAPTURE(seed, step);
        if (rng() % 5 == 0) {
            remembered.push_back(remember(file));
            remembered.back().appended_to = last_append;
            if (remembered.size() > 8) {
                remembered.erase(remembered.begin());
            }
        }
        const auto n = static_cast<df::SegmentName>(1 + rng() % 16);
        const bool exists = file.contains(n);
        const bool open = file.open_segment().has_value();
        bool table_change = false;
        const std::uint64_t revision_before = file.revision();
        const df::SegmentName receiving = file.open_segment().value_or(df::unnamed_segment);
        bool append = false;
        const auto op = rng() % 12;
        CAPTURE(op);
        try {
            switch (op) {
            case 0:
                file.set_transform(n,
                                   df::Transform2D::translate(static_cast<double>(rng() % 9), 0));
                break;
            case 1:
                file.set_visibility(n, rng() % 2 ? df::Visibility::Visible
                                                 : df::Visibility::Invisible);
                break;
            case 2:
                file.set_priority(n, static_cast<double>(rng() % 5) / 4);
                break;
            case 3:
                file.set_highlighting(n, rng() % 2 ? df::Highlighting::On : df::Highlighting::Off);
                break;
            case 4:
                file.set_detectability(n, df::Detectability::Detectable);
                break;
            case 5: // into the open segment or segment 0
                append = true;
                file.line({static_cast<double>(rng() % 50), static_cast<double>(rng() % 50)});
                break;
            case 6:
                file.new_frame();
                break;
            case 7:
                if (rng() % 4 == 0) {
                    table_change = !open && !exists;
                    file.create_segment(n);
                }
                break;
            case 8:
                if (rng() % 3 == 0) {
                    table_change = open;
                    file.close_segment();
                }
                break;
            case 9:
                if (rng() % 4 == 0) {
                    table_change = exists && file.open_segment() != n;
                    file.delete_segment(n);
                }
                break;
            case 10:
                if (rng() % 4 == 0) {
                    const auto to = static_cast<df::SegmentName>(1 + rng() % 16);
                    table_change = exists && !file.contains(to) && file.open_segment() != n &&
                                   file.open_segment() != to;
                    file.rename_segment(n, to);
                }
                break;
            default:
                file.set_transform(
                    n, df::Transform2D::rotate_about(static_cast<double>(rng() % 360), {0, 0}));
                break;
            }
        } catch (const df::Error&) {
            table_change = false; // a failed call changes nothing, the journal included
        }
        const bool changed = file.revision() != revision_before;
        for (Remembered& then : remembered) {
            if (changed && !then.changed_since) {
                then.changed_since = true;
                then.joined = append && then.appended_to == receiving;
            }
            then.table_changed = then.table_changed || table_change;
            ++then.changes;
            CAPTURE(then.changes, then.joined, then.changed_since);
            const auto listed = file.changes_since(then.epoch, then.revision);
            if (then.table_changed) {
                REQUIRE_FALSE(listed);
            } else if (then.changes < df::DisplayFile::journal_capacity / 2 && !then.joined) {
                REQUIRE(listed);
            }
            if (listed) {
                CHECK_FALSE(then.joined);
                check_answer(file, then, *listed);
                ++answered;
            } else {
                ++refused;
            }
        }
        if (changed) {
            last_append = append ? std::optional<df::SegmentName>(receiving) : std::nullopt;
        }
    }
    CHECK(answered > 1000);
    CHECK(refused > 100);
}

TEST_CASE("A copy or a move of a display file never answers for the original's revisions") {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({10, 10});
    file.close_segment();
    const Remembered then = remember(file);
    file.set_transform(1, df::Transform2D::translate(1, 0));

    df::DisplayFile copy = file;
    CHECK(copy.journal_epoch() != file.journal_epoch());
    CHECK_FALSE(copy.changes_since(then.epoch, then.revision));
    REQUIRE(file.changes_since(then.epoch, then.revision));
    CHECK(file.changes_since(then.epoch, then.revision)->size() == 1);
    // The copy's own revisions are answered for from then on.
    const Remembered copied = remember(copy);
    copy.set_transform(1, df::Transform2D::translate(2, 0));
    REQUIRE(copy.changes_since(copied.epoch, copied.revision));
    check_answer(copy, copied, *copy.changes_since(copied.epoch, copied.revision));

    df::DisplayFile assigned;
    assigned = file;
    CHECK_FALSE(assigned.changes_since(then.epoch, then.revision));

    const Remembered before_move = remember(file);
    df::DisplayFile moved = std::move(file);
    CHECK_FALSE(moved.changes_since(before_move.epoch, before_move.revision));
    CHECK(moved.journal_epoch() != before_move.epoch);
    // The moved-from object is another history too (its rows are gone).
    CHECK(file.journal_epoch() != before_move.epoch);
    CHECK_FALSE(file.changes_since(before_move.epoch, before_move.revision));

    df::DisplayFile target;
    const Remembered target_then = remember(target);
    target = std::move(moved);
    CHECK_FALSE(target.changes_since(target_then.epoch, target_then.revision));
    CHECK_FALSE(target.changes_since(before_move.epoch, before_move.revision));
}

TEST_CASE("A failed operation leaves the journal's answer as it was") {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({10, 10});
    file.close_segment();
    file.create_segment(2);
    file.close_segment();
    const Remembered then = remember(file);
    CHECK_THROWS_AS(file.set_transform(7, df::Transform2D::translate(1, 0)), df::Error);
    CHECK_THROWS_AS(file.rename_segment(1, 2), df::Error);
    CHECK_THROWS_AS(file.delete_segment(9), df::Error);
    CHECK_THROWS_AS(file.set_priority(1, 2.0), df::Error);
    const auto listed = file.changes_since(then.epoch, then.revision);
    REQUIRE(listed);
    CHECK(listed->empty());
}

TEST_CASE("The journal forgets its oldest changes once it holds journal_capacity of them") {
    df::DisplayFile file;
    for (df::SegmentName n = 1; n <= 2; ++n) {
        file.create_segment(n);
        file.line({10, 10});
        file.close_segment();
    }
    const Remembered oldest = remember(file);
    std::optional<Remembered> recent;
    for (std::size_t k = 0; k <= df::DisplayFile::journal_capacity; ++k) {
        // Two rows in turn: changes of one row in a row share an entry.
        file.set_transform(1 + static_cast<df::SegmentName>(k % 2),
                           df::Transform2D::translate(static_cast<double>(k), 0));
        if (k == df::DisplayFile::journal_capacity - 10) {
            recent = remember(file);
        }
    }
    CHECK_FALSE(file.changes_since(oldest.epoch, oldest.revision));
    REQUIRE(recent);
    const auto listed = file.changes_since(recent->epoch, recent->revision);
    REQUIRE(listed);
    CHECK(listed->size() == 10);
    check_answer(file, *recent, *listed);

    // One segment moved frame after frame: each frame's revision is answered for.
    for (int frame = 0; frame < 10; ++frame) {
        const Remembered last = remember(file);
        file.set_transform(1, df::Transform2D::translate(static_cast<double>(frame), 1));
        const auto moved = file.changes_since(last.epoch, last.revision);
        REQUIRE(moved);
        CHECK(moved->size() == 1);
    }

    // Appends to one segment in a row take one entry (building a segment does not fill it).
    const Remembered before = remember(file);
    for (int k = 0; k < 1000; ++k) {
        file.line({static_cast<double>(k), 1}); // into segment 0
    }
    const auto built = file.changes_since(before.epoch, before.revision);
    REQUIRE(built);
    REQUIRE(built->size() == 1);
    check_answer(file, before, *built);
}
