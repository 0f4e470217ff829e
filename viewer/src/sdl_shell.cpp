// The SDL2 shell, the one file that includes SDL: a resizable window showing the controller's
// front buffer through a streaming ARGB8888 texture, presented with vsync; SDL events turned
// into InputEvents; frames paced by waiting (never spinning) until the next deadline.
#include <df/viewer/run.hpp>

#include <SDL.h>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace df::viewer {

namespace {

Nanoseconds monotonic_now() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

struct SdlSession {
    SdlSession() = default;
    SdlSession(const SdlSession&) = delete;
    SdlSession& operator=(const SdlSession&) = delete;
    ~SdlSession() { SDL_Quit(); }
};

struct WindowDeleter {
    void operator()(SDL_Window* window) const { SDL_DestroyWindow(window); }
};
struct RendererDeleter {
    void operator()(SDL_Renderer* renderer) const { SDL_DestroyRenderer(renderer); }
};
struct TextureDeleter {
    void operator()(SDL_Texture* texture) const { SDL_DestroyTexture(texture); }
};

int no_display(const RunOptions& options, const char* why) {
    fmt::print(stderr,
               "{0}: cannot open a window: no display ({1}); to write the frames as PNG files "
               "instead run: {0} --headless --frames 60 -o frames\n",
               options.program_name, why);
    return exit_no_display;
}

// Key::None for keys the viewer does not name (printable ones arrive as text input).
Key key_for(SDL_Keycode sym) {
    switch (sym) {
    case SDLK_RIGHT:
        return Key::Right;
    case SDLK_LEFT:
        return Key::Left;
    case SDLK_UP:
        return Key::Up;
    case SDLK_DOWN:
        return Key::Down;
    case SDLK_HOME:
        return Key::Home;
    case SDLK_END:
        return Key::End;
    case SDLK_PAGEUP:
        return Key::PageUp;
    case SDLK_PAGEDOWN:
        return Key::PageDown;
    case SDLK_ESCAPE:
        return Key::Escape;
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
        return Key::Enter;
    case SDLK_BACKSPACE:
        return Key::Backspace;
    case SDLK_TAB:
        return Key::Tab;
    case SDLK_DELETE:
        return Key::Delete;
    default:
        return Key::None;
    }
}

std::uint8_t modifiers_for(Uint16 mod) {
    std::uint8_t bits = modifier_none;
    if (mod & KMOD_SHIFT) {
        bits |= modifier_shift;
    }
    if (mod & KMOD_CTRL) {
        bits |= modifier_control;
    }
    if (mod & KMOD_ALT) {
        bits |= modifier_alt;
    }
    return bits;
}

MouseButton button_for(Uint8 button) {
    switch (button) {
    case SDL_BUTTON_LEFT:
        return MouseButton::Left;
    case SDL_BUTTON_MIDDLE:
        return MouseButton::Middle;
    case SDL_BUTTON_RIGHT:
        return MouseButton::Right;
    default:
        return MouseButton::None;
    }
}

std::uint8_t buttons_for(Uint32 state) {
    std::uint8_t bits = 0;
    if (state & SDL_BUTTON_LMASK) {
        bits |= 1;
    }
    if (state & SDL_BUTTON_MMASK) {
        bits |= 2;
    }
    if (state & SDL_BUTTON_RMASK) {
        bits |= 4;
    }
    return bits;
}

// Each code point of a UTF-8 string (bytes of an ill-formed one pass as themselves).
template <class Emit>
void for_each_code_point(const char* text, Emit emit) {
    const auto* p = reinterpret_cast<const unsigned char*>(text);
    while (*p != 0) {
        char32_t c = *p;
        int extra = 0;
        if (c >= 0xF0) {
            c &= 0x07;
            extra = 3;
        } else if (c >= 0xE0) {
            c &= 0x0F;
            extra = 2;
        } else if (c >= 0xC0) {
            c &= 0x1F;
            extra = 1;
        }
        ++p;
        for (; extra > 0 && (*p & 0xC0) == 0x80; --extra, ++p) {
            c = (c << 6) | (*p & 0x3F);
        }
        emit(c);
    }
}

class Shell {
public:
    Shell(Controller& controller, const RunOptions& options)
        : controller_(controller), options_(options) {}

