// Model-based test: random operation sequences applied both to the DisplayFile and to a
// deliberately simple reference model (a map from name to a vector of instructions), compared
// after every step, with the store's invariants checked.
#include "display_file_checks.hpp"

#include <df/display_file.hpp>
#include <df/names.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

// The contract written as plainly as possible.
struct Model {
    struct Seg {
        std::vector<std::string> instructions;
        df::SegmentAttributes attributes;
    };
    std::map<df::SegmentName, Seg> segments{{0, {}}};
    std::vector<df::SegmentName> order{0}; // store order
    std::optional<df::SegmentName> open;
    df::Color color = df::colors::white; // the receiving segment's current color

    static bool valid(df::SegmentName n) { return n >= 1 && n <= 2147483647; }
    df::SegmentName receiving() const { return open ? *open : 0; }

    std::optional<df::ErrorCode> create(df::SegmentName n) {
        if (open)
            return df::ErrorCode::SegmentStillOpen;
        if (!valid(n))
            return df::ErrorCode::InvalidName;
        if (segments.contains(n))
            return df::ErrorCode::NameExists;
        segments[n] = {};
        order.push_back(n);
        open = n;
        color = df::colors::white;
        return std::nullopt;
    }
    std::optional<df::ErrorCode> close() {
        if (!open)
            return df::ErrorCode::NoSegmentOpen;
        segments[0].instructions.clear();
        order.erase(std::find(order.begin(), order.end(), 0));
        order.push_back(0);
        open.reset();
        color = df::colors::white;
        return std::nullopt;
    }
    std::optional<df::ErrorCode> remove(df::SegmentName n) {
        if (!valid(n))
            return df::ErrorCode::InvalidName;
        if (open == n)
            return df::ErrorCode::DeleteOpenSegment;
        if (!segments.contains(n))
            return df::ErrorCode::NoSuchSegment;
        segments.erase(n);
        order.erase(std::find(order.begin(), order.end(), n));
        return std::nullopt;
    }
    std::optional<df::ErrorCode> rename(df::SegmentName a, df::SegmentName b) {
        if (!valid(a) || !valid(b))
            return df::ErrorCode::InvalidNames;
        if (open == a || open == b)
            return df::ErrorCode::SegmentsStillOpen;
        if (!segments.contains(a))
            return df::ErrorCode::NoSuchSegment;
        if (segments.contains(b))
            return df::ErrorCode::NameExists;
        segments[b] = segments[a];
        segments.erase(a);
        std::replace(order.begin(), order.end(), a, b);
        return std::nullopt;
    }
    void new_frame() {
        segments[0].instructions.clear();
        if (!open)
            color = df::colors::white;
    }
    std::optional<df::ErrorCode> priority(df::SegmentName n, double p) {
        if (!valid(n))
            return df::ErrorCode::InvalidName;
        if (!segments.contains(n))
            return df::ErrorCode::NoSuchSegment;
        if (!(p >= 0 && p <= 1))
            return df::ErrorCode::InvalidPriority;
        segments[n].attributes.priority = p;
        return std::nullopt;
    }
    std::optional<df::ErrorCode> visible(df::SegmentName n, df::Visibility v) {
        if (!valid(n))
            return df::ErrorCode::InvalidName;
        if (!segments.contains(n))
            return df::ErrorCode::NoSuchSegment;
        segments[n].attributes.visibility = v;
        return std::nullopt;
    }
    std::optional<df::ErrorCode> line(double x, double y, const std::string& text) {
        if (!std::isfinite(x) || !std::isfinite(y))
            return df::ErrorCode::InvalidCoordinate;
        segments[receiving()].instructions.push_back(text);
        return std::nullopt;
    }
    void set_color(df::Color c, const std::string& text) {
        if (c == color)
            return;
        segments[receiving()].instructions.push_back(text);
        color = c;
    }
};

