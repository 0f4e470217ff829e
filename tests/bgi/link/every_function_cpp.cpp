// every_function.c compiled as C++: graphics.h from C++ (extern "C", default arguments).
#include "every_function.c"
