// fstream.h for pre-standard C++ programs: <fstream> with its names in the global namespace.
#ifndef DFBGI_DOS_FSTREAM_H
#define DFBGI_DOS_FSTREAM_H

#include "iostream.h"
#include <fstream>

using std::filebuf;
using std::fstream;
using std::ifstream;
using std::ofstream;

#endif
