// The window-to-viewport transformation: translate the window's corner to the origin, scale by
// the viewport/window ratios, translate to the viewport's corner (seed 004's VT = T·S·T1,
// seed 003's xv = xvmin + (xw - xwmin) sx).
#include <df/viewing.hpp>

#include <cmath>

namespace df {

namespace {

bool is_finite(const Box& box) {
    return std::isfinite(box.xmin) && std::isfinite(box.ymin) && std::isfinite(box.xmax) &&
           std::isfinite(box.ymax);
}

} // namespace

std::optional<Transform2D> window_to_viewport(const Box& window, const Box& viewport) {
    if (!is_finite(window) || !is_finite(viewport)) {
        return std::nullopt;
    }
    const double window_width = window.xmax - window.xmin;
    const double window_height = window.ymax - window.ymin;
    if (window_width == 0.0 || window_height == 0.0) {
        return std::nullopt;
    }
    const double sx = (viewport.xmax - viewport.xmin) / window_width;
    const double sy = (viewport.ymax - viewport.ymin) / window_height;
    const Transform2D to_origin = Transform2D::translate(-window.xmin, -window.ymin);
    const Transform2D scaling = Transform2D::scale(sx, sy);
    const Transform2D to_viewport = Transform2D::translate(viewport.xmin, viewport.ymin);
    const Transform2D vt = to_viewport * scaling * to_origin;
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(vt.at(r, c))) {
                return std::nullopt;
            }
        }
    }
    return vt;
}

} // namespace df
