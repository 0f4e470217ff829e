// The primitive families that have no benchmark of their own (text, markers, curves, flood
// fill), and the whole pipeline on a retained scene (W6-like: 1,000 segments whose image
// transformations change every frame) through df::render and df::Renderer with 1 and 2 threads.
#include "workloads/workloads.hpp"

#include <df/display_file.hpp>
#include <df/interpreter.hpp>
#include <df/renderer.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace {

constexpr int width = 1920;
constexpr int height = 1080;

df::View frame_view() {
    df::View view;
    view.width = width;
    view.height = height;
    return view;
}

void run_render(benchmark::State& state, const df::DisplayFile& file, double primitives) {
    df::Framebuffer frame(width, height);
    const df::View view = frame_view();
    for (auto _ : state) {
        df::render(file, view, frame);
        benchmark::DoNotOptimize(frame.data());
    }
    // An inverted rate is printed as a time: the time per primitive.
    state.counters["per_primitive"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * primitives,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void text_lines(benchmark::State& state) {
    df::bench::SplitMix64 random;
    df::DisplayFile file;
    for (int i = 0; i < 1000; ++i) {
        file.set_color(random.color());
        file.text({static_cast<double>(random.range(0, width - 200)),
                   static_cast<double>(random.range(20, height - 1))},
                  "The quick brown fox 0123");
    }
    run_render(state, file, 1000);
}
BENCHMARK(text_lines)->Unit(benchmark::kMillisecond);

void markers(benchmark::State& state) {
    df::bench::SplitMix64 random;
    df::DisplayFile file;
    const df::MarkerType types[] = {df::MarkerType::Dot, df::MarkerType::Plus, df::MarkerType::Star,
                                    df::MarkerType::Circle, df::MarkerType::Cross};
    for (int i = 0; i < 10000; ++i) {
        file.set_color(random.color());
        file.set_marker(types[i % 5]);
        file.mark({static_cast<double>(random.range(0, width - 1)),
                   static_cast<double>(random.range(0, height - 1))});
    }
    run_render(state, file, 10000);
}
BENCHMARK(markers)->Unit(benchmark::kMillisecond);

void cubic_beziers(benchmark::State& state) {
    df::bench::SplitMix64 random;
    df::DisplayFile file;
    for (int i = 0; i < 1000; ++i) {
        file.set_color(random.color());
        const double x = random.range(0, width - 200);
        const double y = random.range(0, height - 200);
        std::array<df::Point, 4> control;
        for (df::Point& p : control) {
            p = {x + random.range(0, 200), y + random.range(0, 200)};
        }
        file.bezier(control);
    }
    run_render(state, file, 1000);
}
BENCHMARK(cubic_beziers)->Unit(benchmark::kMillisecond);

void flood_fill_frame(benchmark::State& state) {
    df::DisplayFile file;
    file.set_fill(df::FillStyle::Solid, df::colors::blue);
    file.flood_fill({width / 2.0, height / 2.0});
    run_render(state, file, 1);
}
BENCHMARK(flood_fill_frame)->Unit(benchmark::kMillisecond);

// 1,000 jagged 50-point stars, each its own segment, rotated a little more every frame.
df::DisplayFile star_scene(std::vector<df::Point>& origins) {
    df::bench::SplitMix64 random;
    df::DisplayFile file;
    for (int s = 1; s <= 1000; ++s) {
        file.create_segment(s);
        file.set_color(random.color());
        const double radius = random.range(20, 60);
        std::vector<df::Point> star;
        for (int k = 0; k < 50; ++k) {
            const double a = 2 * std::numbers::pi * k / 50;
            const double r = radius * (k % 2 ? 0.6 : 1.0);
            star.push_back({r * std::cos(a), r * std::sin(a)});
        }
        star.push_back(star.front());
        file.polyline(star);
        file.close_segment();
        origins.push_back({static_cast<double>(random.range(0, width - 1)),
                           static_cast<double>(random.range(0, height - 1))});
    }
    return file;
}

void animate(df::DisplayFile& file, const std::vector<df::Point>& origins, int frame, int moving) {
    for (int s = 1; s <= moving; ++s) {
        const df::Point o = origins[static_cast<std::size_t>(s - 1)];
        file.set_transform(
            s, df::Transform2D::rotate(frame * 3.0 + s).then(df::Transform2D::translate(o.x, o.y)));
    }
}

void retained_scene(benchmark::State& state) {
    std::vector<df::Point> origins;
    df::DisplayFile file = star_scene(origins);
    const auto threads = static_cast<unsigned>(state.range(0));
    const int moving = static_cast<int>(state.range(1));
    df::Renderer renderer(
        df::RenderOptions{threads, state.range(2) ? df::Incremental::On : df::Incremental::Off});
    const df::View view = frame_view();
    animate(file, origins, 0, 1000);
    renderer.render_frame(file, view);
    renderer.render_frame(file, view);
    int frame = 1;
    for (auto _ : state) {
        animate(file, origins, frame++, moving);
        benchmark::DoNotOptimize(renderer.render_frame(file, view).data());
    }
    state.counters["per_frame"] =
        benchmark::Counter(static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// Args: threads, segments moving per frame, incremental.
BENCHMARK(retained_scene)
    ->ArgNames({"threads", "moving", "incremental"})
    ->Args({1, 1000, 0})
    ->Args({2, 1000, 0})
    ->Args({1, 10, 1})
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
