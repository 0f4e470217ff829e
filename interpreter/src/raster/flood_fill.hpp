// Flood fill (seed fill of the region of the seed pixel's color) and boundary fill (outward
// from the seed up to a border color), span-based with an explicit stack.
#pragma once

#include "raster/canvas.hpp"

#include <df/color.hpp>
#include <df/geometry.hpp>

#include <cstddef>
#include <cstdint>

namespace df::raster {

enum class Connectivity : std::uint8_t { Four, Eight };

// Paints the region of pixels connected to the seed pixel (through 4- or 8-neighbours) whose
// color equals the seed pixel's color as it was, limited to the canvas's clip box. Each pixel
// of the region is painted exactly once, so a patterned or translucent paint, or a paint of
// the region's own color, gives the right picture. A seed outside the clip box paints nothing.
// Returns the number of pixels painted.
std::size_t flood_fill(Canvas& canvas, int seed_x, int seed_y, const Paint& paint,
                       Connectivity connectivity = Connectivity::Four);

// Paints the region of pixels connected to the seed pixel whose color is not `border`,
// limited to the clip box. A seed of the border color, or outside the clip box, paints nothing.
std::size_t boundary_fill(Canvas& canvas, int seed_x, int seed_y, Color border, const Paint& paint,
                          Connectivity connectivity);

// The same with a device-space seed point, which names pixel (floor(x), floor(y)).
std::size_t flood_fill(Canvas& canvas, Point seed, const Paint& paint,
                       Connectivity connectivity = Connectivity::Four);
std::size_t boundary_fill(Canvas& canvas, Point seed, Color border, const Paint& paint,
                          Connectivity connectivity);

} // namespace df::raster
