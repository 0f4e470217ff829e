/* The 16-bit compilers' memory-model and calling-convention keywords (far, huge, near, _far,
   __far, interrupt, _Cdecl), which mean nothing in a flat address space: each defined away
   once, for graphics.h and dos.h, either of which may come first. */
#ifndef DFBGI_KEYWORDS_H
#define DFBGI_KEYWORDS_H

#ifndef far
#define far
#endif
#ifndef huge
#define huge
#endif
#ifndef near
#define near
#endif
#ifndef _far
#define _far
#endif
#ifndef __far
#define __far
#endif
#ifndef interrupt
#define interrupt
#endif
#ifndef _Cdecl
#define _Cdecl
#endif

#endif
