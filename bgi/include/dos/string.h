/* string.h for old DOS programs: the C library's, plus Borland's strupr, strlwr, strrev,
   stricmp, strcmpi and strnicmp. */
#ifndef DFBGI_DOS_STRING_H
#define DFBGI_DOS_STRING_H

/* #include_next is a GCC extension: this header stands in for a system one. */
#if defined(__GNUC__)
#pragma GCC system_header
#endif

#include_next <string.h>

#ifdef __cplusplus
extern "C" {
#endif

char* strupr(char* text);
char* strlwr(char* text);
char* strrev(char* text);
int stricmp(const char* a, const char* b);
int strcmpi(const char* a, const char* b);
int strnicmp(const char* a, const char* b, size_t length);

#ifdef __cplusplus
}
#endif

#endif
