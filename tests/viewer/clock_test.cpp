// FrameClock: fixed-timestep deadlines from one anchor; no drift however long it runs.
#include <df/viewer/clock.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

using namespace df::viewer;

TEST_CASE("Frame k is due k/fps after the anchor, rounded up to a nanosecond", "[viewer][clock]") {
    FrameClock clock(30.0);
    clock.anchor(1'000, 0);
    CHECK(clock.deadline(0) == 1'000);
    CHECK(clock.deadline(1) == 1'000 + 33'333'334);
    CHECK(clock.deadline(3) == 1'000 + 100'000'000);
    CHECK(clock.deadline(1800) == 1'000 + 60'000'000'000);
}

TEST_CASE("frame_due is the latest frame whose deadline has passed", "[viewer][clock]") {
    for (double fps : {24.0, 25.0, 29.97, 30.0, 60.0, 144.0, 7.0}) {
        CAPTURE(fps);
        FrameClock clock(fps);
        clock.anchor(123'456'789, 40);
        for (std::int64_t k = 40; k < 40 + 5000; k += 7) {
            const Nanoseconds d = clock.deadline(k);
            CHECK(clock.frame_due(d) == k);
            CHECK(clock.frame_due(d - 1) == k - 1);
        }
    }
}

TEST_CASE("A bad rate counts as 30 fps", "[viewer][clock]") {
    CHECK(FrameClock(0.0).fps() == 30.0);
    CHECK(FrameClock(-5.0).fps() == 30.0);
    CHECK(FrameClock(1.0 / 0.0).fps() == 30.0);
}

TEST_CASE("A minute of playback with jittery wake-ups neither drifts nor loses frames",
          "[viewer][clock]") {
    // The shell's loop with a fake clock: sleep until the next deadline, wake up late by a
    // random 0 … 3 ms (the scheduler), sometimes take 50 ms for a frame (a hiccup).
    const std::uint32_t seed = 20240611;
    CAPTURE(seed);
    std::mt19937 random(seed);
    std::uniform_int_distribution<Nanoseconds> late(0, 3'000'000);
    std::uniform_int_distribution<int> hiccup(0, 99);
    FrameClock clock(30.0);
    Nanoseconds now = 5'000'000'000;
    clock.anchor(now, 0);
    std::int64_t shown = 0;
    std::int64_t skipped = 0;
    while (now < 5'000'000'000 + 60'000'000'000) {
        const std::int64_t due = clock.frame_due(now);
        REQUIRE(due >= shown);
        skipped += due > shown + 1 ? due - shown - 1 : 0;
        shown = due;
        now += hiccup(random) == 0 ? 50'000'000 : 2'000'000; // drawing the frame
        const Nanoseconds deadline = clock.deadline(shown + 1);
        if (deadline > now) {
            now = deadline;
        }
        now += late(random);
    }
    // After a minute the frame due is the one a perfect clock names: elapsed × 30 fps, in
    // integers, with no error piled up over the 1800 deadlines.
    const Nanoseconds elapsed = now - 5'000'000'000;
    CHECK(elapsed >= 60'000'000'000);
    CHECK(clock.frame_due(now) == elapsed * 3 / 100'000'000);
    CHECK(shown >= 1799);
    // Late frames are skipped, not queued up: only the hiccups cost frames.
    CHECK(skipped < 60);
}

TEST_CASE("Re-anchoring (a pause) continues from the frame it was anchored at", "[viewer][clock]") {
    FrameClock clock(25.0);
    clock.anchor(0, 0);
    CHECK(clock.frame_due(1'000'000'000) == 25);
    // Paused at 25 for 10 s, then resumed.
    clock.anchor(11'000'000'000, 25);
    CHECK(clock.frame_due(11'000'000'000) == 25);
    CHECK(clock.frame_due(11'040'000'000) == 26);
    CHECK(clock.deadline(26) == 11'040'000'000);
}
