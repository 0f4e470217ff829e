// The benchmark workloads: the generator is splitmix64 as published, every workload keeps to
// the ranges of workloads.md, a quick workload is a prefix of the full one, the display-file
// builders record one color change per primitive, and W7 moves its objects in round robin.
#include "workloads/workloads.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <variant>

using df::bench::make_workload;
using df::bench::WorkloadId;
using df::bench::WorkloadSize;

namespace {

constexpr int w = df::bench::frame_width;
constexpr int h = df::bench::frame_height;

std::size_t count_of_index(const df::DisplayFile& file, std::size_t index) {
    std::size_t n = 0;
    for (const df::Instruction& instruction : file.instructions()) {
        n += instruction.index() == index;
    }
    return n;
}

} // namespace

TEST_CASE("SplitMix64 seeded with 0 gives the published first outputs") {
    df::bench::SplitMix64 random(0);
    CHECK(random.next() == 0xE220A8397B1DCDAFu);
    CHECK(random.next() == 0x6E789E6AA1B965F4u);
    CHECK(random.next() == 0x06C45D188009454Fu);
}

TEST_CASE("range is inclusive at both ends and unit is at least 0 and below 1") {
    df::bench::SplitMix64 random;
    bool saw_lo = false;
    bool saw_hi = false;
    for (int i = 0; i < 10'000; ++i) {
        const int v = random.range(-3, 3);
        REQUIRE(v >= -3);
        REQUIRE(v <= 3);
        saw_lo = saw_lo || v == -3;
        saw_hi = saw_hi || v == 3;
        const double u = random.unit();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
    }
    CHECK(saw_lo);
    CHECK(saw_hi);
}

TEST_CASE("Every workload color is opaque and has each channel at least 0x40") {
    df::bench::SplitMix64 random;
    for (int i = 0; i < 1000; ++i) {
        const df::Color c = random.color();
        REQUIRE(c.alpha() == 0xFF);
        REQUIRE((c.argb & 0x404040u) == 0x404040u);
    }
}

