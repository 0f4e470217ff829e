// A .dfs scene as an Animation (needs the script library, df::script): frame sequences and
// keyframed scenes play, step and loop like any animation.
#pragma once

#include <df/script.hpp>
#include <df/viewer/animation.hpp>

#include <string>

namespace df::viewer {

// A still scene is its final display file. An animated one loops over its frame_count()
// frames at its fps: frame k shows scene.state_at(scene.frame_time(k)), so ← and Home work for
// `frame` sequences and keyframes alike.
Animation animation_from_scene(Scene scene, std::string title);

} // namespace df::viewer
