// ClipRect: the clip window as a normalised rectangle (xmin <= xmax, ymin <= ymax).
#pragma once

#include <df/view.hpp>

#include <algorithm>

namespace df::clip {

struct ClipRect {
    double xmin = 0.0;
    double ymin = 0.0;
    double xmax = 0.0;
    double ymax = 0.0;

    // The same region as box with its corners ordered: a flipped window clips like the
    // unflipped one.
    static constexpr ClipRect normalised(const Box& box) {
        return {std::min(box.xmin, box.xmax), std::min(box.ymin, box.ymax),
                std::max(box.xmin, box.xmax), std::max(box.ymin, box.ymax)};
    }
    friend constexpr bool operator==(const ClipRect&, const ClipRect&) = default;
};

} // namespace df::clip
