// Band balance: the shares of a frame's work that the Renderer's bands get, moved frame by
// frame toward the shares that would have made the bands end together.
#include "pipeline/band_balance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace {

void rebalance_bands(std::vector<double>& shares, const std::vector<double>& seconds) {
    std::vector<double> scratch(shares.size());
    df::pipeline::rebalance_bands(shares, seconds, scratch);
}

} // namespace

namespace {

double sum_of(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
}

// A model of the frame: band b takes cost[b] seconds per unit of work; the frame ends with its
// slowest band.
std::vector<double> times_of(const std::vector<double>& shares, const std::vector<double>& cost) {
    std::vector<double> seconds(shares.size());
    for (std::size_t b = 0; b < shares.size(); ++b) {
        seconds[b] = shares[b] * cost[b];
    }
    return seconds;
}

double frame_time(const std::vector<double>& shares, const std::vector<double>& cost) {
    const std::vector<double> seconds = times_of(shares, cost);
    return *std::max_element(seconds.begin(), seconds.end());
}

// The best frame: shares in proportion to the bands' speeds (1 / cost).
double best_frame_time(const std::vector<double>& cost) {
    double speed = 0.0;
    for (const double c : cost) {
        speed += 1.0 / c;
    }
    return 1.0 / speed;
}

} // namespace

TEST_CASE("Bands that took equally long for their shares keep their shares") {
    std::vector<double> shares{0.3, 0.7};
    rebalance_bands(shares, std::vector<double>{1e-3, 1e-3});
    CHECK(shares[0] == Approx(0.3));
    CHECK(shares[1] == Approx(0.7));

    std::vector<double> even{0.5, 0.5};
    rebalance_bands(even, std::vector<double>{1e-3, 1e-3});
    CHECK(even[0] == Approx(0.5));
    CHECK(even[1] == Approx(0.5));
}

TEST_CASE("A band that took longer gets less work next frame, by at most one step") {
    std::vector<double> shares{0.5, 0.5};
    // Band 0 took twice as long: the shares that would have ended together are 1/3 and 2/3;
    // half way there is 5/12, more than a step (5 % of an even share) away.
    rebalance_bands(shares, std::vector<double>{2e-3, 1e-3});
    CHECK(shares[0] == Approx(0.5 - 0.05 * 0.5));
    CHECK(shares[1] == Approx(0.5 + 0.05 * 0.5));

    // A small difference is taken half way.
    std::vector<double> close{0.5, 0.5};
    rebalance_bands(close, std::vector<double>{1.02e-3, 1e-3});
    const double ideal = (0.5 / 1.02e-3) / (0.5 / 1.02e-3 + 0.5 / 1e-3);
    CHECK(close[0] == Approx(0.5 + 0.5 * (ideal - 0.5)));
    CHECK(close[0] + close[1] == Approx(1.0));
}

TEST_CASE("A lasting difference in speed is followed to the best cut within a few dozen frames") {
    // Measured on W6 with two threads: equal estimated work took one band 873 us and the other
    // 700 us; and three bands of three speeds.
    for (const std::vector<double>& cost :
         {std::vector<double>{873.0, 700.0}, std::vector<double>{700.0, 873.0},
          std::vector<double>{1.0, 1.5, 0.8}, std::vector<double>{1.0, 1.0, 1.0, 3.0}}) {
        std::vector<double> shares(cost.size(), 1.0 / static_cast<double>(cost.size()));
        const double first = frame_time(shares, cost);
        for (int frame = 0; frame < 40; ++frame) {
            rebalance_bands(shares, times_of(shares, cost));
        }
        CAPTURE(cost);
        const double best = best_frame_time(cost);
        CHECK(frame_time(shares, cost) <= best * 1.005);
        CHECK(frame_time(shares, cost) < first);
        CHECK(sum_of(shares) == Approx(1.0));
    }
}

TEST_CASE("One slow frame moves the cut by one step only, and it comes back") {
    std::vector<double> shares{0.5, 0.5};
    const std::vector<double> cost{1.0, 1.0};
    // Band 1's thread lost its processor for ten times the frame.
    rebalance_bands(shares, std::vector<double>{0.5e-3, 10.5e-3});
    CHECK(shares[1] == Approx(0.5 - 0.05 * 0.5));
    for (int frame = 0; frame < 20; ++frame) {
        rebalance_bands(shares, times_of(shares, cost));
    }
    CHECK(shares[0] == Approx(0.5).margin(1e-4));
    CHECK(shares[1] == Approx(0.5).margin(1e-4));
}

TEST_CASE("Shares stay above the least, move by at most a step and sum to one whatever the times") {
    std::mt19937_64 rng(20261214);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t bands = 2 + rng() % 7;
        std::vector<double> shares(bands, 1.0 / static_cast<double>(bands));
        const double even = 1.0 / static_cast<double>(bands);
        for (int frame = 0; frame < 50; ++frame) {
            std::vector<double> seconds(bands);
            for (double& s : seconds) {
                // From a microsecond to a second: any mix of fast, slow and preempted bands.
                s = std::pow(10.0, -6.0 + 6.0 * static_cast<double>(rng() % 1000) / 1000.0);
            }
            const std::vector<double> before = shares;
            rebalance_bands(shares, seconds);
            CAPTURE(trial, frame, bands);
            REQUIRE(sum_of(shares) == Approx(1.0));
            for (std::size_t b = 0; b < bands; ++b) {
                REQUIRE(shares[b] >= df::pipeline::band_share_least * even * (1.0 - 1e-9));
                REQUIRE(std::abs(shares[b] - before[b]) <=
                        df::pipeline::band_share_step * even + 1e-12);
            }
        }
    }
}

TEST_CASE("Times that say nothing of a band's speed leave the shares as they were") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double infinity = std::numeric_limits<double>::infinity();
    for (const std::vector<double>& seconds :
         {std::vector<double>{0.0, 1e-3}, std::vector<double>{1e-3, -1e-3},
          std::vector<double>{nan, 1e-3}, std::vector<double>{1e-3, infinity},
          std::vector<double>{1e-3}, std::vector<double>{1e-3, 1e-3, 1e-3}}) {
        std::vector<double> shares{0.4, 0.6};
        rebalance_bands(shares, seconds);
        CAPTURE(seconds);
        CHECK(shares[0] == 0.4);
        CHECK(shares[1] == 0.6);
    }
    std::vector<double> one{1.0};
    rebalance_bands(one, std::vector<double>{1e-3});
    CHECK(one[0] == 1.0);
}
