// Opaque spans in 32-byte stores where the CPU has AVX2, chosen at run time so that one build
// runs on any x86-64. Store throughput into a band held in L2, rows of 101 pixels at random
// places in a 1920 x 96 band, on the Zen 5 of the ninth session: 13-16 Gpix/s in 16-byte
// stores, 16-18 in 32-byte ones (64-byte AVX-512 stores gained nothing more). A rectangle's
// rows are one call (fill_block_wide), not one call a row: W5r 10.4 -> 7.7 M instructions a
// frame, 9 % faster (the median of ten alternated pairs of 40-frame runs, tenth session).
#include "raster/canvas.hpp"

#if DF_WIDE_SPAN_STORES
#include <immintrin.h>

namespace df::raster {

const bool wide_span_stores = [] {
    __builtin_cpu_init(); // may run before the library's own initialisers
    return __builtin_cpu_supports("avx2") != 0;
}();

namespace {

// Eight pixels from q on (any alignment: on an aligned address as fast as an aligned store).
__attribute__((target("avx2"), always_inline)) inline void store8(std::uint32_t* q, __m256i value) {
    _mm256_storeu_si256(reinterpret_cast<__m256i_u*>(q), value);
}

// The span of fill_pixels_wide: an unaligned store at each end and aligned ones between
// (overlapping the ends), since a 32-byte store across a cache line costs two, and at a random
// pixel nearly half would.
__attribute__((target("avx2"), always_inline)) inline void span8(std::uint32_t* p, int n,
                                                                 __m256i value) {
    assert(n >= 8);
    std::uint32_t* const last = p + n - 8; // where the last store starts
    auto* q = reinterpret_cast<std::uint32_t*>((reinterpret_cast<std::uintptr_t>(p) + 32) &
                                               ~std::uintptr_t{31});
    store8(p, value);
    // Each store below starts before `last`, so ends before the span's end; they reach `last`.
    for (; q + 8 < last; q += 16) {
        store8(q, value);
        store8(q + 8, value);
    }
    if (q < last) {
        store8(q, value);
    }
    store8(last, value);
}

} // namespace

__attribute__((target("avx2"))) void fill_pixels_wide(std::uint32_t* p, int n, std::uint32_t v) {
    span8(p, n, _mm256_set1_epi32(static_cast<int>(v)));
}

__attribute__((target("avx2"))) void fill_block_wide(std::uint32_t* p, std::ptrdiff_t step,
                                                     int rows, int n, std::uint32_t v) {
    const __m256i value = _mm256_set1_epi32(static_cast<int>(v));
    for (int r = 0; r < rows; ++r, p += step) {
        span8(p, n, value);
    }
}

} // namespace df::raster
#endif
