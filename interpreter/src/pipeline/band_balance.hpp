// Band balance: the share of a full frame's estimated work each thread's band gets, corrected
// frame by frame by the time each band took. The estimate (instructions, points and pixels a
// segment costs) counts work, not time: the same work can take one band a quarter longer than
// another (measured on W6 with two threads: 873 us against 700 us for equal work, and in another
// process the other way round, for reasons the estimate cannot see). A frame ends with its slowest
// band, so the shares move toward the ones that would have made the last frame's bands end
// together: a feedback on the cut, the pixels the same wherever the edges fall.
#pragma once

#include <span>

namespace df::pipeline {

// How far a band's share may move in one frame, and the least a band gets (so that every band
// keeps rows, and with them a time that says how fast it is), as fractions of an even share
// (1 / bands): one slow frame (a thread preempted) moves the cut a little, a lasting
// difference moves it all the way in a few frames.
inline constexpr double band_share_step = 0.05;
inline constexpr double band_share_least = 0.25;

// Moves shares (one per band, each at least band_share_least of an even share, summing to 1)
// toward the shares that would have made every band take equally long, given that band b took
// seconds[b] for shares[b] of the work (those shares, with any band below the least raised to
// it and the rest split in proportion): half way there, the move scaled down so that no share
// moves by more than band_share_step of an even share. The shares still sum to 1.
// Leaves them as they are unless every band took a positive, finite time (an empty band, or a
// clock that did not advance, says nothing of its speed). scratch: one double per band.
void rebalance_bands(std::span<double> shares, std::span<const double> seconds,
                     std::span<double> scratch);

} // namespace df::pipeline
