// FrameClock: fixed-timestep pacing. Frame k is due at anchor + (k − anchor_frame) / fps on a
// monotonic clock; every deadline is computed from the anchor, never by adding up periods,
// so rounding does not accumulate and playback does not drift however long it runs.
#pragma once

#include <cstdint>

namespace df::viewer {

// Nanoseconds of a monotonic clock (std::chrono::steady_clock in the shell, anything in tests).
using Nanoseconds = std::int64_t;

class FrameClock {
public:
    // fps must be positive and finite; anything else counts as 30.
    explicit FrameClock(double fps = 30.0);

    // From now on, `frame` is due at `now` (playback starts, resumes or jumps).
    void anchor(Nanoseconds now, std::int64_t frame);

    // The moment frame is due.
    Nanoseconds deadline(std::int64_t frame) const;
    // The latest frame whose deadline is not after now: frame_due(deadline(k)) == k.
    std::int64_t frame_due(Nanoseconds now) const;

    double fps() const { return fps_; }

private:
    double fps_;
    Nanoseconds anchor_time_ = 0;
    std::int64_t anchor_frame_ = 0;
};

} // namespace df::viewer
