// The bios.h shim: bioskey and _bios_keybrd on the graphics window's key queue, with the PC
// keyboard's scan codes for the ASCII keys. Weak definitions.
#include <bios.h>
#include <dfbgi/runtime.h>

#include <cstring>
#include <initializer_list>

#define DFBGI_WEAK __attribute__((weak))

namespace {

// The scan code of the key that types an ASCII character on a US PC keyboard (0 when none).
int scan_code_of(int character) {
    static const char* const rows[] = {"1234567890-=", "qwertyuiop[]", "asdfghjkl;'`",
                                       "zxcvbnm,./"};
    static const char* const shifted_rows[] = {"!@#$%^&*()_+", "QWERTYUIOP{}", "ASDFGHJKL:\"~",
                                               "ZXCVBNM<>?"};
    static const int first_code[] = {0x02, 0x10, 0x1E, 0x2C};
    switch (character) {
    case 27:
        return 0x01;
    case '\b':
        return 0x0E;
    case '\t':
        return 0x0F;
    case '\r':
    case '\n':
        return 0x1C;
    case ' ':
        return 0x39;
    case '\\':
    case '|':
        return 0x2B;
    default:
        break;
    }
    if (character >= 1 && character <= 26) { // Ctrl+letter
        character += 'a' - 1;
    }
    for (int row = 0; row < 4; ++row) {
        for (const char* table : {rows[row], shifted_rows[row]}) {
            const char* found = std::strchr(table, character);
            if (character != 0 && found != nullptr) {
                return first_code[row] + static_cast<int>(found - table);
            }
        }
    }
    return 0;
}

} // namespace

extern "C" {

DFBGI_WEAK int bioskey(int command) {
    if (command == 1) {
        return dfbgi_kbhit() != 0 ? 1 : 0;
    }
    if (command != 0) {
        return 0; // no shift, control or alt held
    }
    const int key = dfbgi_getch();
    if (key == 0 || key == 0xE0) {
        return (dfbgi_getch() & 0xFF) << 8;
    }
    return scan_code_of(key) << 8 | (key & 0xFF);
}

DFBGI_WEAK unsigned _bios_keybrd(unsigned command) {
    return static_cast<unsigned>(bioskey(static_cast<int>(command & 0x0F)));
}

} // extern "C"
