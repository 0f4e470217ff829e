// Where painting opaque fills front to back starts to pay (BandedDraw::front_to_back_from):
// N boxes or discs of one size placed at random on a 1920x1080 frame, one thread, bands of 96
// rows, drawn with the rule off (every band in order) and forced on (front to back whenever a
// band ends in fills). Arguments: side in pixels, count, and 0 (in order) or 1 (front to back).
// The counter "covered" is how many times over the fills cover the frame.
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

namespace {

constexpr int width = 1920;
constexpr int height = 1080;

enum class Shape { Box, Disc };

df::DisplayFile pile(Shape shape, int side, int count) {
    std::mt19937_64 rng(42);
    df::DisplayFile file;
    file.create_segment(1);
    for (int i = 0; i < count; ++i) {
        const auto x = static_cast<double>(rng() % static_cast<unsigned>(width - side));
        const auto y = static_cast<double>(rng() % static_cast<unsigned>(height - side));
        file.set_fill(df::FillStyle::Solid,
                      df::Color{0xFF000000u | static_cast<std::uint32_t>(rng() & 0xFFFFFF)});
        if (shape == Shape::Box) {
            file.bar({x, y}, {x + side, y + side});
        } else {
            file.fill_circle({x + side / 2.0, y + side / 2.0}, side / 2.0);
        }
    }
    file.close_segment();
    return file;
}

void draw_pile(benchmark::State& state, Shape shape) {
    const int side = static_cast<int>(state.range(0));
    const int count = static_cast<int>(state.range(1));
    const df::DisplayFile file = pile(shape, side, count);
    df::View view;
    view.width = width;
    view.height = height;
    df::Framebuffer frame(width, height);
    const auto space = df::pipeline::device_space(view);
    const auto order = df::pipeline::drawing_order(file);
    df::pipeline::BandedDraw how;
    how.front_to_back_from = state.range(2) != 0 ? 0.0 : std::numeric_limits<double>::infinity();
    for (auto _ : state) {
        df::pipeline::draw_segments_banded(file, view.background, *space, order, frame.view(),
                                           space->clip_pixels, how);
        benchmark::DoNotOptimize(frame.data());
    }
    const double area =
        shape == Shape::Box ? 1.0 * side * side : std::numbers::pi * side * side / 4.0;
    state.counters["covered"] = count * area / (width * height);
}

void boxes(benchmark::State& state) {
    draw_pile(state, Shape::Box);
}
void discs(benchmark::State& state) {
    draw_pile(state, Shape::Disc);
}

void pile_arguments(benchmark::internal::Benchmark* b, std::initializer_list<int> sides,
                    std::initializer_list<int> counts) {
    for (const int side : sides) {
        for (const int count : counts) {
            for (const int front_to_back : {0, 1}) {
                b->Args({side, count, front_to_back});
            }
        }
    }
}

} // namespace

BENCHMARK(boxes)
    ->Apply([](benchmark::internal::Benchmark* b) {
        pile_arguments(b, {30, 100, 200}, {250, 1000, 4000});
    })
    ->Unit(benchmark::kMillisecond);
BENCHMARK(discs)
    ->Apply([](benchmark::internal::Benchmark* b) {
        pile_arguments(b, {60, 100}, {1000, 4000, 8000});
    })
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
