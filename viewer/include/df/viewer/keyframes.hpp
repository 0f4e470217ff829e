// Keyframe tracks for C++ animations: a value (a number or a point) given at key times and
// interpolated between them, linearly or with ease-in-out (slow in, slow out). Keyframed image
// transformations are the script library's df::KeyframeTrack and df::Timeline
// (<df/keyframes.hpp>), usable from C++ as they are.
#pragma once

#include <df/geometry.hpp>
#include <df/keyframes.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace df::viewer {

// The script library's timing (Ease::Linear, Ease::InOut: smoothstep 3u² − 2u³, zero speed
// at both keys), so that a C++ track and a script's `ease` mean the same.
using Ease = ::df::Ease;

// The eased fraction of an interval: u in [0, 1] (clamped) → [0, 1].
inline double eased(Ease ease, double u) {
    return ::df::ease_fraction(ease, u);
}

constexpr double interpolate(double a, double b, double u) {
    return a + (b - a) * u;
}
constexpr Point interpolate(Point a, Point b, double u) {
    return {interpolate(a.x, b.x, u), interpolate(a.y, b.y, u)};
}

// Keys (time, value, ease) in time order. The ease of a key shapes the interval that ends at
// it (how the value arrives there), as a script's `ease` applies to the keys that follow it.
// Before the first key and after the last one the nearest key's value holds. Keys at equal
// times make a jump: the later one holds from that time on.
template <class T>
class Track {
public:
    struct Key {
        double time = 0.0;
        T value{};
        Ease ease = Ease::Linear;
    };

    Track() = default;

    // Adds a key, keeping the keys in time order (a key at the time of an existing one goes
    // after it). Returns *this, so that tracks are written as chains of key() calls.
    Track& key(double time, T value, Ease ease = Ease::Linear) {
        const auto after = std::upper_bound(keys_.begin(), keys_.end(), time,
                                            [](double t, const Key& k) { return t < k.time; });
        keys_.insert(after, Key{time, value, ease});
        return *this;
    }

    // The value at time t; T{} when the track has no key.
    T at(double t) const {
        if (keys_.empty()) {
            return T{};
        }
        if (std::isnan(t)) {
            return keys_.front().value;
        }
        return value_at_or_after(t);
    }

    // The time of the last key (0 when there is none): the track's length.
    double duration() const { return keys_.empty() ? 0.0 : keys_.back().time; }
    const std::vector<Key>& keys() const { return keys_; }

private:
    T value_at_or_after(double t) const {
        // The first key later than t ends the interval t lies in.
        const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                           [](double time, const Key& k) { return time < k.time; });
        if (next == keys_.end()) {
            return keys_.back().value;
        }
        if (next == keys_.begin()) {
            return next->value;
        }
        const Key& from = *(next - 1);
        const Key& to = *next;
        const double u = (t - from.time) / (to.time - from.time);
        return interpolate(from.value, to.value, eased(to.ease, u));
    }

    std::vector<Key> keys_;
};

// Time t folded into [0, period) (for looping tracks); t itself when period is not positive.
inline double looped(double t, double period) {
    if (!(period > 0.0)) {
        return t;
    }
    const double r = std::fmod(t, period);
    return r < 0.0 ? r + period : r;
}

} // namespace df::viewer
