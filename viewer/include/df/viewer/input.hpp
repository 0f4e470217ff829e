// InputEvent: the viewer's own description of a key press, mouse or window event, in device
// space (pixels, origin bottom-left), so that everything after the SDL shell is plain C++.
#pragma once

#include <df/geometry.hpp>

#include <cstdint>

namespace df::viewer {

// Keys that have no character of their own; every other key arrives as Key::Character.
enum class Key : std::uint8_t {
    None,
    Character, // InputEvent::character holds the character ('t', '?', '1', ' ' …)
    Right,
    Left,
    Up,
    Down,
    Home,
    End,
    PageUp,
    PageDown,
    Escape,
    Enter,
    Backspace,
    Tab,
    Delete,
};

enum class MouseButton : std::uint8_t { None, Left, Middle, Right };

// Modifier keys held during the event, as bits.
enum Modifier : std::uint8_t {
    modifier_none = 0,
    modifier_shift = 1,
    modifier_control = 2,
    modifier_alt = 4,
};

struct InputEvent {
    enum class Type : std::uint8_t {
        KeyDown,   // key, character, modifiers
        MouseDown, // button, position
        MouseUp,   // button, position
        MouseMove, // position; buttons_held says which buttons are down
        Wheel,     // wheel (+1 a notch away from the user: zoom in), position of the pointer
        Resize,    // width, height: the new size of the drawable area in pixels
        Quit,      // the window was closed
    };

    Type type = Type::Quit;
    Key key = Key::None;
    char32_t character = 0;
    std::uint8_t modifiers = modifier_none;
    MouseButton button = MouseButton::None;
    std::uint8_t buttons_held = 0; // bit 0 left, bit 1 middle, bit 2 right
    Point position;                // device pixels, origin bottom-left
    double wheel = 0.0;
    int width = 0;
    int height = 0;

    static InputEvent key_down(Key key, std::uint8_t modifiers = modifier_none) {
        InputEvent event;
        event.type = Type::KeyDown;
        event.key = key;
        event.modifiers = modifiers;
        return event;
    }
    static InputEvent character_key(char32_t character, std::uint8_t modifiers = modifier_none) {
        InputEvent event = key_down(Key::Character, modifiers);
        event.character = character;
        return event;
    }
    static InputEvent mouse_down(Point at, MouseButton button = MouseButton::Left) {
        InputEvent event;
        event.type = Type::MouseDown;
        event.button = button;
        event.position = at;
        return event;
    }
    static InputEvent mouse_up(Point at, MouseButton button = MouseButton::Left) {
        InputEvent event = mouse_down(at, button);
        event.type = Type::MouseUp;
        return event;
    }
    static InputEvent mouse_move(Point at, std::uint8_t buttons_held = 0) {
        InputEvent event;
        event.type = Type::MouseMove;
        event.position = at;
        event.buttons_held = buttons_held;
        return event;
    }
    static InputEvent wheel_turn(Point at, double notches) {
        InputEvent event;
        event.type = Type::Wheel;
        event.position = at;
        event.wheel = notches;
        return event;
    }
    static InputEvent resize(int width, int height) {
        InputEvent event;
        event.type = Type::Resize;
        event.width = width;
        event.height = height;
        return event;
    }
    static InputEvent quit() { return InputEvent{}; }

    bool is_character(char32_t c) const {
        return type == Type::KeyDown && key == Key::Character && character == c;
    }
};

} // namespace df::viewer
