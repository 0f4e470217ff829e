/* stdlib.h for old DOS programs: the C library's, plus Borland's random(n), randomize, itoa,
   ltoa and ultoa. random and randomize are graphics.h's macros (for dfbgi_random and
   dfbgi_randomize), so that glibc's long random(void) and a program's own random both stay. */
#ifndef DFBGI_DOS_STDLIB_H
#define DFBGI_DOS_STDLIB_H

/* #include_next is a GCC extension: this header stands in for a system one. */
#if defined(__GNUC__)
#pragma GCC system_header
#endif

/* If a program defined random(n) first, the C library's declaration must not meet it. */
#pragma push_macro("random")
#undef random
#include_next <stdlib.h>
#pragma pop_macro("random")

#include <dfbgi/runtime.h>

/* The same definition as graphics.h's: variadic, so that a C++ library's random(a, b) still
   compiles (under the new name). */
#ifndef random
#define random(...) dfbgi_random(__VA_ARGS__)
#endif
#ifndef randomize
#define randomize() dfbgi_randomize()
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* value in base radix (2..36) into buffer; a '-' for negative values in base 10 only (other
   bases show the bits), as Borland's. */
char* itoa(int value, char* buffer, int radix);
char* ltoa(long value, char* buffer, int radix);
char* ultoa(unsigned long value, char* buffer, int radix);

#ifdef __cplusplus
}
#endif

#endif
