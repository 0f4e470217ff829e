/* alloc.h for old DOS programs: malloc and friends, with the far-heap names and coreleft. */
#ifndef DFBGI_DOS_ALLOC_H
#define DFBGI_DOS_ALLOC_H

#include <stdlib.h>

#ifdef __cplusplus
extern "C" {
#endif

void* farmalloc(unsigned long size);
void* farcalloc(unsigned long count, unsigned long size);
void* farrealloc(void* block, unsigned long size);
void farfree(void* block);
/* There is no 640 KB limit: both report 640 KB free. */
unsigned long coreleft(void);
unsigned long farcoreleft(void);

#ifdef __cplusplus
}
#endif

#endif
