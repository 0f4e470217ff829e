// The mem.h and string.h shims' Borland additions: setmem, movmem, strupr, strlwr, strrev,
// stricmp, strcmpi, strnicmp. Weak definitions.
#include <mem.h>
#include <string.h>

#include <cctype>
#include <cstring>

#define DFBGI_WEAK __attribute__((weak))

namespace {

int lower(char c) {
    return std::tolower(static_cast<unsigned char>(c));
}

} // namespace

extern "C" {

DFBGI_WEAK void setmem(void* destination, unsigned length, char value) {
    std::memset(destination, static_cast<unsigned char>(value), length);
}

DFBGI_WEAK void movmem(const void* source, void* destination, unsigned length) {
    std::memmove(destination, source, length);
}

DFBGI_WEAK char* strupr(char* text) {
    for (char* c = text; *c != '\0'; ++c) {
        *c = static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
    }
    return text;
}

DFBGI_WEAK char* strlwr(char* text) {
    for (char* c = text; *c != '\0'; ++c) {
        *c = static_cast<char>(lower(*c));
    }
    return text;
}

DFBGI_WEAK char* strrev(char* text) {
    std::size_t length = std::strlen(text);
    for (std::size_t i = 0; i < length / 2; ++i) {
        const char kept = text[i];
        text[i] = text[length - 1 - i];
        text[length - 1 - i] = kept;
    }
    return text;
}

DFBGI_WEAK int strnicmp(const char* a, const char* b, size_t length) {
    for (size_t i = 0; i < length; ++i) {
        const int difference = lower(a[i]) - lower(b[i]);
        if (difference != 0 || a[i] == '\0') {
            return difference;
        }
    }
    return 0;
}

DFBGI_WEAK int stricmp(const char* a, const char* b) {
    return strnicmp(a, b, static_cast<size_t>(-1));
}

DFBGI_WEAK int strcmpi(const char* a, const char* b) {
    return strnicmp(a, b, static_cast<size_t>(-1));
}

} // extern "C"
