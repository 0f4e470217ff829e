// The BGI runtime's window: an interface the graphics state talks to, implemented with SDL2 in
// sdl_window.cpp (the one file of bgi/ that includes SDL).
#pragma once

#include "input.hpp"

#include <df/framebuffer.hpp>

#include <memory>
#include <string>

namespace df::bgi {

// What the window reports besides keys and clicks.
struct PointerState {
    int x = 0;
    int y = 0;
    int buttons = 0; // bit 0 left, bit 1 right, bit 2 middle
};

class Window {
public:
    virtual ~Window() = default;
    // Shows these pixels (the picture's size; the window scales if it must).
    virtual void show(const Framebuffer& picture) = 0;
    // Moves pending events into input; false when the user closed the window.
    virtual bool poll(InputQueue& input, PointerState& pointer) = 0;
    // Waits up to ms for an event (or just sleeps).
    virtual void wait(unsigned ms) = 0;
};

// A window of width x height pixels at (left, top) (negative: where the system puts it), or
// nothing with why set (no display, SDL failed).
std::unique_ptr<Window> open_window(int width, int height, const std::string& title, int left,
                                    int top, std::string& why);

} // namespace df::bgi
