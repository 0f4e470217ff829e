// The viewer and animation API in one include: Animation and run(), keyframe tracks, the
// Controller and its input events and actions, and the built-in demo.
#pragma once

#include <df/viewer/actions.hpp>
#include <df/viewer/animation.hpp>
#include <df/viewer/clock.hpp>
#include <df/viewer/controller.hpp>
#include <df/viewer/demo.hpp>
#include <df/viewer/input.hpp>
#include <df/viewer/keyframes.hpp>
#include <df/viewer/run.hpp>
