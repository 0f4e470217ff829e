// The conio.h shim: getche and the console text functions (clrscr, gotoxy, textcolor,
// cprintf...) on the terminal, with ANSI sequences only when standard output is a terminal.
// Every definition is weak so that a program may define its own of any of them.
#include <conio.h>
#include <dfbgi/runtime.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>

#define DFBGI_WEAK __attribute__((weak))

namespace {

// What DOS's console kept: the cursor (1-based), the text attribute, the window.
struct Console {
    int x = 1;
    int y = 1;
    int foreground = LIGHTGRAY;
    int background = BLACK;
    bool blink = false;
    int left = 1;
    int top = 1;
    int right = 80;
    int bottom = 25;
};

Console& console() {
    static Console state;
    return state;
}

bool is_terminal() {
    return isatty(STDOUT_FILENO) == 1;
}

// DOS colour order is blue-green-red (BLUE=1, GREEN=2, RED=4); ANSI's is red-green-blue.
int ansi_colour(int dos_colour) {
    static const int order[8] = {0, 4, 2, 6, 1, 5, 3, 7};
    return order[dos_colour & 7];
}

std::string attribute_sequence() {
    const Console& state = console();
    const int foreground = state.foreground & 15;
    const int background = state.background & 7;
    std::string sequence = "\x1b[0";
    if (state.blink) {
        sequence += ";5";
    }
    sequence += ";" + std::to_string((foreground >= 8 ? 90 : 30) + ansi_colour(foreground));
    sequence += ";" + std::to_string(40 + ansi_colour(background)) + "m";
    return sequence;
}

// Moves the tracked cursor over text as the DOS console did (wrapping inside the window).
void advance_over(const char* text, std::size_t length) {
    Console& state = console();
    const int width = state.right - state.left + 1;
    for (std::size_t i = 0; i < length; ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++state.y;
            state.x = 1;
        } else if (c == '\r') {
            state.x = 1;
        } else if (c == '\b') {
            state.x = state.x > 1 ? state.x - 1 : 1;
        } else if (c == '\t') {
            state.x = ((state.x - 1) / 8 + 1) * 8 + 1;
        } else {
            ++state.x;
        }
        if (state.x > width) {
            state.x = 1;
            ++state.y;
        }
    }
}

// Console output: coloured on a terminal; plain and in order with printf's otherwise.
int console_write(const char* text, std::size_t length) {
    const bool coloured = is_terminal();
    if (coloured) {
        std::fputs(attribute_sequence().c_str(), stdout);
    }
    const std::size_t written = std::fwrite(text, 1, length, stdout);
    if (coloured) {
        std::fputs("\x1b[0m", stdout);
    }
    std::fflush(stdout);
    advance_over(text, written);
    return static_cast<int>(written);
}

void write_sequence(const std::string& sequence) {
    if (is_terminal()) {
        std::fputs(sequence.c_str(), stdout);
        std::fflush(stdout);
    }
}

void move_terminal_cursor() {
    const Console& state = console();
    write_sequence("\x1b[" + std::to_string(state.top - 1 + state.y) + ";" +
                   std::to_string(state.left - 1 + state.x) + "H");
}

} // namespace

