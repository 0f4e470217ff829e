/* mem.h for old DOS programs: memset, memcpy and the rest of string.h, plus setmem and movmem. */
#ifndef DFBGI_DOS_MEM_H
#define DFBGI_DOS_MEM_H

#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

void setmem(void* destination, unsigned length, char value);
/* Copies correctly when the blocks overlap (memmove). */
void movmem(const void* source, void* destination, unsigned length);

#ifdef __cplusplus
}
#endif

#endif
