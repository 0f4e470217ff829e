// iomanip.h for pre-standard C++ programs: <iomanip> with its names in the global namespace.
#ifndef DFBGI_DOS_IOMANIP_H
#define DFBGI_DOS_IOMANIP_H

#include "iostream.h"
#include <iomanip>

using std::fixed;
using std::left;
using std::resetiosflags;
using std::right;
using std::scientific;
using std::setbase;
using std::setfill;
using std::setiosflags;
using std::setprecision;
using std::setw;
using std::showpoint;

#endif
