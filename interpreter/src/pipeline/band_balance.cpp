#include "pipeline/band_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace df::pipeline {

void rebalance_bands(std::span<double> shares, std::span<const double> seconds,
                     std::span<double> scratch) {
    const std::size_t bands = shares.size();
    if (bands < 2 || seconds.size() != bands || scratch.size() != bands) {
        return;
    }
    // Band b did shares[b] of the work at shares[b] / seconds[b] a second; given the same
    // speeds, shares in proportion to them end together.
    double speed_sum = 0.0;
    for (std::size_t b = 0; b < bands; ++b) {
        if (!(seconds[b] > 0.0) || !std::isfinite(seconds[b]) || !(shares[b] > 0.0)) {
            return;
        }
        speed_sum += shares[b] / seconds[b];
    }
    if (!(speed_sum > 0.0) || !std::isfinite(speed_sum)) {
        return;
    }
    const double even = 1.0 / static_cast<double>(bands);
    const double least = band_share_least * even;
    // The target: those shares, with every band raised to the least share and the rest of the
    // work split among the others in proportion to their speeds (a band raised may push
    // another below the least: at most `bands` rounds).
    const auto ideal = [&](std::size_t b) {
        return shares[b] / seconds[b] / speed_sum;
    };
    std::span<double> target = scratch;
    for (std::size_t b = 0; b < bands; ++b) {
        target[b] = ideal(b);
    }
    for (std::size_t round = 0; round < bands; ++round) {
        double raised = 0.0; // the work the bands at the least share take
        double free = 0.0;   // the other bands' part of the ideal shares
        for (std::size_t b = 0; b < bands; ++b) {
            if (target[b] <= least) {
                raised += least;
            } else {
                free += ideal(b);
            }
        }
        bool below = false;
        for (std::size_t b = 0; b < bands; ++b) {
            if (target[b] <= least) {
                target[b] = least;
                continue;
            }
            target[b] = ideal(b) * (1.0 - raised) / free;
            below = below || target[b] <= least;
        }
        if (!below) {
            break;
        }
    }
    // Half way to the target, the whole move scaled down (so that the shares still sum to 1)
    // until no band moves by more than a step.
    const double step = band_share_step * even;
    double largest = 0.0;
    for (std::size_t b = 0; b < bands; ++b) {
        largest = std::max(largest, std::abs(0.5 * (target[b] - shares[b])));
    }
    const double scale = largest > step ? step / largest : 1.0;
    double sum = 0.0;
    for (std::size_t b = 0; b < bands; ++b) {
        shares[b] = std::max(least, shares[b] + scale * 0.5 * (target[b] - shares[b]));
        sum += shares[b];
    }
    for (double& share : shares) {
        share /= sum; // rounding only
    }
}

} // namespace df::pipeline
