// CoverageMask: which pixels of a band of rows are already painted by something in front, one
// bit a pixel, for painting opaque spans front to back (the last primitive first). A span then
// stores only the pixels that nothing drawn after it covers, so in a pile of opaque fills each
// pixel is written once, by the topmost, and the background only where nothing lies: hidden
// surface removal with a coverage bitmap (the span-buffer idea of scan-line renderers), exact
// because an opaque span's pixels do not depend on what lies under them.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace df::raster {

class CoverageMask {
public:
    // Device rows y0 … y1, columns 0 … width - 1, nothing covered.
    void reset(int width, int y0, int y1) {
        assert(width >= 0 && y1 >= y0 - 1);
        words_ = static_cast<std::size_t>((width + 63) / 64);
        width_ = width;
        y0_ = y0;
        y1_ = y1;
        bits_.assign(words_ * static_cast<std::size_t>(y1 - y0 + 1), 0);
    }

    int width() const { return width_; }
    int first_row() const { return y0_; }
    int last_row() const { return y1_; }

    bool covered(int x, int y) const {
        assert(x >= 0 && x < width_ && y >= y0_ && y <= y1_);
        return (row(y)[x >> 6] >> (x & 63)) & 1u;
    }

    // Calls paint(a, b) for each maximal run a … b of pixels of x0 … x1 in row y that are not
    // covered, in increasing x, and covers x0 … x1. 0 <= x0 <= x1 < width, y inside the rows.
    // A first look at the span's words without branches sorts out the two common cases, a span
    // hidden behind what is covered and a span with nothing in front; only a span partly
    // covered goes through its runs word by word.
    template <class Paint>
    void cover(int y, int x0, int x1, Paint&& paint) {
        assert(x0 >= 0 && x0 <= x1 && x1 < width_ && y >= y0_ && y <= y1_);
        std::uint64_t* const bits = row(y);
        const int w0 = x0 >> 6;
        const int w1 = x1 >> 6;
        constexpr std::uint64_t all = ~std::uint64_t{0};
        const std::uint64_t first = all << (x0 & 63);
        const std::uint64_t last = all >> (63 - (x1 & 63));
        const auto span_of = [=](int w) {
            return (w == w0 ? first : all) & (w == w1 ? last : all);
        };
        // The first and last words apart, the middle ones (mostly none) in a loop.
        std::uint64_t free = 0;
        std::uint64_t taken = 0;
        if (w0 == w1) {
            const std::uint64_t span = first & last;
            const std::uint64_t was = bits[w0];
            free = span & ~was;
            if (free == 0) {
                return; // hidden
            }
            if (free == span) {
                bits[w0] = was | span;
                paint(x0, x1);
                return;
            }
        } else {
            free = (first & ~bits[w0]) | (last & ~bits[w1]);
            taken = (first & bits[w0]) | (last & bits[w1]);
            for (int w = w0 + 1; w < w1; ++w) {
                free |= ~bits[w];
                taken |= bits[w];
            }
            if (free == 0) {
                return; // hidden
            }
            if (taken == 0) {
                bits[w0] |= first;
                for (int w = w0 + 1; w < w1; ++w) {
                    bits[w] |= all; // (not =: g++ makes that a call to memset)
                }
                bits[w1] |= last;
                paint(x0, x1);
                return;
            }
        }
        int open = -1; // the first pixel of the run being found, or -1 between runs
        for (int w = w0; w <= w1; ++w) {
            const std::uint64_t span = span_of(w);
            const std::uint64_t was = bits[w];
            bits[w] = was | span;
            free = span & ~was;
            taken = span & was;
            const int base = w << 6;
            // Words wholly free or wholly taken (most of a long span) in one step.
            if (free == span) {
                open = open >= 0 ? open : base + __builtin_ctzll(span);
                continue;
            }
            if (free == 0) {
                if (open >= 0) {
                    paint(open, base + __builtin_ctzll(span) - 1);
                    open = -1;
                }
                continue;
            }
            for (;;) {
                if (open >= 0) {
                    if (taken == 0) {
                        break; // the run goes on into the next word
                    }
                    const int t = __builtin_ctzll(taken);
                    paint(open, base + t - 1);
                    open = -1;
                    free &= all << t;
                } else {
                    if (free == 0) {
                        break;
                    }
                    const int f = __builtin_ctzll(free);
                    open = base + f;
                    taken &= all << f;
                }
            }
        }
        if (open >= 0) {
            paint(open, x1);
        }
    }

private:
    std::uint64_t* row(int y) { return bits_.data() + static_cast<std::size_t>(y - y0_) * words_; }
    const std::uint64_t* row(int y) const {
        return bits_.data() + static_cast<std::size_t>(y - y0_) * words_;
    }

    std::vector<std::uint64_t> bits_;
    std::size_t words_ = 0;
    int width_ = 0;
    int y0_ = 0;
    int y1_ = -1;
};

} // namespace df::raster
