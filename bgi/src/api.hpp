// What every entry-point file includes: the public declarations (graphics.h) and the state.
// DFBGI_WEAK makes a public BGI entry point a weak symbol, so that a user program's own
// function of that name replaces it instead of clashing with it at link time.
#pragma once

#include "state.hpp"

#include <graphics.h>

#define DFBGI_WEAK __attribute__((weak))
