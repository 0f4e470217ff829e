// The BGI window through SDL2 (the only file of bgi/ that includes SDL): a streaming ARGB8888
// texture the size of the picture, key presses turned into DOS codes (ASCII, or 0 and the scan
// code), mouse buttons into WinBGIm events.
#include "window.hpp"

#include <SDL.h>

#include <cstdlib>

namespace df::bgi {

namespace {

constexpr int wm_mousemove = 0x0200;

// The DOS scan code of a key that getch reports as 0 and then this code, or 0.
int extended_code(SDL_Keycode sym) {
    switch (sym) {
    case SDLK_UP:
        return 72;
    case SDLK_DOWN:
        return 80;
    case SDLK_LEFT:
        return 75;
    case SDLK_RIGHT:
        return 77;
    case SDLK_HOME:
        return 71;
    case SDLK_END:
        return 79;
    case SDLK_PAGEUP:
        return 73;
    case SDLK_PAGEDOWN:
        return 81;
    case SDLK_INSERT:
        return 82;
    case SDLK_DELETE:
        return 83;
    default:
        break;
    }
    if (sym >= SDLK_F1 && sym <= SDLK_F10) {
        return 59 + static_cast<int>(sym - SDLK_F1);
    }
    return 0;
}

// Keys that arrive as no text: their ASCII code, or 0.
int control_code(SDL_Keycode sym, Uint16 mod) {
    switch (sym) {
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
        return 13;
    case SDLK_ESCAPE:
        return 27;
    case SDLK_BACKSPACE:
        return 8;
    case SDLK_TAB:
        return 9;
    default:
        break;
    }
    if ((mod & KMOD_CTRL) != 0 && sym >= SDLK_a && sym <= SDLK_z) {
        return static_cast<int>(sym - SDLK_a) + 1;
    }
    return 0;
}

int button_bit(Uint8 button) {
    switch (button) {
    case SDL_BUTTON_LEFT:
        return 1;
    case SDL_BUTTON_RIGHT:
        return 2;
    case SDL_BUTTON_MIDDLE:
        return 4;
    default:
        return 0;
    }
}

class SdlWindow final : public Window {
public:
    SdlWindow(SDL_Window* window, SDL_Renderer* renderer) : window_(window), renderer_(renderer) {}
    SdlWindow(const SdlWindow&) = delete;
    SdlWindow& operator=(const SdlWindow&) = delete;
    ~SdlWindow() override {
        if (texture_ != nullptr) {
            SDL_DestroyTexture(texture_);
        }
        SDL_DestroyRenderer(renderer_);
        SDL_DestroyWindow(window_);
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        // The library is a BGI program's one SDL user; SDL_Quit also closes SDL's D-Bus
        // connection, which SDL_QuitSubSystem leaves open.
        SDL_Quit();
    }

    void show(const Framebuffer& picture) override {
        if (texture_ == nullptr || width_ != picture.width() || height_ != picture.height()) {
            if (texture_ != nullptr) {
                SDL_DestroyTexture(texture_);
            }
            texture_ =
                SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING,
                                  picture.width(), picture.height());
            width_ = picture.width();
            height_ = picture.height();
        }
        if (texture_ == nullptr) {
            return;
        }
        SDL_UpdateTexture(texture_, nullptr, picture.data(),
                          static_cast<int>(picture.stride() * 4));
        SDL_RenderClear(renderer_);
        SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
        SDL_RenderPresent(renderer_);
    }

    bool poll(InputQueue& input, PointerState& pointer) override {
        SDL_Event event;
        bool open = true;
        while (SDL_PollEvent(&event) != 0) {
            switch (event.type) {
            case SDL_QUIT:
                open = false;
                break;
            case SDL_TEXTINPUT:
                for (const char* c = event.text.text; *c != '\0'; ++c) {
                    const auto byte = static_cast<unsigned char>(*c);
                    if (byte < 128) {
                        input.push_key({byte, 0});
                    }
                }
                break;
            case SDL_KEYDOWN: {
                const SDL_Keycode sym = event.key.keysym.sym;
                if (const int scan = extended_code(sym); scan != 0) {
                    input.push_key({0, 0});
                    input.push_key({scan, 0});
                } else if (const int code = control_code(sym, event.key.keysym.mod); code != 0) {
                    input.push_key({code, 0});
                }
                break;
            }
            case SDL_MOUSEMOTION:
                pointer.x = event.motion.x;
                pointer.y = event.motion.y;
                input.push_mouse_event({wm_mousemove, pointer.x, pointer.y});
                break;
            case SDL_MOUSEBUTTONDOWN:
            case SDL_MOUSEBUTTONUP: {
                const int bit = button_bit(event.button.button);
                if (bit == 0) {
                    break;
                }
                pointer.x = event.button.x;
                pointer.y = event.button.y;
                const bool down = event.type == SDL_MOUSEBUTTONDOWN;
                pointer.buttons = down ? (pointer.buttons | bit) : (pointer.buttons & ~bit);
                // WM_LBUTTONDOWN 0x201 / UP 0x202, R 0x204 / 0x205, M 0x207 / 0x208.
                const int base = bit == 1 ? 0x0201 : bit == 2 ? 0x0204 : 0x0207;
                input.push_mouse_event({down ? base : base + 1, pointer.x, pointer.y});
                break;
            }
            default:
                break;
            }
        }
        return open;
    }

    void wait(unsigned ms) override { SDL_WaitEventTimeout(nullptr, static_cast<int>(ms)); }

private:
    SDL_Window* window_;
    SDL_Renderer* renderer_;
    SDL_Texture* texture_ = nullptr;
    int width_ = 0;
    int height_ = 0;
};

} // namespace

std::unique_ptr<Window> open_window(int width, int height, const std::string& title, int left,
                                    int top, std::string& why) {
    if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr &&
        std::getenv("SDL_VIDEODRIVER") == nullptr) {
        why = "DISPLAY and WAYLAND_DISPLAY are not set";
        return nullptr;
    }
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
        why = SDL_GetError();
        return nullptr;
    }
    const int x = left >= 0 ? left : static_cast<int>(SDL_WINDOWPOS_UNDEFINED);
    const int y = top >= 0 ? top : static_cast<int>(SDL_WINDOWPOS_UNDEFINED);
    SDL_Window* window = SDL_CreateWindow(title.c_str(), x, y, width, height, 0);
    if (window == nullptr) {
        why = SDL_GetError();
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        return nullptr;
    }
    SDL_Renderer* renderer = SDL_CreateRenderer(window, -1, 0);
    if (renderer == nullptr) {
        why = SDL_GetError();
        SDL_DestroyWindow(window);
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        return nullptr;
    }
    SDL_StartTextInput();
    return std::make_unique<SdlWindow>(window, renderer);
}

} // namespace df::bgi
