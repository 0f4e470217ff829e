/* malloc.h for old DOS programs: the C library's, plus alloc.h's far-heap names. */
#ifndef DFBGI_DOS_MALLOC_H
#define DFBGI_DOS_MALLOC_H

/* #include_next is a GCC extension: this header stands in for a system one. */
#if defined(__GNUC__)
#pragma GCC system_header
#endif

#include_next <malloc.h>

#include "alloc.h"

#endif
