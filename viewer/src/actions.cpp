// The mapping from input events to viewer actions, and the controls table.
#include <df/viewer/actions.hpp>

#include <array>
#include <cmath>

namespace df::viewer {

namespace {

std::optional<Action> action_for_character(char32_t c) {
    switch (c) {
    case ' ':
        return action::TogglePause{};
    case 'f':
        return action::ToggleStats{};
    case 't':
        return action::ToggleTable{};
    case '?':
        return action::ToggleHelp{};
    case 'c':
        return action::ToggleClipping{};
    case 's':
        return action::Screenshot{};
    case '0':
        return action::ResetView{};
    case 'q':
        return action::Quit{};
    default:
        break;
    }
    if (c >= '1' && c <= '9') {
        return action::ToggleVisibility{static_cast<int>(c - '0')};
    }
    return std::nullopt;
}

std::optional<Action> action_for_key(Key key) {
    switch (key) {
    case Key::Right:
        return action::StepForward{};
    case Key::Left:
        return action::StepBack{};
    case Key::Home:
        return action::Restart{};
    case Key::Escape:
        return action::Quit{};
    default:
        return std::nullopt;
    }
}

} // namespace

std::optional<Action> InputMapper::map(const InputEvent& event) {
    using Type = InputEvent::Type;
    switch (event.type) {
    case Type::KeyDown:
        return event.key == Key::Character ? action_for_character(event.character)
                                           : action_for_key(event.key);
    case Type::MouseDown:
        if (event.button == MouseButton::Left) {
            press_ = event.position;
            last_ = event.position;
            dragging_ = false;
        }
        return std::nullopt;
    case Type::MouseMove: {
        if (!press_) {
            return std::nullopt;
        }
        if (!dragging_) {
            const Point moved{event.position.x - press_->x, event.position.y - press_->y};
            if (std::abs(moved.x) <= click_tolerance && std::abs(moved.y) <= click_tolerance) {
                return std::nullopt;
            }
            dragging_ = true;
        }
        const Point delta{event.position.x - last_.x, event.position.y - last_.y};
        last_ = event.position;
        return action::Pan{delta};
    }
    case Type::MouseUp: {
        if (event.button != MouseButton::Left || !press_) {
            return std::nullopt;
        }
        const Point at = *press_;
        const bool was_click = !dragging_;
        press_.reset();
        dragging_ = false;
        if (was_click) {
            return action::Pick{at};
        }
        return std::nullopt;
    }
    case Type::Wheel:
        if (event.wheel == 0.0 || !std::isfinite(event.wheel)) {
            return std::nullopt;
        }
        return action::Zoom{event.position, std::pow(zoom_per_notch, event.wheel)};
    case Type::Resize:
        return action::Resize{event.width, event.height};
    case Type::Quit:
        return action::Quit{};
    }
    return std::nullopt;
}

std::span<const Control> viewer_controls() {
    static constexpr std::array<Control, 17> controls{{
        {"space", "pause / resume"},
        {"right", "one frame on (pauses)"},
        {"left", "one frame back (pauses)"},
        {"Home", "restart from frame 0"},
        {"f", "overlay: frame time and fps"},
        {"t", "overlay: the live segment table"},
        {"?", "overlay: this list of controls"},
        {"1 ... 9", "toggle the visibility of segment 1 ... 9"},
        {"click", "pick: highlight and name the segment under the pointer"},
        {"wheel", "zoom the window about the pointer"},
        {"drag", "pan the window"},
        {"0", "reset zoom and pan"},
        {"c", "clipping on / off"},
        {"s", "screenshot: dfview-NNNN.png (what the window shows)"},
        {"resize", "the frame follows the window; the picture keeps its aspect ratio"},
        {"q", "quit"},
        {"Esc", "quit"},
    }};
    return controls;
}

} // namespace df::viewer
