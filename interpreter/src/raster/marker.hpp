// Polymarkers: a dot, or a fixed 7x7 plus, star, circle or cross centred on a device pixel.
#pragma once

#include "raster/canvas.hpp"

#include <df/attributes.hpp>
#include <df/color.hpp>

namespace df::raster {

// Plus, star, circle and cross cover the 7x7 pixels (x-3 … x+3, y-3 … y+3) around their
// centre; a dot is the centre pixel alone. The size does not scale (GKS marker size 1).
inline constexpr int marker_size = 7;
inline constexpr int marker_radius = marker_size / 2;

// Draws the marker centred on device pixel (x, y), clipped per pixel to the canvas clip box.
// Each pixel is written once, so a translucent marker blends once everywhere.
//   plus     star     circle   cross
//   ...#...  #..#..#  ..###..  #.....#
//   ...#...  .#.#.#.  .#...#.  .#...#.
//   ...#...  ..###..  #.....#  ..#.#..
//   #######  #######  #.....#  ...#...
//   ...#...  ..###..  #.....#  ..#.#..
//   ...#...  .#.#.#.  .#...#.  .#...#.
//   ...#...  #..#..#  ..###..  #.....#
void draw_marker(Canvas& canvas, int x, int y, MarkerType type, Color color);

} // namespace df::raster