void check_equal(const df::DisplayFile& file, const Model& model) {
    // The invariants: segments tile the used store, the free index is the sum of the sizes.
    std::size_t expected_start = 0;
    std::size_t total = 0;
    const auto rows = file.segments();
    REQUIRE(rows.size() == model.order.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const df::Segment& row = rows[i];
        CAPTURE(i, row.name);
        REQUIRE(row.name == model.order[i]);
        REQUIRE(row.start == expected_start);
        const Model::Seg& seg = model.segments.at(row.name);
        REQUIRE(row.size == seg.instructions.size());
        REQUIRE(row.attributes == seg.attributes);
        const df::SegmentView view = file.view(row);
        for (std::size_t k = 0; k < row.size; ++k) {
            REQUIRE(std::string(df::opcode_name(view.instructions[k])) + " " +
                        df::format_operands(view, view.instructions[k]) ==
                    seg.instructions[k]);
        }
        expected_start += row.size;
        total += row.size;
    }
    REQUIRE(file.free_index() == total);
    REQUIRE(file.open_segment() == model.open);
    REQUIRE(file.current_attributes().color == model.color);
}

template <class Call>
std::optional<df::ErrorCode> outcome(Call&& call) {
    try {
        call();
        return std::nullopt;
    } catch (const df::Error& e) {
        return e.code();
    }
}

} // namespace

TEST_CASE("Random operation sequences agree with the reference model after every step") {
    const std::uint64_t seed = 20261213;
    std::mt19937_64 rng(seed);
    auto pick = [&](int n) {
        return static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    };
    const df::Color palette[] = {df::colors::white, df::colors::red, df::colors::green};
    int sequences = 0;
    for (int sequence = 0; sequence < 2000; ++sequence) {
        df::DisplayFile file;
        Model model;
        for (int step = 0; step < 60; ++step) {
            // Names mostly in a small range so that collisions happen; sometimes invalid.
            auto name = [&]() -> df::SegmentName {
                const int r = pick(20);
                if (r == 0)
                    return 0;
                if (r == 1)
                    return -3;
                if (r == 2)
                    return 2147483648LL;
                return 1 + pick(6);
            };
            const int what = pick(10);
            CAPTURE(seed, sequence, step, what);
            std::optional<df::ErrorCode> expected;
            std::optional<df::ErrorCode> actual;
            const df::DisplayFile before = file;
            switch (what) {
            case 0: {
                const auto n = name();
                expected = model.create(n);
                actual = outcome([&] { file.create_segment(n); });
                break;
            }
            case 1:
                expected = model.close();
                actual = outcome([&] { file.close_segment(); });
                break;
            case 2: {
                const auto n = name();
                expected = model.remove(n);
                actual = outcome([&] { file.delete_segment(n); });
                break;
            }
            case 3: {
                const auto a = name();
                const auto b = name();
                expected = model.rename(a, b);
                actual = outcome([&] { file.rename_segment(a, b); });
                break;
            }
            case 4:
                model.new_frame();
                file.new_frame();
                break;
            case 5: {
                const auto n = name();
                const double p = pick(5) == 0 ? 1.5 : pick(11) / 10.0;
                expected = model.priority(n, p);
                actual = outcome([&] { file.set_priority(n, p); });
                break;
            }
            case 6: {
                const auto n = name();
                const auto v = pick(2) ? df::Visibility::Visible : df::Visibility::Invisible;
                expected = model.visible(n, v);
                actual = outcome([&] { file.set_visibility(n, v); });
                break;
            }
            case 7: {
                const df::Color c = palette[pick(3)];
                model.set_color(c, "color " + df::color_name(c));
                file.set_color(c);
                break;
            }
            default: {
                const double x = pick(15) == 0 ? std::nan("") : pick(100);
                const double y = pick(100);
                expected =
                    model.line(x, y, "line " + df::format_number(x) + " " + df::format_number(y));
                actual = outcome([&] { file.line({x, y}); });
                break;
            }
            }
            REQUIRE(actual == expected);
            if (actual) {
                REQUIRE(file == before); // a failed call changes nothing
            }
            check_equal(file, model);
        }
        ++sequences;
    }
    CHECK(sequences == 2000);
}
