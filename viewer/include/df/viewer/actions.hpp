// Viewer actions (what a key or mouse gesture means), the mapping from input events to them,
// and the table of controls that `?` and `--help` print.
#pragma once

#include <df/geometry.hpp>
#include <df/viewer/input.hpp>

#include <optional>
#include <span>
#include <string_view>
#include <variant>

namespace df::viewer {

namespace action {
struct TogglePause {};
struct StepForward {}; // one frame on (pauses)
struct StepBack {};    // one frame back (pauses)
struct Restart {};     // back to frame 0
struct ToggleStats {}; // frame time and fps
struct ToggleTable {}; // the live segment table
struct ToggleHelp {};  // the list of controls
struct ToggleVisibility {
    int segment = 0; // 1 … 9
};
struct Pick {
    Point at; // device pixels
};
struct Zoom {
    Point at;      // device point that stays put
    double factor; // > 1 zooms in
};
struct Pan {
    Point delta; // device pixels the picture moves by
};
struct ResetView {};
struct ToggleClipping {};
struct Screenshot {};
struct Quit {};
struct Resize {
    int width = 0;
    int height = 0;
};
} // namespace action

using Action = std::variant<action::TogglePause, action::StepForward, action::StepBack,
                            action::Restart, action::ToggleStats, action::ToggleTable,
                            action::ToggleHelp, action::ToggleVisibility, action::Pick,
                            action::Zoom, action::Pan, action::ResetView, action::ToggleClipping,
                            action::Screenshot, action::Quit, action::Resize>;

// A mouse press that moves less than this (in pixels, along either axis) before it is
// released is a click; beyond it, it is a drag.
inline constexpr double click_tolerance = 3.0;

// The zoom factor of one wheel notch.
inline constexpr double zoom_per_notch = 1.25;

// Turns input events into actions. It remembers a left press to tell a click (Pick) from a
// drag (a Pan per mouse move).
class InputMapper {
public:
    std::optional<Action> map(const InputEvent& event);
    // Forgets a press in progress (when the program took the press for itself).
    void cancel_press() { press_.reset(); }
    bool dragging() const { return dragging_; }

private:
    std::optional<Point> press_; // where the left button went down
    Point last_;                 // the last pointer position during a press
    bool dragging_ = false;
};

// One line of the controls table: the key or gesture, and what it does.
struct Control {
    std::string_view keys;
    std::string_view effect;
};

// The viewer's own controls, in the order `?` and `--help` list them.
std::span<const Control> viewer_controls();

} // namespace df::viewer