TEST_CASE("The line workloads keep to their ranges; W2's segments are short and not empty") {
    const auto w1 = make_workload(WorkloadId::W1);
    REQUIRE(w1.lines.size() == 100'000);
    for (const auto& s : w1.lines) {
        REQUIRE((s.x0 >= 0 && s.x0 < w && s.x1 >= 0 && s.x1 < w));
        REQUIRE((s.y0 >= 0 && s.y0 < h && s.y1 >= 0 && s.y1 < h));
    }
    const auto w1c = make_workload(WorkloadId::W1c);
    int inside = 0;
    for (const auto& s : w1c.lines) {
        REQUIRE((s.x0 >= -w && s.x0 < 2 * w && s.y0 >= -h && s.y0 < 2 * h));
        inside += s.x0 >= 0 && s.x0 < w && s.y0 >= 0 && s.y0 < h;
    }
    CHECK(inside < 20'000); // about 1/9 of the start points fall in the frame
    const auto w2 = make_workload(WorkloadId::W2);
    for (const auto& s : w2.lines) {
        const int dx = s.x1 - s.x0;
        const int dy = s.y1 - s.y0;
        REQUIRE((s.x0 >= 20 && s.x0 <= w - 21 && s.y0 >= 20 && s.y0 <= h - 21));
        REQUIRE((dx != 0 || dy != 0));
        REQUIRE(dx * dx + dy * dy <= 400);
    }
}

TEST_CASE("W3's polygons have 3 to 12 vertices inside a 200x200 box within the frame") {
    const auto w3 = make_workload(WorkloadId::W3);
    REQUIRE(w3.polygons.size() == 10'000);
    for (const auto& p : w3.polygons) {
        REQUIRE((p.count >= 3 && p.count <= 12));
        double x0 = w;
        double x1 = 0;
        double y0 = h;
        double y1 = 0;
        for (std::uint32_t k = 0; k < p.count; ++k) {
            const df::Point v = w3.vertices[p.first + k];
            x0 = std::min(x0, v.x);
            x1 = std::max(x1, v.x);
            y0 = std::min(y0, v.y);
            y1 = std::max(y1, v.y);
        }
        REQUIRE((x0 >= 0 && x1 <= w && y0 >= 0 && y1 <= h));
        REQUIRE((x1 - x0 < 200 && y1 - y0 < 200));
    }
}

TEST_CASE("W4o and W4f are the same circles; W5r's bars lie in the frame") {
    const auto outline = make_workload(WorkloadId::W4o);
    const auto filled = make_workload(WorkloadId::W4f);
    REQUIRE(outline.circles.size() == 10'000);
    REQUIRE(filled.circles.size() == outline.circles.size());
    for (std::size_t i = 0; i < outline.circles.size(); ++i) {
        REQUIRE(outline.circles[i].x == filled.circles[i].x);
        REQUIRE(outline.circles[i].radius == filled.circles[i].radius);
        REQUIRE((outline.circles[i].radius >= 5 && outline.circles[i].radius <= 100));
    }
    const auto bars = make_workload(WorkloadId::W5r);
    REQUIRE(bars.rects.size() == 1'000);
    for (const auto& r : bars.rects) {
        REQUIRE((r.x >= 0 && r.x + r.width <= w && r.y >= 0 && r.y + r.height <= h));
    }
}

TEST_CASE("A quick workload is the first 1 % of the full one") {
    const auto full = make_workload(WorkloadId::W1c);
    const auto quick = make_workload(WorkloadId::W1c, WorkloadSize::Quick);
    REQUIRE(quick.lines.size() == 1'000);
    for (std::size_t i = 0; i < quick.lines.size(); ++i) {
        REQUIRE(quick.lines[i].x1 == full.lines[i].x1);
        REQUIRE(quick.lines[i].color == full.lines[i].color);
    }
}

TEST_CASE("The W1 display file holds a color, a move and a line per segment, in one segment") {
    const auto w1 = make_workload(WorkloadId::W1, WorkloadSize::Quick);
    const df::DisplayFile file = df::bench::record_primitives(w1);
    // The unnamed segment 0 is always in the table, and stays empty.
    REQUIRE(file.segments().size() == 2);
    CHECK(file.segment(0)->size == 0);
    CHECK(file.segment(1)->size == file.instructions().size());
    const auto n = w1.lines.size();
    CHECK(count_of_index(file, df::Instruction(df::op::Move{}).index()) == n);
    CHECK(count_of_index(file, df::Instruction(df::op::Line{}).index()) == n);
    // Random colors hardly ever repeat, so every primitive changes the color.
    CHECK(count_of_index(file, df::Instruction(df::op::SetColor{}).index()) == n);
}

TEST_CASE("The W3 display file sets the fill before each polygon") {
    const auto w3 = make_workload(WorkloadId::W3, WorkloadSize::Quick);
    const df::DisplayFile file = df::bench::record_primitives(w3);
    const auto n = w3.polygons.size();
    CHECK(count_of_index(file, df::Instruction(df::op::Polygon{}).index()) == n);
    CHECK(count_of_index(file, df::Instruction(df::op::SetFill{}).index()) == n);
}

TEST_CASE("W5c records nothing: rendering it is one clear") {
    const auto clear = make_workload(WorkloadId::W5c);
    CHECK(df::bench::record_primitives(clear).instructions().empty());
    CHECK(clear.background.opaque());
}

TEST_CASE("The W6 scene has one segment per object, with the object's transform") {
    const auto w6 = make_workload(WorkloadId::W6);
    REQUIRE(w6.objects.size() == 1'000);
    df::bench::SceneState state(w6);
    const df::DisplayFile file = df::bench::record_scene(w6, state);
    REQUIRE(file.segments().size() == 1'001); // and the unnamed segment 0
    for (const auto& o : w6.objects) {
        REQUIRE(o.outline.size() == 51);
        REQUIRE(o.outline.front() == o.outline.back());
        for (const df::Point& p : o.outline) {
            const double r = std::hypot(p.x, p.y);
            REQUIRE((r >= 20.0 - 1e-9 && r <= 60.0 + 1e-9));
        }
    }
    CHECK(file.segment(7)->attributes.transform == state.transform(6));
    CHECK(state.advance().size() == 1'000);
    const df::Point p = state.transform(0).apply({0, 0});
    CHECK(p.x == Approx(w6.objects[0].translation.x));
}

TEST_CASE("W7 moves 10 objects a frame in round robin, and only their transforms change") {
    const auto w7 = make_workload(WorkloadId::W7);
    df::bench::SceneState state(w7);
    df::DisplayFile file = df::bench::record_scene(w7, state);
    const df::Transform2D before = state.transform(10);
    const auto first = state.advance();
    REQUIRE(first.size() == 10);
    CHECK(first[0] == 0);
    CHECK(first[9] == 9);
    df::bench::pose_scene(file, state, first);
    CHECK(file.segment(1)->attributes.transform == state.transform(0));
    const auto second = state.advance();
    CHECK(second[0] == 10);
    CHECK(state.transform(999) == df::bench::SceneState(w7).transform(999));
    CHECK(file.segment(11)->attributes.transform == before);
    for (int f = 2; f < 100; ++f) {
        state.advance();
    }
    CHECK(state.advance()[0] == 0); // frame 101 starts the second round
}
