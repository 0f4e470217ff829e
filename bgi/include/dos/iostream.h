// iostream.h for pre-standard C++ programs: <iostream> with its names in the global namespace.
#ifndef DFBGI_DOS_IOSTREAM_H
#define DFBGI_DOS_IOSTREAM_H

#ifndef __cplusplus
#error "iostream.h is C++: compile this file as C++ (dfbgi does so when it sees iostream.h)"
#endif

#include <iostream>

using std::cerr;
using std::cin;
using std::clog;
using std::cout;
using std::dec;
using std::endl;
using std::ends;
using std::flush;
using std::hex;
using std::ios;
using std::iostream;
using std::istream;
using std::oct;
using std::ostream;
using std::streambuf;
using std::ws;

#endif
