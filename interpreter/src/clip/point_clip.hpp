// Point clipping against the window: the seed's four inequalities.
#pragma once

#include "clip/rect.hpp"

#include <df/geometry.hpp>

namespace df::clip {

// xmin <= x <= xmax and ymin <= y <= ymax (seed 004, "Point clipping"): the boundary is
// inside. False for a NaN coordinate.
bool point_inside(const ClipRect& window, Point p);

} // namespace df::clip
