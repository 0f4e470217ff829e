// Animation: what a program hands to the viewer — a display file and a view built once, the
// playback rate, and callbacks: update(file, t) for every frame (retained mode: change
// segment attributes, or rebuild a segment by double buffering by rename) and on_event for
// the program's own keys and mouse gestures.
#pragma once

#include <df/display_file.hpp>
#include <df/view.hpp>
#include <df/viewer/actions.hpp>
#include <df/viewer/input.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace df::viewer {

// Sets the display file to the picture at time t (seconds from the start). The viewer calls it
// once per frame shown, with t = frame / fps, and again for the same frame after the user
// un-hides a segment. It may be called with any t, also going backwards (← and Home), so it
// should depend on t alone, not on how often it was called before.
using Update = std::function<void(DisplayFile& file, double t)>;

enum class EventResult : unsigned char {
    Ignored, // the viewer's own controls get the event
    Handled, // the program took it (a drag of its control point, its own key …)
};

// What an event handler may look at and change.
struct EventContext {
    DisplayFile& file;
    const View& view;   // the view shown, with the user's zoom and pan
    Point world;        // the event's position in world coordinates (for mouse events)
    double time;        // t of the frame shown
    std::int64_t frame; // its index
};

using EventHandler = std::function<EventResult(const InputEvent& event, EventContext& context)>;

// Which overlays are up when playback starts (each can be toggled by its key later).
struct Overlays {
    bool stats = false; // frame time and fps (f)
    bool table = false; // the live segment table (t)
    bool help = false;  // the controls (?)
};

struct Animation {
    std::string title = "dfview";
    DisplayFile file;
    View view;
    double fps = 30.0;
    // Length of one loop in seconds: after it, playback starts over at t = 0. None: t runs on.
    std::optional<double> duration;
    Update update;                 // none: a still picture (changed only by on_event)
    EventHandler on_event;         // none: only the viewer's controls
    std::vector<Control> controls; // the program's own keys, listed by ? and --help
    Overlays overlays;
};

} // namespace df::viewer
