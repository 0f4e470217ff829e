// Canvas: the narrow interface every rasterizer writes through, in device space (pixels,
// origin bottom-left, y up) over a PixelView whose row 0 is the top row. It owns the clip
// box: plot() checks it, span() clips once and then fills with a tight loop.
#pragma once

#include "raster/coverage_mask.hpp"

#include <df/color.hpp>
#include <df/framebuffer.hpp>

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cstring>

namespace df::raster {

// Inclusive pixel bounds in device space; empty when x0 > x1 or y0 > y1.
struct DeviceBox {
    int x0 = 0;
    int y0 = 0;
    int x1 = -1;
    int y1 = -1;

    constexpr bool empty() const { return x0 > x1 || y0 > y1; }
    constexpr bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
    friend constexpr DeviceBox intersect(DeviceBox a, DeviceBox b) {
        return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                std::min(a.y1, b.y1)};
    }
    friend constexpr bool operator==(const DeviceBox&, const DeviceBox&) = default;
};

// Source-over of a straight-alpha ARGB color onto an opaque destination pixel.
constexpr std::uint32_t blend_over(std::uint32_t dst, std::uint32_t src) {
    const std::uint32_t a = src >> 24;
    if (a == 255) {
        return src;
    }
    if (a == 0) {
        return dst;
    }
    const std::uint32_t ia = 255 - a;
    auto channel = [&](int shift) {
        const std::uint32_t s = (src >> shift) & 0xFF;
        const std::uint32_t d = (dst >> shift) & 0xFF;
        // (s*a + d*(255-a)) / 255, rounded, exact for all 8-bit inputs
        std::uint32_t v = s * a + d * ia + 128;
        v = (v + (v >> 8)) >> 8;
        return v << shift;
    };
    const std::uint32_t da = dst >> 24;
    const std::uint32_t out_a = a + ((da * ia + 127) / 255);
    return (out_a << 24) | channel(16) | channel(8) | channel(0);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define DF_WIDE_SPAN_STORES 1
// Whether this CPU has AVX2 (found once, at start-up): spans of at least wide_span_pixels are
// then stored 32 bytes at a time by fill_pixels_wide (span_fill_wide.cpp), the rest of the
// build being for any x86-64 (SSE2, 16-byte stores).
extern const bool wide_span_stores;
constexpr int wide_span_pixels = 64;
// n >= 8 copies of v from p on, in 32-byte stores; only where wide_span_stores.
void fill_pixels_wide(std::uint32_t* p, int n, std::uint32_t v);
// fill_pixels_wide on `rows` >= 0 rows, the first from p on, each `step` pixels from the one
// before.
void fill_block_wide(std::uint32_t* p, std::ptrdiff_t step, int rows, int n, std::uint32_t v);
#endif

// n >= 0 copies of v from p on, in 16-byte stores. Written as groups of adjacent stores
// because g++ -O2 (the "very cheap" vectoriser) leaves a loop with a run-time count scalar,
// std::fill_n included, while it merges adjacent stores of one value into vector stores. The
// last group overlaps the one before instead of finishing with a scalar loop.
inline void fill_pixels_narrow(std::uint32_t* p, int n, std::uint32_t v) {
    const auto store8 = [v](std::uint32_t* q) {
        q[0] = v;
        q[1] = v;
        q[2] = v;
        q[3] = v;
        q[4] = v;
        q[5] = v;
        q[6] = v;
        q[7] = v;
    };
    const auto store4 = [v](std::uint32_t* q) {
        q[0] = v;
        q[1] = v;
        q[2] = v;
        q[3] = v;
    };
    if (n >= 8) {
        int i = 0;
        for (; i + 8 <= n; i += 8) {
            store8(p + i);
        }
        if (i < n) {
            store8(p + n - 8);
        }
    } else if (n >= 4) {
        store4(p);
        store4(p + n - 4);
    } else {
        for (int i = 0; i < n; ++i) {
            p[i] = v;
        }
    }
}

// n >= 0 copies of v from p on: long spans in 32-byte stores where the CPU has them.
inline void fill_pixels(std::uint32_t* p, int n, std::uint32_t v) {
#if DF_WIDE_SPAN_STORES
    if (n >= wide_span_pixels && wide_span_stores) {
        fill_pixels_wide(p, n, v);
        return;
    }
#endif
    fill_pixels_narrow(p, n, v);
}

// fill_pixels(p, n, v) on `rows` >= 0 rows, the first from p on, each `step` pixels (a memory
// stride, maybe negative) from the one before: one call for a rectangle, whose rows are alike.
inline void fill_block(std::uint32_t* p, std::ptrdiff_t step, int rows, int n, std::uint32_t v) {
#if DF_WIDE_SPAN_STORES
    if (n >= wide_span_pixels && wide_span_stores) {
        fill_block_wide(p, step, rows, n, v);
        return;
    }
#endif
    for (int r = 0; r < rows; ++r, p += step) {
        fill_pixels_narrow(p, n, v);
    }
}

// An opaque span painted behind what is in front: the pixels of x0 … x1 in row y (memory `row`)
// that the mask leaves uncovered take v, and the mask covers x0 … x1.
[[gnu::always_inline]] inline void fill_behind(CoverageMask& mask, std::uint32_t* row, int y,
                                               int x0, int x1, std::uint32_t v) {
    // In 16-byte stores: the test for wide ones left cover out of line in Canvas::span (W4f
    // 305 M -> 348 M instructions), and inlining it always put W3's scan line at 948 M, not 826 M.
    mask.cover(y, x0, x1,
               [row, v](int from, int to) { fill_pixels_narrow(row + from, to - from + 1, v); });
}

// What a filled area is painted with: a solid color, or an 8x8 pattern whose set bits take
// `color` and whose clear bits take `background` (BGI's rule). The pattern is anchored to the
// top-left of the framebuffer (memory row r uses pattern row r & 7, column x uses bit
// 7 - (x & 7) of that row), so neighbouring areas line up. Row 0 is the top byte.
struct Paint {
    Color color;
    Color background = colors::black;
    std::uint64_t pattern = 0;
    bool patterned = false;

    static constexpr Paint solid(Color c) { return {c, colors::black, 0, false}; }
    static constexpr Paint with_pattern(Color c, Color bg, std::uint64_t bits) {
        return {c, bg, bits, true};
    }
    constexpr std::uint8_t pattern_row(int memory_row) const {
        return static_cast<std::uint8_t>(pattern >> (8 * (7 - (memory_row & 7))));
    }
};

class Canvas {
public:
    Canvas(PixelView view, DeviceBox clip)
        : view_(view), clip_(intersect(clip, DeviceBox{0, 0, view.width - 1, view.height - 1})) {}
    explicit Canvas(PixelView view) : Canvas(view, {0, 0, view.width - 1, view.height - 1}) {}

    const DeviceBox& clip() const { return clip_; }
    int width() const { return view_.width; }
    int height() const { return view_.height; }

    // Memory row of device row y.
    std::uint32_t* row(int y) const { return view_.row(view_.height - 1 - y); }

    // Spans painted front to back from here on (nullptr: as they come): through the mask, which
    // must hold the clip box's rows and columns; only opaque spans then, and no plots.
    void paint_behind(CoverageMask* coverage) {
        assert(coverage == nullptr || (clip_.empty() || (coverage->first_row() <= clip_.y0 &&
                                                         coverage->last_row() >= clip_.y1 &&
                                                         coverage->width() > clip_.x1)));
        coverage_ = coverage;
    }
    // The mask painted behind (nullptr when painting as spans come), for a rasterizer whose
    // runs are clipped already: fill_behind(*mask, row, y, x0, x1, v) for each run.
    CoverageMask* coverage() const { return coverage_; }

    void plot(int x, int y, Color c) {
        assert(coverage_ == nullptr);
        if (clip_.contains(x, y)) {
            plot_unchecked(x, y, c);
        }
    }
    void plot_unchecked(int x, int y, Color c) {
        assert(clip_.contains(x, y) && coverage_ == nullptr);
        std::uint32_t& p = row(y)[x];
        p = c.opaque() ? c.argb : blend_over(p, c.argb);
    }

    // Pixels x0 … x1 (inclusive) of device row y, clipped.
    void span(int y, int x0, int x1, Color c) {
        if (y < clip_.y0 || y > clip_.y1) {
            return;
        }
        x0 = std::max(x0, clip_.x0);
        x1 = std::min(x1, clip_.x1);
        if (x0 > x1) {
            return;
        }
        if (coverage_ != nullptr) [[unlikely]] {
            assert(c.opaque());
            fill_behind(*coverage_, row(y), y, x0, x1, c.argb);
            return;
        }
        std::uint32_t* p = row(y) + x0;
        const int n = x1 - x0 + 1;
        if (c.opaque()) {
            fill_pixels(p, n, c.argb);
        } else {
            for (int i = 0; i < n; ++i) {
                p[i] = blend_over(p[i], c.argb);
            }
        }
    }

    // Pixels x0 … x1 of device row y with a paint, clipped.
    void span(int y, int x0, int x1, const Paint& paint) {
        if (!paint.patterned) {
            span(y, x0, x1, paint.color);
            return;
        }
        if (y < clip_.y0 || y > clip_.y1) {
            return;
        }
        x0 = std::max(x0, clip_.x0);
        x1 = std::min(x1, clip_.x1);
        if (x0 > x1) {
            return;
        }
        const std::uint8_t bits = paint.pattern_row(view_.height - 1 - y);
        if (bits == 0xFF || bits == 0x00) {
            span(y, x0, x1, bits ? paint.color : paint.background);
            return;
        }
        // The row's eight colors twice, so that any eight consecutive pixels are one copy from
        // index x & 7; a run of eight or more is such copies, the last overlapping.
        std::uint32_t period[16];
        for (int k = 0; k < 8; ++k) {
            period[k] = ((bits >> (7 - k)) & 1u) ? paint.color.argb : paint.background.argb;
            period[k + 8] = period[k];
        }
        std::uint32_t* p = row(y);
        if (coverage_ != nullptr) [[unlikely]] {
            assert(paint.color.opaque() && paint.background.opaque());
            coverage_->cover(y, x0, x1,
                             [p, &period](int a, int b) { periodic_run(p, a, b, period); });
            return;
        }
        if (!paint.color.opaque() || !paint.background.opaque()) {
            for (int x = x0; x <= x1; ++x) {
                p[x] = blend_over(p[x], period[x & 7]);
            }
            return;
        }
        periodic_run(p, x0, x1, period);
    }

    // The pixel at device (x, y); (x, y) must lie in the view.
    std::uint32_t pixel(int x, int y) const {
        assert(x >= 0 && y >= 0 && x < view_.width && y < view_.height);
        return row(y)[x];
    }

private:
    // Pixels x0 … x1 of the row p take period[x & 7] (period: the eight colours twice).
    static void periodic_run(std::uint32_t* p, int x0, int x1, const std::uint32_t* period) {
        if (x1 - x0 < 7) {
            for (int x = x0; x <= x1; ++x) {
                p[x] = period[x & 7];
            }
            return;
        }
        int x = x0;
        for (; x <= x1 - 7; x += 8) {
            std::memcpy(p + x, period + (x & 7), 8 * sizeof(std::uint32_t));
        }
        if (x <= x1) {
            std::memcpy(p + x1 - 7, period + ((x1 - 7) & 7), 8 * sizeof(std::uint32_t));
        }
    }

    PixelView view_;
    DeviceBox clip_;
    CoverageMask* coverage_ = nullptr;
};

} // namespace df::raster
