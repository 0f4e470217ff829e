// Point clipping: a point is kept when it satisfies the four inequalities x <= xmax, x >= xmin,
// y <= ymax, y >= ymin of seed 004 ("Point clipping") on a normalised window. Every comparison
// with NaN is false, so a NaN point is never inside.
#include "clip/point_clip.hpp"

namespace df::clip {

bool point_inside(const ClipRect& window, Point p) {
    return p.x <= window.xmax && p.x >= window.xmin && p.y <= window.ymax && p.y >= window.ymin;
}

} // namespace df::clip
