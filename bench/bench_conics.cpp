// Benchmarks of the conic rasterizers on a 1920x1080 framebuffer: W4o (10,000 circle outlines)
// and W4f (the same circles filled) of shared/bench/workloads.md, and the same with ellipses,
// outlined fills and pie slices for comparison. Counter ns_per_circle: time per primitive.
#include "raster/conic.hpp"

#include <df/framebuffer.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

constexpr int frame_width = 1920;
constexpr int frame_height = 1080;
constexpr int circle_count = 10'000;

struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int range(int lo, int hi) {
        return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    df::Color color() {
        return {0xFF000000u | (static_cast<std::uint32_t>(next()) & 0xFFFFFFu) | 0x404040u};
    }
};

struct Circle {
    int cx;
    int cy;
    int radius;
    df::Color color;
};

// W4: per circle, in this order: cx = range(0, W-1), cy = range(0, H-1), r = range(5, 100),
// then its color.
std::vector<Circle> w4_circles() {
    SplitMix64 random{20240601};
    std::vector<Circle> circles;
    circles.reserve(circle_count);
    for (int i = 0; i < circle_count; ++i) {
        const int cx = random.range(0, frame_width - 1);
        const int cy = random.range(0, frame_height - 1);
        const int radius = random.range(5, 100);
        circles.push_back({cx, cy, radius, random.color()});
    }
    return circles;
}

void per_circle(benchmark::State& state) {
    state.counters["ns_per_circle"] =
        benchmark::Counter(circle_count * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                    benchmark::Counter::kInvert);
}

template <class Draw>
void run(benchmark::State& state, Draw&& draw) {
    df::Framebuffer framebuffer(frame_width, frame_height);
    df::raster::Canvas canvas(framebuffer.view());
    const std::vector<Circle> circles = w4_circles();
    for (auto _ : state) {
        for (const Circle& c : circles) {
            draw(canvas, c);
        }
        benchmark::DoNotOptimize(framebuffer.data());
        benchmark::ClobberMemory();
    }
    per_circle(state);
}

void W4o_circle_outlines(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::stroke_circle(canvas, c.cx, c.cy, c.radius, c.color);
    });
}

void W4f_filled_circles(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::fill_circle(canvas, c.cx, c.cy, c.radius, df::raster::Paint::solid(c.color));
    });
}

void W4f_filled_circles_with_outline(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::fill_circle(canvas, c.cx, c.cy, c.radius, df::raster::Paint::solid(c.color),
                                df::colors::white);
    });
}

void W4o_thick_outlines_width_3(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::stroke_circle(canvas, c.cx, c.cy, c.radius, c.color, 3);
    });
}

void W4o_ellipse_outlines(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::stroke_ellipse(canvas, c.cx, c.cy, c.radius, 105 - c.radius, c.color);
    });
}

void W4f_filled_ellipses(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::fill_ellipse(canvas, c.cx, c.cy, c.radius, 105 - c.radius,
                                 df::raster::Paint::solid(c.color));
    });
}

void W4_arcs_30_to_300(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::stroke_arc(canvas, c.cx, c.cy, c.radius, 30.0, 300.0, c.color);
    });
}

void W4_pie_slices_30_to_300(benchmark::State& state) {
    run(state, [](df::raster::Canvas& canvas, const Circle& c) {
        df::raster::fill_pie_slice(canvas, c.cx, c.cy, c.radius, 30.0, 300.0,
                                   df::raster::Paint::solid(c.color), df::colors::white);
    });
}

// References for the ratio (the machine is noisy): the seed's loop as a textbook writes it, one
// checked putpixel per point, and its filled version with a span per pair of points.
void textbook_putpixel(df::Framebuffer& fb, int x, int y, df::Color color) {
    if (x >= 0 && y >= 0 && x < fb.width() && y < fb.height()) {
        fb.data()[static_cast<std::ptrdiff_t>(fb.height() - 1 - y) * fb.width() + x] = color.argb;
    }
}

void textbook_span(df::Framebuffer& fb, int y, int x0, int x1, df::Color color) {
    if (y < 0 || y >= fb.height()) {
        return;
    }
    x0 = std::max(x0, 0);
    x1 = std::min(x1, fb.width() - 1);
    std::uint32_t* row = fb.data() + static_cast<std::ptrdiff_t>(fb.height() - 1 - y) * fb.width();
    for (int x = x0; x <= x1; ++x) {
        row[x] = color.argb;
    }
}

template <class Points>
void textbook_circle(int r, Points&& points) {
    int x = 0;
    int y = r;
    int p = 1 - r;
    points(x, y);
    while (x < y) {
        ++x;
        if (p < 0) {
            p += 2 * x + 1;
        } else {
            --y;
            p += 2 * (x - y) + 1;
        }
        points(x, y);
    }
}

void textbook_run(benchmark::State& state, bool filled) {
    df::Framebuffer framebuffer(frame_width, frame_height);
    const std::vector<Circle> circles = w4_circles();
    for (auto _ : state) {
        for (const Circle& c : circles) {
            textbook_circle(c.radius, [&](int x, int y) {
                if (filled) {
                    textbook_span(framebuffer, c.cy + y, c.cx - x, c.cx + x, c.color);
                    textbook_span(framebuffer, c.cy - y, c.cx - x, c.cx + x, c.color);
                    textbook_span(framebuffer, c.cy + x, c.cx - y, c.cx + y, c.color);
                    textbook_span(framebuffer, c.cy - x, c.cx - y, c.cx + y, c.color);
                    return;
                }
                textbook_putpixel(framebuffer, c.cx + x, c.cy + y, c.color);
                textbook_putpixel(framebuffer, c.cx - x, c.cy + y, c.color);
                textbook_putpixel(framebuffer, c.cx + x, c.cy - y, c.color);
                textbook_putpixel(framebuffer, c.cx - x, c.cy - y, c.color);
                textbook_putpixel(framebuffer, c.cx + y, c.cy + x, c.color);
                textbook_putpixel(framebuffer, c.cx - y, c.cy + x, c.color);
                textbook_putpixel(framebuffer, c.cx + y, c.cy - x, c.color);
                textbook_putpixel(framebuffer, c.cx - y, c.cy - x, c.color);
            });
        }
        benchmark::DoNotOptimize(framebuffer.data());
        benchmark::ClobberMemory();
    }
    per_circle(state);
}

void W4o_reference_textbook(benchmark::State& state) {
    textbook_run(state, false);
}

void W4f_reference_textbook(benchmark::State& state) {
    textbook_run(state, true);
}

} // namespace

BENCHMARK(W4o_reference_textbook)->Unit(benchmark::kMillisecond);
BENCHMARK(W4f_reference_textbook)->Unit(benchmark::kMillisecond);
BENCHMARK(W4o_circle_outlines)->Unit(benchmark::kMillisecond);
BENCHMARK(W4f_filled_circles)->Unit(benchmark::kMillisecond);
BENCHMARK(W4f_filled_circles_with_outline)->Unit(benchmark::kMillisecond);
BENCHMARK(W4o_thick_outlines_width_3)->Unit(benchmark::kMillisecond);
BENCHMARK(W4o_ellipse_outlines)->Unit(benchmark::kMillisecond);
BENCHMARK(W4f_filled_ellipses)->Unit(benchmark::kMillisecond);
BENCHMARK(W4_arcs_30_to_300)->Unit(benchmark::kMillisecond);
BENCHMARK(W4_pie_slices_30_to_300)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
