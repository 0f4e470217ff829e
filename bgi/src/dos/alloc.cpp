// The alloc.h shim: the far-heap names on malloc, and coreleft. Weak definitions.
#include <alloc.h>

#include <cstdlib>

#define DFBGI_WEAK __attribute__((weak))

extern "C" {

DFBGI_WEAK void* farmalloc(unsigned long size) {
    return std::malloc(size);
}

DFBGI_WEAK void* farcalloc(unsigned long count, unsigned long size) {
    return std::calloc(count, size);
}

DFBGI_WEAK void* farrealloc(void* block, unsigned long size) {
    return std::realloc(block, size);
}

DFBGI_WEAK void farfree(void* block) {
    std::free(block);
}

DFBGI_WEAK unsigned long coreleft(void) {
    return 640UL * 1024UL;
}

DFBGI_WEAK unsigned long farcoreleft(void) {
    return 640UL * 1024UL;
}

} // extern "C"
