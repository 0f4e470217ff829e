// The dos.h shim: sleep, sound, the clock and the calendar (repeatable in headless runs), and
// int86 with the INT 33h mouse, INT 16h keyboard and INT 10h mode calls. Weak definitions.
#include <bios.h>
#include <dfbgi/runtime.h>
#include <dos.h>

#include <cstdio>
#include <ctime>
#include <set>
#include <utility>
#include <vector>

#define DFBGI_WEAK __attribute__((weak))

namespace {

// The headless clock starts at 10:10:00 on 15 April 1992 (a Wednesday), in UTC.
constexpr long long headless_epoch_seconds = 703332600LL;

// settime / setdate move our clock, not the system's.
long long& clock_offset_seconds() {
    static long long offset = 0;
    return offset;
}

struct Moment {
    std::tm calendar{};
    int hundredths = 0;
};

Moment now() {
    Moment moment;
    if (dfbgi_is_headless() != 0) {
        const unsigned long elapsed_ms = dfbgi_now_ms();
        const std::time_t seconds =
            static_cast<std::time_t>(headless_epoch_seconds + clock_offset_seconds() +
                                     static_cast<long long>(elapsed_ms / 1000));
        gmtime_r(&seconds, &moment.calendar);
        moment.hundredths = static_cast<int>((elapsed_ms % 1000) / 10);
        return moment;
    }
    std::timespec real{};
    clock_gettime(CLOCK_REALTIME, &real);
    const std::time_t seconds = static_cast<std::time_t>(real.tv_sec + clock_offset_seconds());
    localtime_r(&seconds, &moment.calendar);
    moment.hundredths = static_cast<int>(real.tv_nsec / 10000000L);
    return moment;
}

long long seconds_of(const std::tm& calendar) {
    std::tm copy = calendar;
    return static_cast<long long>(timegm(&copy));
}

// INT 33h: the driver's own state (ranges, the position set by function 4, the clicks that
// functions 5 and 6 have not reported yet).
struct Click {
    int x = 0;
    int y = 0;
    int button = 0; // 1 left, 2 right, 4 middle
};

struct Mouse {
    int x_low = 0;
    int x_high = 32767;
    int y_low = 0;
    int y_high = 32767;
    bool position_set = false;
    int set_x = 0;
    int set_y = 0;
    int real_x_when_set = 0;
    int real_y_when_set = 0;
    std::vector<Click> unreported_presses;
    std::vector<Click> unreported_releases;
};

Mouse& mouse() {
    static Mouse state;
    return state;
}

int clamp(int value, int low, int high) {
    return value < low ? low : (value > high ? high : value);
}

void take_new_clicks() {
    Mouse& state = mouse();
    Click click;
    while (dfbgi_next_click(&click.x, &click.y, &click.button) != 0) {
        state.unreported_presses.push_back(click);
        state.unreported_releases.push_back(click);
    }
}

// Function 3: position and buttons held. In a headless run the runtime shows each scripted
// click as one poll with its button down and the next with it up; a poll that finds nothing
// lets the program's clock run a millisecond, so that a loop waiting for a click that will
// never come reaches the frame or time cap instead of spinning for ever.
void mouse_status(int& x, int& y, int& buttons) {
    Mouse& state = mouse();
    if (dfbgi_mouse_state(&x, &y, &buttons) == 0) {
        x = 0;
        y = 0;
        buttons = 0;
    }
    if (dfbgi_is_headless() != 0 && buttons == 0) {
        dfbgi_delay(1);
    }
    if (state.position_set) {
        if (x == state.real_x_when_set && y == state.real_y_when_set) {
            x = state.set_x;
            y = state.set_y;
        } else {
            state.position_set = false;
        }
    }
    x = clamp(x, state.x_low, state.x_high);
    y = clamp(y, state.y_low, state.y_high);
}

// Functions 5 and 6: how many presses (releases) of one button since the last call, and where
// the last one was.
void button_events(std::vector<Click>& events, int button_number, union REGS& result) {
    take_new_clicks();
    const int button = button_number == 0 ? 1 : (button_number == 1 ? 2 : 4);
    int count = 0;
    Click last;
    std::vector<Click> kept;
    for (const Click& click : events) {
        if (click.button == button) {
            ++count;
            last = click;
        } else {
            kept.push_back(click);
        }
    }
    events = std::move(kept);
    int x = 0;
    int y = 0;
    int buttons = 0;
    mouse_status(x, y, buttons);
    result.x.ax = static_cast<unsigned short>(buttons);
    result.x.bx = static_cast<unsigned short>(count);
    result.x.cx = static_cast<unsigned short>(count > 0 ? last.x : x);
    result.x.dx = static_cast<unsigned short>(count > 0 ? last.y : y);
}

// INT 33h functions 7 and 8: a cursor range from CX to DX, either way round.
void set_range(int& low, int& high, const union REGS& call) {
    low = static_cast<short>(call.x.cx);
    high = static_cast<short>(call.x.dx);
    if (low > high) {
        std::swap(low, high);
    }
}

void mouse_call(union REGS& result) {
    Mouse& state = mouse();
    switch (result.x.ax) {
    case 0: { // reset: is there a mouse (a graphics window), and how many buttons
        int x = 0;
        int y = 0;
        int buttons = 0;
        // (a headless run's mouse_state would take a scripted click)
        const bool present = dfbgi_is_headless() != 0 || dfbgi_mouse_state(&x, &y, &buttons) != 0;
        state = Mouse{};
        result.x.ax = present ? 0xFFFFu : 0u;
        result.x.bx = present ? 3u : 0u;
        break;
    }
    case 1: // show and hide the cursor: the window's pointer is always shown
    case 2:
        break;
    case 3: {
        int x = 0;
        int y = 0;
        int buttons = 0;
        mouse_status(x, y, buttons);
        result.x.bx = static_cast<unsigned short>(buttons);
        result.x.cx = static_cast<unsigned short>(x);
        result.x.dx = static_cast<unsigned short>(y);
        break;
    }
    case 4: { // the pointer cannot be moved: report the position until the real one moves
        int x = 0;
        int y = 0;
        int buttons = 0;
        if (dfbgi_is_headless() == 0) {
            dfbgi_mouse_state(&x, &y, &buttons);
        }
        state.position_set = true;
        state.set_x = static_cast<short>(result.x.cx);
        state.set_y = static_cast<short>(result.x.dx);
        state.real_x_when_set = x;
        state.real_y_when_set = y;
        break;
    }
    case 5:
        button_events(state.unreported_presses, result.x.bx, result);
        break;
    case 6:
        button_events(state.unreported_releases, result.x.bx, result);
        break;
    case 7:
        set_range(state.x_low, state.x_high, result);
        break;
    case 8:
        set_range(state.y_low, state.y_high, result);
        break;
    default:
        result.x.cflag = 1;
        break;
    }
}

void notice_unemulated(int interrupt_number, int function) {
    static std::set<std::pair<int, int>> noticed;
    if (noticed.insert({interrupt_number, function}).second) {
        std::fprintf(stderr,
                     "dfbgi: int86(0x%02X) with AH=0x%02X (AX=0x%04X) is not emulated; ignored\n",
                     static_cast<unsigned>(interrupt_number), static_cast<unsigned>(function >> 8),
                     static_cast<unsigned>(function));
    }
}

} // namespace