    int run();

private:
    bool open();
    void sync_size();
    // Window coordinates (SDL's) to device space: pixel centres, origin bottom-left.
    Point device_point(int x, int y) const;
    void dispatch(const SDL_Event& event);
    void present();

    Controller& controller_;
    const RunOptions& options_;
    std::unique_ptr<SDL_Window, WindowDeleter> window_;
    std::unique_ptr<SDL_Renderer, RendererDeleter> renderer_;
    std::unique_ptr<SDL_Texture, TextureDeleter> texture_;
    int texture_width_ = 0;
    int texture_height_ = 0;
    std::int64_t presented_ = 0;
    bool holding_ = false;
};

bool Shell::open() {
    const Frame& frame = controller_.frame();
    window_.reset(SDL_CreateWindow(controller_.animation().title.c_str(), SDL_WINDOWPOS_CENTERED,
                                   SDL_WINDOWPOS_CENTERED, frame.width(), frame.height(),
                                   SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI));
    if (!window_) {
        return false;
    }
    renderer_.reset(SDL_CreateRenderer(window_.get(), -1, SDL_RENDERER_PRESENTVSYNC));
    if (!renderer_) {
        renderer_.reset(SDL_CreateRenderer(window_.get(), -1, SDL_RENDERER_SOFTWARE));
    }
    return renderer_ != nullptr;
}

void Shell::sync_size() {
    int width = 0;
    int height = 0;
    if (SDL_GetRendererOutputSize(renderer_.get(), &width, &height) == 0 && width > 0 &&
        height > 0) {
        controller_.handle(InputEvent::resize(width, height));
    }
}

Point Shell::device_point(int x, int y) const {
    int window_width = 0;
    int window_height = 0;
    SDL_GetWindowSize(window_.get(), &window_width, &window_height);
    const Frame& frame = controller_.frame();
    const double sx = window_width > 0 ? static_cast<double>(frame.width()) / window_width : 1.0;
    const double sy = window_height > 0 ? static_cast<double>(frame.height()) / window_height : 1.0;
    return {(x + 0.5) * sx, frame.height() - (y + 0.5) * sy};
}

void Shell::dispatch(const SDL_Event& event) {
    switch (event.type) {
    case SDL_QUIT:
        controller_.handle(InputEvent::quit());
        break;
    case SDL_WINDOWEVENT:
        if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED ||
            event.window.event == SDL_WINDOWEVENT_RESIZED) {
            sync_size();
        } else if (event.window.event == SDL_WINDOWEVENT_EXPOSED) {
            present();
        }
        break;
    case SDL_KEYDOWN: {
        const Key key = key_for(event.key.keysym.sym);
        if (key != Key::None) {
            controller_.handle(InputEvent::key_down(key, modifiers_for(event.key.keysym.mod)));
        }
        break;
    }
    case SDL_TEXTINPUT: {
        const std::uint8_t mods = modifiers_for(static_cast<Uint16>(SDL_GetModState()));
        for_each_code_point(event.text.text, [&](char32_t c) {
            controller_.handle(InputEvent::character_key(c, mods));
        });
        break;
    }
    case SDL_MOUSEBUTTONDOWN:
    case SDL_MOUSEBUTTONUP: {
        const Point at = device_point(event.button.x, event.button.y);
        const MouseButton button = button_for(event.button.button);
        controller_.handle(event.type == SDL_MOUSEBUTTONDOWN ? InputEvent::mouse_down(at, button)
                                                             : InputEvent::mouse_up(at, button));
        break;
    }
    case SDL_MOUSEMOTION:
        controller_.handle(InputEvent::mouse_move(device_point(event.motion.x, event.motion.y),
                                                  buttons_for(event.motion.state)));
        break;
    case SDL_MOUSEWHEEL: {
        int x = 0;
        int y = 0;
        SDL_GetMouseState(&x, &y);
        double notches = static_cast<double>(event.wheel.y);
        if (event.wheel.direction == SDL_MOUSEWHEEL_FLIPPED) {
            notches = -notches;
        }
        controller_.handle(InputEvent::wheel_turn(device_point(x, y), notches));
        break;
    }
    default:
        break;
    }
}

