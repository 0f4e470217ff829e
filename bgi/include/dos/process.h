/* process.h for old DOS programs: exit and abort (from the C library). */
#ifndef DFBGI_DOS_PROCESS_H
#define DFBGI_DOS_PROCESS_H

#include <stdlib.h>
#include <unistd.h>

#endif
