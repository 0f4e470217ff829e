// FrameClock: deadlines of a fixed timestep from one anchor.
#include <df/viewer/clock.hpp>

#include <cmath>

namespace df::viewer {

FrameClock::FrameClock(double fps) : fps_(std::isfinite(fps) && fps > 0.0 ? fps : 30.0) {}

void FrameClock::anchor(Nanoseconds now, std::int64_t frame) {
    anchor_time_ = now;
    anchor_frame_ = frame;
}

Nanoseconds FrameClock::deadline(std::int64_t frame) const {
    const double offset = std::ceil(static_cast<double>(frame - anchor_frame_) * 1e9 / fps_);
    return anchor_time_ + static_cast<Nanoseconds>(offset);
}

std::int64_t FrameClock::frame_due(Nanoseconds now) const {
    const double elapsed = static_cast<double>(now - anchor_time_) * 1e-9;
    std::int64_t frame = anchor_frame_ + static_cast<std::int64_t>(std::floor(elapsed * fps_));
    // The division above may round either way by a hair; settle it against deadline() itself
    // so that the two always agree.
    while (deadline(frame + 1) <= now) {
        ++frame;
    }
    while (deadline(frame) > now) {
        --frame;
    }
    return frame;
}

} // namespace df::viewer
