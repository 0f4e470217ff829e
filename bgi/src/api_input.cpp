// Entry points: keys, time and random numbers (getch, kbhit, delay, random), the mouse
// (WinBGIm's getmouseclick family) and the runtime interface of dfbgi/runtime.h.
#include "api.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

using df::bgi::State;
using df::bgi::state;

constexpr int wm_mousemove = 0x0200;

// Without a graphics window (and not headless) getch and kbhit read the terminal, unbuffered
// and without echo as conio's do.
int terminal_getch() {
    std::fflush(stdout);
    termios saved{};
    const bool tty = isatty(STDIN_FILENO) != 0 && tcgetattr(STDIN_FILENO, &saved) == 0;
    if (tty) {
        termios raw = saved;
        raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
        raw.c_cc[VMIN] = 1;
        raw.c_cc[VTIME] = 0;
        tcsetattr(STDIN_FILENO, TCSANOW, &raw);
    }
    unsigned char c = 0;
    const ssize_t got = read(STDIN_FILENO, &c, 1);
    if (tty) {
        tcsetattr(STDIN_FILENO, TCSANOW, &saved);
    }
    if (got != 1) {
        return -1;
    }
    return c == '\n' ? '\r' : c;
}

int terminal_kbhit() {
    std::fflush(stdout);
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    return poll(&fd, 1, 0) > 0 ? 1 : 0;
}

bool graphical() {
    return state().is_open() || state().headless();
}

// splitmix64: small, fast, and the same sequence on every platform.
std::uint64_t random_state = 0x853C49E6748FEA9Bull;
std::uint64_t next_random() {
    std::uint64_t z = (random_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace

extern "C" {

int dfbgi_getch(void) {
    if (!graphical()) {
        return terminal_getch();
    }
    return state().getch();
}

int dfbgi_kbhit(void) {
    if (!graphical()) {
        return terminal_kbhit();
    }
    return state().kbhit();
}

void dfbgi_delay(unsigned ms) {
    std::fflush(stdout);
    state().delay(ms);
}

int dfbgi_ungetch(int key) {
    state().input.push_front_key(key & 0xFF);
    return key;
}

DFBGI_WEAK int dfbgi_random(int n) {
    if (n <= 0) {
        return 0;
    }
    return static_cast<int>(next_random() % static_cast<std::uint64_t>(n));
}

void dfbgi_randomize(void) {
    // Headless runs are for tests and grading, where the same run must draw the same picture:
    // there the seed comes from the program's clock, which is virtual, not from the real one.
    const char* headless = std::getenv("DFBGI_HEADLESS");
    if (headless != nullptr && *headless != '\0' && std::string_view(headless) != "0") {
        const std::uint64_t now = state().is_open() ? state().now_ms() : 0;
        random_state = 0x853C49E6748FEA9Bull ^ (now * 0x9E3779B97F4A7C15ull);
        return;
    }
    random_state =
        static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
}

int dfbgi_mouse_state(int* x, int* y, int* buttons) {
    const bool open = state().is_open();
    const df::bgi::PointerState p = open ? state().mouse_state() : df::bgi::PointerState{};
    if (x != nullptr) {
        *x = p.x;
    }
    if (y != nullptr) {
        *y = p.y;
    }
    if (buttons != nullptr) {
        *buttons = p.buttons;
    }
    return open ? 1 : 0;
}

int dfbgi_is_headless(void) {
    return state().headless() ? 1 : 0;
}
void dfbgi_present(void) {
    state().present();
}
unsigned long dfbgi_now_ms(void) {
    return static_cast<unsigned long>(state().now_ms());
}
void dfbgi_exit(int status) {
    state().end_run(status, "");
}

int dfbgi_next_click(int* x, int* y, int* button) {
    state().pump();
    const auto click = state().input.pop_click();
    if (!click) {
        return 0;
    }
    state().pointer.x = click->x;
    state().pointer.y = click->y;
    if (x != nullptr) {
        *x = click->x;
    }
    if (y != nullptr) {
        *y = click->y;
    }
    if (button != nullptr) {
        *button = static_cast<int>(click->button);
    }
    return 1;
}

void dfbgi_getmouseclick(int kind, int* x, int* y) {
    state().pump();
    const auto event = state().input.pop_event(kind);
    if (event) {
        state().pointer.x = event->x;
        state().pointer.y = event->y;
    }
    if (x != nullptr) {
        *x = event ? event->x : -1;
    }
    if (y != nullptr) {
        *y = event ? event->y : -1;
    }
}

} // extern "C"

DFBGI_WEAK int getch(void) {
    return dfbgi_getch();
}
DFBGI_WEAK int kbhit(void) {
    return dfbgi_kbhit();
}
DFBGI_WEAK void delay(unsigned ms) {
    dfbgi_delay(ms);
}

DFBGI_WEAK int ismouseclick(int kind) {
    State& s = state();
    s.pump();
    if (s.headless() && kind != wm_mousemove) {
        // A headless run's clock moves on while a program polls for a click, as it does for
        // kbhit, so that a busy loop on ismouseclick reaches the time cap on the program clock.
        s.present_automatically();
        if (!s.input.has_event(kind)) {
            s.advance_ms(df::bgi::poll_ms);
        }
    }
    return s.input.has_event(kind) ? 1 : 0;
}

DFBGI_WEAK void clearmouseclick(int kind) {
    state().input.clear_events(kind);
}
DFBGI_WEAK void getmouseclick(int kind, int* x, int* y) {
    dfbgi_getmouseclick(kind, x, y);
}
DFBGI_WEAK void setmousequeuestatus(int kind, int status) {
    state().input.set_queued(kind, status != 0);
}
DFBGI_WEAK int mousex(void) {
    state().pump();
    return state().pointer.x;
}
DFBGI_WEAK int mousey(void) {
    state().pump();
    return state().pointer.y;
}

// Handlers are called for the window's events when the library next looks at its events
// (every drawing call's steady refresh, delay, kbhit, getch, the mouse calls); in a headless run
// the scripted clicks reach them one click a call. A null handler unregisters.
DFBGI_WEAK void registermousehandler(int kind, void (*handler)(int x, int y)) {
    const int index = df::bgi::mouse_kind_index(kind);
    if (index >= 0) {
        state().mouse_handlers[static_cast<std::size_t>(index)] = handler;
    }
}
