// The window-to-viewport transformation (the seeds' viewing transformation VT = T·S·T1).
#pragma once

#include <df/transform.hpp>
#include <df/view.hpp>

#include <optional>

namespace df {

// The map that takes the window's corner (xmin, ymin) to the viewport's corner (xmin, ymin)
// and the window's (xmax, ymax) to the viewport's (xmax, ymax):
//   xv = xvmin + (xw - xwmin) sx,  sx = (xvmax - xvmin) / (xwmax - xwmin),
//   yv = yvmin + (yw - ywmin) sy,  sy = (yvmax - yvmin) / (ywmax - ywmin),
// built as translate(xvmin, yvmin) * scale(sx, sy) * translate(-xwmin, -ywmin) (the seed's
// T·S·T1 written for column vectors). A window (or viewport) with ymin > ymax or xmin > xmax
// gives a negative scale: the picture flips. Nothing when the window has zero width or height
// or when a value (or the resulting matrix) is not finite. A viewport of zero size is allowed
// and gives a singular map.
std::optional<Transform2D> window_to_viewport(const Box& window, const Box& viewport);

} // namespace df
