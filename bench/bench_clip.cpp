// Benchmark of Sutherland-Hodgman polygon clipping on W3-like polygons
// (/work/shared/bench/workloads.md): 10,000 polygons of 3..12 vertices, each vertex uniform in
// a 200x200 box placed uniformly in a 1920x1080 frame, splitmix64 seed 20240601.
#include "clip/sutherland_hodgman.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

namespace {

constexpr int frame_width = 1920;
constexpr int frame_height = 1080;

struct SplitMix64 {
    std::uint64_t state = 20240601;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    std::int64_t range(std::int64_t lo, std::int64_t hi) {
        return lo + static_cast<std::int64_t>(next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    double unit() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
};

struct Polygons {
    std::vector<df::Point> points;
    std::vector<std::size_t> starts; // polygon i is points[starts[i], starts[i + 1])
};

// Per polygon: the vertex count, the box's corner, the color (drawn so that the sequence is
// that of a W3 renderer, unused here), then the vertices.
Polygons w3_polygons() {
    SplitMix64 random;
    Polygons polygons;
    for (int i = 0; i < 10000; ++i) {
        const auto count = random.range(3, 12);
        const double x0 = static_cast<double>(random.range(0, frame_width - 200));
        const double y0 = static_cast<double>(random.range(0, frame_height - 200));
        static_cast<void>(random.next()); // color
        polygons.starts.push_back(polygons.points.size());
        for (std::int64_t k = 0; k < count; ++k) {
            polygons.points.push_back({x0 + 200.0 * random.unit(), y0 + 200.0 * random.unit()});
        }
    }
    polygons.starts.push_back(polygons.points.size());
    return polygons;
}

void clip_all(benchmark::State& state, const df::clip::ClipRect& window) {
    const Polygons polygons = w3_polygons();
    df::clip::ClippedPolygon out;
    df::clip::ClippedPolygon scratch;
    std::size_t output_points = 0;
    for (auto _ : state) {
        output_points = 0;
        for (std::size_t i = 0; i + 1 < polygons.starts.size(); ++i) {
            const std::span<const df::Point> polygon(polygons.points.data() + polygons.starts[i],
                                                     polygons.starts[i + 1] - polygons.starts[i]);
            df::clip::clip_polygon(polygon, window, out, scratch);
            output_points += out.size();
            benchmark::DoNotOptimize(out.points.data());
        }
    }
    state.counters["output_points"] = static_cast<double>(output_points);
    state.SetItemsProcessed(state.iterations() * 10000);
}

// The whole frame: every polygon lies inside (one copying pass).
void BM_SutherlandHodgman_W3_FrameWindow(benchmark::State& state) {
    clip_all(state, {0, 0, frame_width, frame_height});
}
BENCHMARK(BM_SutherlandHodgman_W3_FrameWindow)->Unit(benchmark::kMicrosecond);

// The centre quarter of the frame: many polygons are cut, many rejected.
void BM_SutherlandHodgman_W3_CentreWindow(benchmark::State& state) {
    clip_all(state, {480, 270, 1440, 810});
}
BENCHMARK(BM_SutherlandHodgman_W3_CentreWindow)->Unit(benchmark::kMicrosecond);

// A 100x100 window: most polygons are rejected by their bounding box.
void BM_SutherlandHodgman_W3_SmallWindow(benchmark::State& state) {
    clip_all(state, {910, 490, 1010, 590});
}
BENCHMARK(BM_SutherlandHodgman_W3_SmallWindow)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
