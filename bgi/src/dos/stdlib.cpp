// The stdlib.h shim's Borland additions: itoa, ltoa, ultoa. Weak definitions.
#include <stdlib.h>

#define DFBGI_WEAK __attribute__((weak))

namespace {

char* unsigned_to_text(unsigned long value, char* buffer, int radix, bool negative) {
    if (radix < 2 || radix > 36) {
        buffer[0] = '\0';
        return buffer;
    }
    char digits[72];
    int count = 0;
    do {
        const int digit = static_cast<int>(value % static_cast<unsigned long>(radix));
        digits[count++] = static_cast<char>(digit < 10 ? '0' + digit : 'a' + digit - 10);
        value /= static_cast<unsigned long>(radix);
    } while (value != 0);
    char* out = buffer;
    if (negative) {
        *out++ = '-';
    }
    while (count > 0) {
        *out++ = digits[--count];
    }
    *out = '\0';
    return buffer;
}

// Base 10 shows the sign; other bases show the value's bits as unsigned (Borland's rule).
char* signed_to_text(long value, unsigned long bits_mask, char* buffer, int radix) {
    if (radix == 10 && value < 0) {
        return unsigned_to_text(0UL - static_cast<unsigned long>(value), buffer, radix, true);
    }
    return unsigned_to_text(static_cast<unsigned long>(value) & bits_mask, buffer, radix, false);
}

} // namespace

extern "C" {

DFBGI_WEAK char* itoa(int value, char* buffer, int radix) {
    return signed_to_text(value, 0xFFFFFFFFUL, buffer, radix);
}

DFBGI_WEAK char* ltoa(long value, char* buffer, int radix) {
    return signed_to_text(value, ~0UL, buffer, radix);
}

DFBGI_WEAK char* ultoa(unsigned long value, char* buffer, int radix) {
    return unsigned_to_text(value, buffer, radix, false);
}

} // extern "C"