extern "C" {

DFBGI_WEAK unsigned dfbgi_sleep(unsigned seconds) {
    dfbgi_delay(seconds * 1000u);
    return 0;
}

DFBGI_WEAK void sound(unsigned frequency) {
    (void)frequency;
}

DFBGI_WEAK void nosound(void) {}

DFBGI_WEAK void gettime(struct time* now_time) {
    const Moment moment = now();
    now_time->ti_hour = static_cast<unsigned char>(moment.calendar.tm_hour);
    now_time->ti_min = static_cast<unsigned char>(moment.calendar.tm_min);
    now_time->ti_sec = static_cast<unsigned char>(moment.calendar.tm_sec);
    now_time->ti_hund = static_cast<unsigned char>(moment.hundredths);
}

DFBGI_WEAK void dfbgi_getdate(struct date* today) {
    const Moment moment = now();
    today->da_year = moment.calendar.tm_year + 1900;
    today->da_mon = static_cast<char>(moment.calendar.tm_mon + 1);
    today->da_day = static_cast<char>(moment.calendar.tm_mday);
}

DFBGI_WEAK void settime(const struct time* wanted) {
    const Moment moment = now();
    std::tm changed = moment.calendar;
    changed.tm_hour = wanted->ti_hour;
    changed.tm_min = wanted->ti_min;
    changed.tm_sec = wanted->ti_sec;
    clock_offset_seconds() += seconds_of(changed) - seconds_of(moment.calendar);
}

DFBGI_WEAK void setdate(const struct date* wanted) {
    const Moment moment = now();
    std::tm changed = moment.calendar;
    changed.tm_year = wanted->da_year - 1900;
    changed.tm_mon = wanted->da_mon - 1;
    changed.tm_mday = wanted->da_day;
    clock_offset_seconds() += seconds_of(changed) - seconds_of(moment.calendar);
}

DFBGI_WEAK int int86(int interrupt_number, union REGS* in, union REGS* out) {
    union REGS result = *in; // out may be in
    result.x.cflag = 0;
    switch (interrupt_number) {
    case 0x33:
        mouse_call(result);
        break;
    case 0x16: {
        const int function = result.h.ah & 0x0F; // 10h..12h are the enhanced 00h..02h
        if (function <= 2) {
            const int key = bioskey(function);
            result.x.ax = static_cast<unsigned short>(function == 2 ? 0 : key);
            if (function == 1) {
                // ZF (bit 6 of the flags) set when no key is waiting
                result.x.flags = static_cast<unsigned short>(key == 0 ? 0x40 : 0);
            }
        } else {
            notice_unemulated(interrupt_number, result.x.ax);
            result.x.cflag = 1;
        }
        break;
    }
    case 0x10:
        if (result.h.ah == 0x00) {
            break; // set video mode: the graphics window is whatever initgraph made
        }
        if (result.h.ah == 0x0F) {
            result.h.al = 0x12; // 640x480 16 colours
            result.h.ah = 80;
            result.h.bh = 0;
            break;
        }
        notice_unemulated(interrupt_number, result.x.ax);
        result.x.cflag = 1;
        break;
    default:
        notice_unemulated(interrupt_number, result.x.ax);
        result.x.cflag = 1;
        break;
    }
    if (result.x.cflag != 0 && interrupt_number == 0x33) {
        notice_unemulated(interrupt_number, result.x.ax);
    }
    *out = result;
    return result.x.ax;
}

DFBGI_WEAK int int86x(int interrupt_number, union REGS* in, union REGS* out,
                      struct SREGS* segments) {
    (void)segments;
    return int86(interrupt_number, in, out);
}

DFBGI_WEAK void segread(struct SREGS* segments) {
    *segments = SREGS{};
}

DFBGI_WEAK void disable(void) {}

DFBGI_WEAK void enable(void) {}

} // extern "C"