void Shell::present() {
    const Framebuffer& front = controller_.frame().front();
    if (front.width() <= 0 || front.height() <= 0) {
        return;
    }
    if (!texture_ || texture_width_ != front.width() || texture_height_ != front.height()) {
        texture_.reset(SDL_CreateTexture(renderer_.get(), SDL_PIXELFORMAT_ARGB8888,
                                         SDL_TEXTUREACCESS_STREAMING, front.width(),
                                         front.height()));
        if (!texture_) {
            return;
        }
        texture_width_ = front.width();
        texture_height_ = front.height();
    }
    void* pixels = nullptr;
    int pitch = 0;
    if (SDL_LockTexture(texture_.get(), nullptr, &pixels, &pitch) == 0) {
        const auto row_bytes = static_cast<std::size_t>(front.width()) * sizeof(std::uint32_t);
        for (int r = 0; r < front.height(); ++r) {
            std::memcpy(static_cast<unsigned char*>(pixels) +
                            static_cast<std::ptrdiff_t>(r) * pitch,
                        front.data() + static_cast<std::ptrdiff_t>(r) * front.stride(), row_bytes);
        }
        SDL_UnlockTexture(texture_.get());
    }
    SDL_RenderClear(renderer_.get());
    SDL_RenderCopy(renderer_.get(), texture_.get(), nullptr, nullptr);
    if (options_.on_present) {
        int width = 0;
        int height = 0;
        SDL_GetRendererOutputSize(renderer_.get(), &width, &height);
        Framebuffer shown(width, height);
        if (SDL_RenderReadPixels(renderer_.get(), nullptr, SDL_PIXELFORMAT_ARGB8888, shown.data(),
                                 width * static_cast<int>(sizeof(std::uint32_t))) == 0) {
            options_.on_present(controller_.frame_index(), shown);
        }
    }
    SDL_RenderPresent(renderer_.get());
    controller_.presented(monotonic_now());
}

int Shell::run() {
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        return no_display(options_, SDL_GetError());
    }
    if (!open()) {
        return no_display(options_, SDL_GetError());
    }
    sync_size();
    SDL_StartTextInput();

    while (!controller_.quit_requested()) {
        SDL_Event event;
        while (!controller_.quit_requested() && SDL_PollEvent(&event)) {
            dispatch(event);
        }
        if (controller_.quit_requested()) {
            break;
        }
        controller_.tick(monotonic_now());
        if (controller_.needs_redraw()) {
            controller_.draw();
            present();
            ++presented_;
            if (options_.frames && presented_ >= *options_.frames && !holding_) {
                if (options_.after_last_frame == AfterLastFrame::Quit) {
                    break;
                }
                holding_ = true;
                if (controller_.playback() == Playback::Playing) {
                    controller_.handle(action::TogglePause{});
                }
                fmt::print("{}: holding frame {}\n", options_.program_name,
                           controller_.frame_index());
                std::fflush(stdout);
            }
        }
        // Sleep until the next frame is due or an event arrives; without a deadline (paused,
        // a still picture) wait for events, waking now and then to stay responsive to signals.
        int timeout_ms = 500;
        if (const auto deadline = controller_.next_deadline()) {
            const Nanoseconds remaining = *deadline - monotonic_now();
            timeout_ms = remaining <= 0 ? 0
                                        : static_cast<int>(std::min<Nanoseconds>(
                                              500, (remaining + 999'999) / 1'000'000));
        }
        if (timeout_ms > 0 && SDL_WaitEventTimeout(&event, timeout_ms) == 1) {
            dispatch(event);
        }
    }
    return 0;
}

} // namespace

int run_window(Controller& controller, const RunOptions& options) {
    // With no display server named and no driver asked for, say so at once: trying the drivers
    // would only add the Wayland client's own complaint to our one line.
    if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr &&
        std::getenv("SDL_VIDEODRIVER") == nullptr) {
        return no_display(options, "DISPLAY and WAYLAND_DISPLAY are not set");
    }
    if (SDL_Init(0) != 0) {
        return no_display(options, SDL_GetError());
    }
    SdlSession session;
    Shell shell(controller, options);
    return shell.run();
}

} // namespace df::viewer
