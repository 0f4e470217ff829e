/* Included by dfbgi before each program it compiles (gcc -include). The C library's stdlib.h
   comes first through the shim, so that its random(void) never meets graphics.h's random(n). */
#ifndef DFBGI_DOS_PRELUDE_H
#define DFBGI_DOS_PRELUDE_H

#include <stdlib.h>

#endif
