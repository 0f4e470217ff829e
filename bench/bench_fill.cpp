// Benchmarks of the area fills on a 1920x1080 frame: W3 (even-odd polygons), W5r (rectangles),
// W5c (a full-frame clear against memset) of ../shared/bench/workloads.md, and flood fill.
// The workloads are drawn from splitmix64, seed 20240601; per polygon: the vertex count
// range(3, 12), the 200x200 box's corner range(0, W-200) x range(0, H-200), the vertices
// (unit() * 200 from the corner), then the color. Per rectangle: range(0, W-100),
// range(0, H-100), then the color.
#include "raster/fill_patterns.hpp"
#include "raster/flood_fill.hpp"
#include "raster/scanline_fill.hpp"

#include <df/framebuffer.hpp>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

constexpr int width = 1920;
constexpr int height = 1080;

struct SplitMix64 {
    std::uint64_t state = 20240601;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15u);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
        return z ^ (z >> 31);
    }
    int range(int lo, int hi) {
        return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    df::Color color() {
        return {0xFF000000u | static_cast<std::uint32_t>(next() & 0xFFFFFF) | 0x404040u};
    }
};

struct Polygon {
    std::vector<df::Point> points;
    df::Color color;
};

std::vector<Polygon> w3_polygons() {
    SplitMix64 random;
    std::vector<Polygon> polygons(10'000);
    for (Polygon& polygon : polygons) {
        const int n = random.range(3, 12);
        const int x = random.range(0, width - 200);
        const int y = random.range(0, height - 200);
        for (int i = 0; i < n; ++i) {
            const double px = x + random.unit() * 200.0;
            const double py = y + random.unit() * 200.0;
            polygon.points.push_back({px, py});
        }
        polygon.color = random.color();
    }
    return polygons;
}

struct Rect {
    int x;
    int y;
    df::Color color;
};

std::vector<Rect> w5r_rects() {
    SplitMix64 random;
    std::vector<Rect> rects(1'000);
    for (Rect& rect : rects) {
        rect.x = random.range(0, width - 100);
        rect.y = random.range(0, height - 100);
        rect.color = random.color();
    }
    return rects;
}

void draw_polygons(benchmark::State& state, df::raster::FillRule rule, bool patterned) {
    const std::vector<Polygon> polygons = w3_polygons();
    df::Framebuffer fb(width, height);
    df::raster::Canvas canvas(fb.view());
    for (auto _ : state) {
        for (const Polygon& polygon : polygons) {
            const df::raster::Paint paint =
                patterned ? df::raster::Paint::with_pattern(polygon.color, df::colors::black,
                                                            df::raster::bgi_pattern::hatch)
                          : df::raster::Paint::solid(polygon.color);
            df::raster::fill_polygon(canvas, polygon.points, rule, paint);
        }
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    state.counters["ns_per_polygon"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(polygons.size()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The scan conversion alone: every run is handed to a sum instead of the frame, to tell the
// cost of the edge walk from the cost of writing pixels.
void W3_scan_only(benchmark::State& state) {
    const std::vector<Polygon> polygons = w3_polygons();
    df::raster::ScanlineScanner scanner;
    const df::raster::DeviceBox frame{0, 0, width - 1, height - 1};
    long long sum = 0;
    for (auto _ : state) {
        for (const Polygon& polygon : polygons) {
            const std::span<const df::Point> contours[1] = {polygon.points};
            df::raster::scan_polygon(scanner, contours, df::raster::FillRule::EvenOdd, frame,
                                     [&](int y, int x0, int x1) { sum += y + x0 + x1; });
        }
        benchmark::DoNotOptimize(sum);
    }
    state.counters["ns_per_polygon"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * static_cast<double>(polygons.size()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void W3_polygons_even_odd(benchmark::State& state) {
    draw_polygons(state, df::raster::FillRule::EvenOdd, false);
}
void W3_polygons_nonzero(benchmark::State& state) {
    draw_polygons(state, df::raster::FillRule::NonZero, false);
}
void W3_polygons_even_odd_hatch(benchmark::State& state) {
    draw_polygons(state, df::raster::FillRule::EvenOdd, true);
}

template <class Draw>
void draw_rects(benchmark::State& state, Draw draw) {
    const std::vector<Rect> rects = w5r_rects();
    df::Framebuffer fb(width, height);
    df::raster::Canvas canvas(fb.view());
    for (auto _ : state) {
        for (const Rect& rect : rects) {
            draw(canvas, rect);
        }
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    const double count = static_cast<double>(state.iterations()) * 1000.0;
    state.counters["ns_per_rect"] =
        benchmark::Counter(count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["pixels_per_s"] =
        benchmark::Counter(count * 100.0 * 100.0, benchmark::Counter::kIsRate);
}

void W5r_rects_fill_rect(benchmark::State& state) {
    draw_rects(state, [](df::raster::Canvas& canvas, const Rect& rect) {
        df::raster::fill_rect(canvas, {static_cast<double>(rect.x), static_cast<double>(rect.y)},
                              {rect.x + 100.0, rect.y + 100.0},
                              df::raster::Paint::solid(rect.color));
    });
}

void W5r_rects_fill_polygon(benchmark::State& state) {
    draw_rects(state, [](df::raster::Canvas& canvas, const Rect& rect) {
        const double x0 = rect.x;
        const double y0 = rect.y;
        const df::Point corners[4] = {
            {x0, y0}, {x0 + 100, y0}, {x0 + 100, y0 + 100}, {x0, y0 + 100}};
        df::raster::fill_polygon(canvas, corners, df::raster::FillRule::EvenOdd,
                                 df::raster::Paint::solid(rect.color));
    });
}

void W5r_rects_hatch(benchmark::State& state) {
    draw_rects(state, [](df::raster::Canvas& canvas, const Rect& rect) {
        df::raster::fill_rect(canvas, {static_cast<double>(rect.x), static_cast<double>(rect.y)},
                              {rect.x + 100.0, rect.y + 100.0},
                              df::raster::Paint::with_pattern(rect.color, df::colors::black,
                                                              df::raster::bgi_pattern::hatch));
    });
}

// W5r's rectangles on a 256x256 frame, which stays in the L2 cache: the speed of the span
// loop itself, without the memory traffic of a frame larger than the caches.
void W5r_rects_in_cache(benchmark::State& state) {
    constexpr int size = 256;
    SplitMix64 random;
    std::vector<Rect> rects(1'000);
    for (Rect& rect : rects) {
        rect.x = random.range(0, size - 100);
        rect.y = random.range(0, size - 100);
        rect.color = random.color();
    }
    df::Framebuffer fb(size, size);
    df::raster::Canvas canvas(fb.view());
    for (auto _ : state) {
        for (const Rect& rect : rects) {
            df::raster::fill_rect(
                canvas, {static_cast<double>(rect.x), static_cast<double>(rect.y)},
                {rect.x + 100.0, rect.y + 100.0}, df::raster::Paint::solid(rect.color));
        }
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    const double count = static_cast<double>(state.iterations()) * 1000.0;
    state.counters["ns_per_rect"] =
        benchmark::Counter(count, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["pixels_per_s"] =
        benchmark::Counter(count * 100.0 * 100.0, benchmark::Counter::kIsRate);
}

void clear_counters(benchmark::State& state) {
    state.counters["pixels_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations()) * width * height, benchmark::Counter::kIsRate);
}

void W5c_clear_fill_rect(benchmark::State& state) {
    df::Framebuffer fb(width, height);
    df::raster::Canvas canvas(fb.view());
    SplitMix64 random;
    const df::Color color = random.color();
    for (auto _ : state) {
        df::raster::fill_rect(canvas, {0, 0},
                              {static_cast<double>(width), static_cast<double>(height)},
                              df::raster::Paint::solid(color));
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    clear_counters(state);
}

void W5c_clear_memset(benchmark::State& state) {
    df::Framebuffer fb(width, height);
    for (auto _ : state) {
        std::memset(fb.data(), 0, sizeof(std::uint32_t) * width * height);
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    clear_counters(state);
}

void W5c_clear_framebuffer_clear(benchmark::State& state) {
    df::Framebuffer fb(width, height);
    SplitMix64 random;
    const df::Color color = random.color();
    for (auto _ : state) {
        fb.clear(color);
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    clear_counters(state);
}

// Flood fill of the whole frame, alternating two colors so that every run has work to do.
void flood_fill_full_frame(benchmark::State& state) {
    df::Framebuffer fb(width, height);
    df::raster::Canvas canvas(fb.view());
    std::uint32_t colors[2] = {0xFF102030u, 0xFF405060u};
    int which = 0;
    for (auto _ : state) {
        df::raster::flood_fill(canvas, width / 2, height / 2,
                               df::raster::Paint::solid(df::Color{colors[which]}));
        which = 1 - which;
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    clear_counters(state);
}

} // namespace

BENCHMARK(W3_scan_only)->Unit(benchmark::kMillisecond);
BENCHMARK(W3_polygons_even_odd)->Unit(benchmark::kMillisecond);
BENCHMARK(W3_polygons_nonzero)->Unit(benchmark::kMillisecond);
BENCHMARK(W3_polygons_even_odd_hatch)->Unit(benchmark::kMillisecond);
BENCHMARK(W5r_rects_fill_rect)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5r_rects_fill_polygon)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5r_rects_hatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5r_rects_in_cache)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5c_clear_fill_rect)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5c_clear_memset)->Unit(benchmark::kMicrosecond);
BENCHMARK(W5c_clear_framebuffer_clear)->Unit(benchmark::kMicrosecond);
BENCHMARK(flood_fill_full_frame)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