extern "C" {

DFBGI_WEAK int getche(void) {
    const int key = dfbgi_getch();
    if (key != 0) {
        const char echoed = static_cast<char>(key == '\r' ? '\n' : key);
        console_write(&echoed, 1);
    }
    return key;
}

DFBGI_WEAK void clrscr(void) {
    Console& state = console();
    write_sequence(attribute_sequence() + "\x1b[2J\x1b[H\x1b[0m");
    state.x = 1;
    state.y = 1;
}

DFBGI_WEAK void clreol(void) {
    write_sequence(attribute_sequence() + "\x1b[K\x1b[0m");
}

DFBGI_WEAK void delline(void) {
    write_sequence("\x1b[M");
}

DFBGI_WEAK void insline(void) {
    write_sequence("\x1b[L");
}

DFBGI_WEAK void gotoxy(int x, int y) {
    Console& state = console();
    const int width = state.right - state.left + 1;
    const int height = state.bottom - state.top + 1;
    if (x < 1 || y < 1 || x > width || y > height) {
        return; // DOS ignored positions outside the window
    }
    if (is_terminal()) {
        state.x = x;
        state.y = y;
        move_terminal_cursor();
        return;
    }
    // Plain output cannot move back; moving down or right becomes newlines and spaces, so
    // that text placed with gotoxy still reads in order.
    if (y > state.y) {
        for (int row = state.y; row < y; ++row) {
            std::fputc('\n', stdout);
        }
        state.x = 1;
    }
    for (int column = state.x; column < x; ++column) {
        std::fputc(' ', stdout);
    }
    std::fflush(stdout);
    state.x = x > state.x || y > state.y ? x : state.x;
    state.y = y > state.y ? y : state.y;
}

DFBGI_WEAK int wherex(void) {
    return console().x;
}

DFBGI_WEAK int wherey(void) {
    return console().y;
}

DFBGI_WEAK void textcolor(int color) {
    console().foreground = color & 15;
    console().blink = (color & BLINK) != 0;
}

DFBGI_WEAK void textbackground(int color) {
    console().background = color & 7;
}

DFBGI_WEAK void textattr(int attribute) {
    console().foreground = attribute & 15;
    console().background = (attribute >> 4) & 7;
    console().blink = (attribute & BLINK) != 0;
}

DFBGI_WEAK void highvideo(void) {
    console().foreground |= 8;
}

DFBGI_WEAK void lowvideo(void) {
    console().foreground &= 7;
}

DFBGI_WEAK void normvideo(void) {
    console().foreground = LIGHTGRAY;
    console().background = BLACK;
    console().blink = false;
}

DFBGI_WEAK void textmode(int mode) {
    (void)mode;
    normvideo();
    clrscr();
}

DFBGI_WEAK void _setcursortype(int shape) {
    write_sequence(shape == _NOCURSOR ? "\x1b[?25l" : "\x1b[?25h");
}

DFBGI_WEAK void window(int left, int top, int right, int bottom) {
    if (left < 1 || top < 1 || right > 80 || bottom > 25 || left > right || top > bottom) {
        return;
    }
    Console& state = console();
    state.left = left;
    state.top = top;
    state.right = right;
    state.bottom = bottom;
    state.x = 1;
    state.y = 1;
}

DFBGI_WEAK int putch(int c) {
    const char character = static_cast<char>(c);
    console_write(&character, 1);
    return c & 0xFF;
}

DFBGI_WEAK int cputs(const char* text) {
    console_write(text, std::strlen(text));
    return 0;
}

DFBGI_WEAK int cprintf(const char* format, ...) {
    va_list arguments;
    va_start(arguments, format);
    va_list copy;
    va_copy(copy, arguments);
    const int length = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (length < 0) {
        va_end(arguments);
        return length;
    }
    std::string text(static_cast<std::size_t>(length) + 1, '\0');
    std::vsnprintf(text.data(), text.size(), format, arguments);
    va_end(arguments);
    return console_write(text.data(), static_cast<std::size_t>(length));
}

DFBGI_WEAK char* cgets(char* buffer) {
    const int wanted = static_cast<unsigned char>(buffer[0]);
    int count = 0;
    for (;;) {
        const int key = dfbgi_getch();
        if (key == '\r' || key == '\n' || key < 0) {
            break;
        }
        if (key == '\b') {
            if (count > 0) {
                --count;
                console_write("\b \b", 3);
            }
            continue;
        }
        if (key == 0) {
            dfbgi_getch(); // the scan code of an extended key: not part of a line
            continue;
        }
        if (count < wanted - 1) {
            buffer[2 + count] = static_cast<char>(key);
            ++count;
            const char echoed = static_cast<char>(key);
            console_write(&echoed, 1);
        }
    }
    buffer[2 + count] = '\0';
    buffer[1] = static_cast<char>(count);
    return buffer + 2;
}

DFBGI_WEAK int cscanf(const char* format, ...) {
    char line[130];
    line[0] = static_cast<char>(sizeof line - 3);
    const char* text = cgets(line);
    va_list arguments;
    va_start(arguments, format);
    const int converted = std::vsscanf(text, format, arguments);
    va_end(arguments);
    return converted;
}

} // extern "C"
