// The built-in demo that dfview plays without a scene: segments animated at once (image
// transformations, keyframes with ease-in-out), visibility switching, priorities that swap,
// and a segment rebuilt every frame by double buffering by rename.
#pragma once

#include <df/viewer/animation.hpp>

namespace df::viewer {

// 800x600, 30 fps, an 8-second loop. Segments: 1 scenery and legend, 2 sun (spins and follows
// a keyframed path), 3 windmill tower, 4 its blades (rotate about the hub), 5 and 6 two cards
// whose priorities swap every 2 s, 7 a lamp that blinks (visibility), 8 a wave rebuilt each
// frame in the spare segment 99 and renamed into place, 9 a bouncing ball (squash and
// stretch). Segments 2 … 9 are detectable, so a click picks them.
Animation make_demo();

} // namespace df::viewer
