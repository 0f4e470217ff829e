// Display-file operations: appending, creating and closing, deleting (compaction), renaming.
#include <df/display_file.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <vector>

namespace {

void append_lines(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        df::DisplayFile file;
        file.create_segment(1);
        for (std::size_t i = 0; i < n; ++i) {
            file.line({static_cast<double>(i & 1023), static_cast<double>(i >> 10)});
        }
        benchmark::DoNotOptimize(file.free_index());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
    state.counters["ns_per_append"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["bytes_per_line"] = sizeof(df::Instruction);
}
BENCHMARK(append_lines)->Arg(10'000'000)->Unit(benchmark::kMillisecond);

// The same appends into a display file whose store already has the capacity (a retained scene
// rebuilt in place): no reallocation and no first-touch page faults, which cost about 3 µs per
// 4 KiB page on these virtual machines and dominate the cold figure above.
void append_lines_warm(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    df::DisplayFile file;
    file.create_segment(1); // touch the store's pages once, outside the timing
    for (std::size_t i = 0; i < n; ++i) {
        file.line({0, 0});
    }
    file.close_segment();
    df::SegmentName name = 2;
    for (auto _ : state) {
        state.PauseTiming();
        file.delete_segment(name - 1);
        state.ResumeTiming();
        file.create_segment(name);
        for (std::size_t i = 0; i < n; ++i) {
            file.line({static_cast<double>(i & 1023), static_cast<double>(i >> 10)});
        }
        file.close_segment();
        benchmark::DoNotOptimize(file.free_index());
        ++name;
    }
    state.counters["ns_per_append"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(append_lines_warm)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->Iterations(5);

void create_and_close_segments(benchmark::State& state) {
    const auto n = state.range(0);
    for (auto _ : state) {
        df::DisplayFile file;
        for (std::int64_t i = 1; i <= n; ++i) {
            file.create_segment(i);
            file.line({1, 1});
            file.close_segment();
        }
        benchmark::DoNotOptimize(file.free_index());
    }
    state.counters["ns_per_segment"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(create_and_close_segments)->Arg(100'000)->Unit(benchmark::kMillisecond);

// 10 million instructions in 1,000 segments; delete the first. Compared with one memmove of
// the instructions that follow it (the cost the seed's algorithm implies).
df::DisplayFile ten_million_in_segments() {
    df::DisplayFile file;
    for (int s = 1; s <= 1000; ++s) {
        file.create_segment(s);
        for (int i = 0; i < 10'000; ++i) {
            file.line({static_cast<double>(i), static_cast<double>(s)});
        }
        file.close_segment();
    }
    return file;
}

void delete_first_segment(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        df::DisplayFile file = ten_million_in_segments();
        state.ResumeTiming();
        file.delete_segment(1);
        benchmark::DoNotOptimize(file.free_index());
        state.PauseTiming();
        { df::DisplayFile discard = std::move(file); }
        state.ResumeTiming();
    }
}
BENCHMARK(delete_first_segment)->Unit(benchmark::kMillisecond)->Iterations(5);

void memmove_what_follows(benchmark::State& state) {
    std::vector<df::Instruction> store(10'000'000, df::op::Line{{1, 2}});
    const std::size_t removed = 10'000;
    for (auto _ : state) {
        std::memmove(static_cast<void*>(store.data()), store.data() + removed,
                     (store.size() - removed) * sizeof(df::Instruction));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(memmove_what_follows)->Unit(benchmark::kMillisecond)->Iterations(5);

// N one-line segments deleted oldest first: the worst order for compaction, since every
// delete shifts all the rows after it (what a hostile script of create/delete lines does).
void delete_all_oldest_first(benchmark::State& state) {
    const auto n = state.range(0);
    for (auto _ : state) {
        state.PauseTiming();
        df::DisplayFile file;
        for (std::int64_t i = 1; i <= n; ++i) {
            file.create_segment(i);
            file.line({1, 1});
            file.close_segment();
        }
        state.ResumeTiming();
        for (std::int64_t i = 1; i <= n; ++i) {
            file.delete_segment(i);
        }
        benchmark::DoNotOptimize(file.free_index());
    }
    state.counters["per_delete"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(delete_all_oldest_first)->Arg(10'000)->Arg(40'000)->Unit(benchmark::kMillisecond);

void rename_segment(benchmark::State& state) {
    df::DisplayFile file;
    for (int s = 1; s <= 1000; ++s) {
        file.create_segment(s);
        file.line({1, 1});
        file.close_segment();
    }
    df::SegmentName from = 1;
    df::SegmentName to = 100'001;
    for (auto _ : state) {
        file.rename_segment(from, to);
        std::swap(from, to);
    }
}
BENCHMARK(rename_segment);

} // namespace

BENCHMARK_MAIN();
