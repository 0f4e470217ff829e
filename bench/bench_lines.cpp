// Line benchmarks W1, W1c and W2 of ../shared/bench/workloads.md on a 1920x1080 Framebuffer,
// through the Canvas entry points. Each line's numbers are drawn from splitmix64 (seed 20240601)
// in the order x0, y0, x1, y1 (W2: x0, y0, then dx, dy until 0 < dx² + dy² <= 400), then its
// colour; end points are whole device coordinates.
#include "raster/line.hpp"

#include <df/framebuffer.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace {

constexpr int frame_width = 1920;
constexpr int frame_height = 1080;
constexpr int line_count = 100000;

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
        return {static_cast<std::uint32_t>(0xFF000000u | (next() & 0xFFFFFFu) | 0x404040u)};
    }
};

double coordinate(int v) {
    return static_cast<double>(v);
}

struct Line {
    df::Point a;
    df::Point b;
    df::Color color;
};

enum class Workload { W1, W1c, W2 };

std::vector<Line> make_lines(Workload workload) {
    SplitMix64 random{20240601};
    std::vector<Line> lines;
    lines.reserve(line_count);
    const int w = frame_width;
    const int h = frame_height;
    for (int i = 0; i < line_count; ++i) {
        Line line{};
        if (workload == Workload::W1) {
            line.a = {coordinate(random.range(0, w - 1)), coordinate(random.range(0, h - 1))};
            line.b = {coordinate(random.range(0, w - 1)), coordinate(random.range(0, h - 1))};
        } else if (workload == Workload::W1c) {
            line.a = {coordinate(random.range(-w, 2 * w - 1)),
                      coordinate(random.range(-h, 2 * h - 1))};
            line.b = {coordinate(random.range(-w, 2 * w - 1)),
                      coordinate(random.range(-h, 2 * h - 1))};
        } else {
            line.a = {coordinate(random.range(20, w - 21)), coordinate(random.range(20, h - 21))};
            int dx = 0;
            int dy = 0;
            do {
                dx = random.range(-20, 20);
                dy = random.range(-20, 20);
            } while ((dx == 0 && dy == 0) || dx * dx + dy * dy > 400);
            line.b = {line.a.x + dx, line.a.y + dy};
        }
        line.color = random.color();
        lines.push_back(line);
    }
    return lines;
}

// Visible pixels of the workload's lines (each pixel of a line counted once).
double visible_pixels(const std::vector<Line>& lines) {
    double pixels = 0;
    for (const Line& line : lines) {
        const auto whole = [](double v) {
            return static_cast<int>(v);
        };
        df::raster::bresenham_line(
            whole(line.a.x), whole(line.a.y), whole(line.b.x), whole(line.b.y), [&](int x, int y) {
                pixels += x >= 0 && y >= 0 && x < frame_width && y < frame_height;
            });
    }
    return pixels;
}

// The baseline of workloads.md's "plain textbook C++" column: the seed's Bresenham with a
// clip test per pixel, written into the same framebuffer.
void textbook_line(df::Framebuffer& fb, int x0, int y0, int x1, int y1, std::uint32_t color) {
    const int dx = std::abs(x1 - x0);
    const int dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1;
    const int sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    std::uint32_t* const pixels = fb.data();
    for (;;) {
        if (x0 >= 0 && y0 >= 0 && x0 < frame_width && y0 < frame_height) {
            pixels[static_cast<std::ptrdiff_t>(frame_height - 1 - y0) * frame_width + x0] = color;
        }
        if (x0 == x1 && y0 == y1) {
            break;
        }
        const int twice = 2 * error;
        if (twice >= dy) {
            error += dy;
            x0 += sx;
        }
        if (twice <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

enum class EntryPoint { DrawLine, StrokeLine, Textbook };

void run(benchmark::State& state, Workload workload, EntryPoint entry,
         const df::raster::Stroke& style) {
    const std::vector<Line> lines = make_lines(workload);
    df::Framebuffer fb(frame_width, frame_height);
    df::raster::Canvas canvas(fb.view());
    for (auto _ : state) {
        int phase = 0;
        for (const Line& line : lines) {
            if (entry == EntryPoint::Textbook) {
                textbook_line(fb, static_cast<int>(line.a.x), static_cast<int>(line.a.y),
                              static_cast<int>(line.b.x), static_cast<int>(line.b.y),
                              line.color.argb);
            } else if (entry == EntryPoint::DrawLine) {
                df::raster::draw_line(canvas, line.a, line.b, line.color, style.algorithm);
            } else {
                df::raster::Stroke stroke = style;
                stroke.color = line.color;
                df::raster::stroke_line(canvas, line.a, line.b, stroke, phase);
            }
        }
        benchmark::DoNotOptimize(fb.data());
        benchmark::ClobberMemory();
    }
    using benchmark::Counter;
    state.counters["ns_per_line"] = Counter(static_cast<double>(line_count) * 1e-9,
                                            Counter::kIsIterationInvariantRate | Counter::kInvert);
    state.counters["ns_per_pixel"] = Counter(visible_pixels(lines) * 1e-9,
                                             Counter::kIsIterationInvariantRate | Counter::kInvert);
}

df::raster::Stroke solid() {
    return {};
}

df::raster::Stroke dda() {
    df::raster::Stroke stroke;
    stroke.algorithm = df::LineAlgorithm::Dda;
    return stroke;
}

df::raster::Stroke dashed_width_3() {
    df::raster::Stroke stroke;
    stroke.mask = df::line_style_mask(df::LineStyle::Dashed, 0);
    stroke.width = 3;
    return stroke;
}

} // namespace

BENCHMARK_CAPTURE(run, W1_textbook, Workload::W1, EntryPoint::Textbook, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1c_textbook, Workload::W1c, EntryPoint::Textbook, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W2_textbook, Workload::W2, EntryPoint::Textbook, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1_stroke_line, Workload::W1, EntryPoint::StrokeLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1_draw_line, Workload::W1, EntryPoint::DrawLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1_draw_line_dda, Workload::W1, EntryPoint::DrawLine, dda())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1c_stroke_line, Workload::W1c, EntryPoint::StrokeLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1c_draw_line, Workload::W1c, EntryPoint::DrawLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W2_stroke_line, Workload::W2, EntryPoint::StrokeLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W2_draw_line, Workload::W2, EntryPoint::DrawLine, solid())
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, W1_dashed_width_3, Workload::W1, EntryPoint::StrokeLine, dashed_width_3())
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
