// Memory per instruction of every opcode family, measured on real display files: each family's
// call recorded 1,000 times into one segment, then the segment's instruction count and operand
// pool use read back (sizeof(df::Instruction) per instruction, 8 bytes per pool value, 1 per
// text byte). Prints the table of docs/performance.md, then times the appends of each family.
#include <df/display_file.hpp>

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <array>
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

namespace {

struct Family {
    std::string_view name;
    std::string_view call; // what one recorded call is
    // Records call number i (attribute values alternate, since an unchanged attribute is not
    // recorded).
    std::function<void(df::DisplayFile&, int)> record;
};

df::Point point(int i) {
    return {static_cast<double>(i % 640), static_cast<double>(i % 480)};
}

std::vector<df::Point> points(int i, int count) {
    std::vector<df::Point> v;
    for (int k = 0; k < count; ++k) {
        v.push_back(point(i + 7 * k));
    }
    return v;
}

const std::vector<Family>& families() {
    using df::DisplayFile;
    static const std::vector<Family> all = {
        {"set_color", "set_color",
         [](DisplayFile& f, int i) {
             f.set_color({0xFF000000u | static_cast<std::uint32_t>(i)});
         }},
        {"set_line_style", "set_line_style (user pattern)",
         [](DisplayFile& f, int i) {
             f.set_line_style(df::LineStyle::Pattern, static_cast<std::uint16_t>(i + 1));
         }},
        {"set_line_width", "set_line_width",
         [](DisplayFile& f, int i) {
             f.set_line_width(static_cast<std::uint32_t>(1 + i % 2));
         }},
        {"set_fill", "set_fill (pattern)",
         [](DisplayFile& f, int i) {
             f.set_fill(df::FillStyle::Pattern, {0xFF00FF00u}, static_cast<std::uint64_t>(i + 1));
         }},
        {"set_line_algorithm", "set_line_algorithm",
         [](DisplayFile& f, int i) {
             f.set_line_algorithm(i % 2 ? df::LineAlgorithm::Dda : df::LineAlgorithm::Bresenham);
         }},
        {"set_text_size", "set_text_size",
         [](DisplayFile& f, int i) {
             f.set_text_size(static_cast<std::uint32_t>(1 + i % 2));
         }},
        {"set_text_direction", "set_text_direction",
         [](DisplayFile& f, int i) {
             f.set_text_direction(i % 2 ? df::TextDirection::Vertical
                                        : df::TextDirection::Horizontal);
         }},
        {"set_marker", "set_marker",
         [](DisplayFile& f, int i) {
             f.set_marker(i % 2 ? df::MarkerType::Cross : df::MarkerType::Star);
         }},
        {"set_pick_id", "set_pick_id",
         [](DisplayFile& f, int i) {
             f.set_pick_id(i + 1);
         }},
        {"move", "move",
         [](DisplayFile& f, int i) {
             f.move(point(i));
         }},
        {"line", "line",
         [](DisplayFile& f, int i) {
             f.line(point(i));
         }},
        {"point", "point",
         [](DisplayFile& f, int i) {
             f.point(point(i));
         }},
        {"polyline", "polyline of 50 points",
         [](DisplayFile& f, int i) {
             f.polyline(points(i, 50));
         }},
        {"polygon", "polygon of 8 points",
         [](DisplayFile& f, int i) {
             f.polygon(points(i, 8));
         }},
        {"rect", "rect",
         [](DisplayFile& f, int i) {
             f.rect(point(i), point(i + 3));
         }},
        {"bar", "bar",
         [](DisplayFile& f, int i) {
             f.bar(point(i), point(i + 3));
         }},
        {"circle", "circle",
         [](DisplayFile& f, int i) {
             f.circle(point(i), 10);
         }},
        {"fill_circle", "fill_circle",
         [](DisplayFile& f, int i) {
             f.fill_circle(point(i), 10);
         }},
        {"ellipse", "ellipse",
         [](DisplayFile& f, int i) {
             f.ellipse(point(i), 10, 5);
         }},
        {"fill_ellipse", "fill_ellipse",
         [](DisplayFile& f, int i) {
             f.fill_ellipse(point(i), 10, 5);
         }},
        {"arc", "arc",
         [](DisplayFile& f, int i) {
             f.arc(point(i), 10, 0, 90);
         }},
        {"elliptical_arc", "elliptical_arc",
         [](DisplayFile& f, int i) {
             f.elliptical_arc(point(i), 10, 5, 0, 90);
         }},
        {"pie_slice", "pie_slice",
         [](DisplayFile& f, int i) {
             f.pie_slice(point(i), 10, 0, 90);
         }},
        {"sector", "sector",
         [](DisplayFile& f, int i) {
             f.sector(point(i), 10, 5, 0, 90);
         }},
        {"bezier", "bezier of 4 control points",
         [](DisplayFile& f, int i) {
             f.bezier(points(i, 4));
         }},
        {"bspline", "bspline, order 3, 6 control points",
         [](DisplayFile& f, int i) {
             f.bspline(3, points(i, 6));
         }},
        {"hermite", "hermite",
         [](DisplayFile& f, int i) {
             f.hermite(point(i), point(i + 1), {1, 0}, {0, 1});
         }},
        {"text", "text of 12 characters",
         [](DisplayFile& f, int i) {
             f.text(point(i), "hello, world");
         }},
        {"mark", "mark",
         [](DisplayFile& f, int i) {
             f.mark(point(i));
         }},
        {"flood_fill", "flood_fill",
         [](DisplayFile& f, int i) {
             f.flood_fill(point(i));
         }},
        {"boundary_fill", "boundary_fill",
         [](DisplayFile& f, int i) {
             f.boundary_fill(point(i), {0xFFFFFFFFu});
         }},
    };
    return all;
}

constexpr int calls = 1000;

struct Usage {
    double instructions = 0; // per call
    double store_bytes = 0;  // per call: sizeof(Instruction) per instruction
    double pool_bytes = 0;   // per call: 8 per value, 1 per text byte
};

Usage usage_of(const Family& family) {
    df::DisplayFile file;
    file.create_segment(1);
    for (int i = 0; i < calls; ++i) {
        family.record(file, i);
    }
    file.close_segment();
    const df::Segment row = *file.segment(1);
    Usage u;
    u.instructions = static_cast<double>(row.size) / calls;
    u.store_bytes = u.instructions * sizeof(df::Instruction);
    u.pool_bytes = static_cast<double>(row.values_size * sizeof(double) + row.text_size) / calls;
    return u;
}

void print_table() {
    fmt::print("sizeof(df::Instruction) = {} bytes; pool: {} bytes per coordinate value, 1 per "
               "text byte\n\n",
               sizeof(df::Instruction), sizeof(double));
    fmt::print("| call | instructions | store bytes | pool bytes | total bytes |\n");
    fmt::print("|---|---:|---:|---:|---:|\n");
    for (const Family& family : families()) {
        const Usage u = usage_of(family);
        fmt::print("| {} | {:.0f} | {:.0f} | {:.0f} | {:.0f} |\n", family.call, u.instructions,
                   u.store_bytes, u.pool_bytes, u.store_bytes + u.pool_bytes);
    }
    fmt::print("\n");
}

// The time to record `calls` calls of one family into a fresh segment.
void record_family(benchmark::State& state) {
    const Family& family = families()[static_cast<std::size_t>(state.range(0))];
    state.SetLabel(std::string(family.name));
    for (auto _ : state) {
        df::DisplayFile file;
        file.create_segment(1);
        for (int i = 0; i < calls; ++i) {
            family.record(file, i);
        }
        benchmark::DoNotOptimize(file.free_index());
    }
    const Usage u = usage_of(family);
    state.counters["bytes_per_call"] = u.store_bytes + u.pool_bytes;
    state.counters["ns_per_call"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * calls,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(record_family)->DenseRange(0, 30)->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char** argv) {
    print_table();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
