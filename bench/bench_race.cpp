// bench_race: the workloads W1…W7 drawn side by side, in one process, by our pipeline
// (df::render of a display file), a plain textbook C++ baseline, Cairo (aliased and
// antialiased) and SDL2's software renderer; a timing table and a pixel-agreement table.
// Not Google Benchmark: a warm-up, then --runs timed runs of each implementation interleaved
// round robin (A B C A B C …) so that the machine's drift hits every column alike.
#include "race/painter.hpp"
#include "workloads/workloads.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

using df::bench::Painter;
using df::bench::PrimitiveKind;
using df::bench::Workload;
using df::bench::WorkloadId;
using df::bench::WorkloadSize;

constexpr std::string_view all_implementations[] = {"ours",  "ours-2t",  "textbook",
                                                    "cairo", "cairo-aa", "sdl2"};
// Not run unless asked for: our one-thread frame laid out whole or always in bands.
constexpr std::string_view layout_implementations[] = {"ours-whole", "ours-bands", "ours-in-order"};

struct Options {
    int runs = 7;
    int frames = 0; // W6/W7 frames per timed run; 0: the default (units_per_run)
    WorkloadSize size = WorkloadSize::Full;
    std::vector<WorkloadId> workloads;
    std::vector<std::string> implementations;
    bool check = false;
};

void print_usage() {
    fmt::print(
        stderr,
        "usage: bench_race [--runs N] [--frames N] [--only W1,W3,…] [--impl ours,cairo,…] "
        "[--quick] [--check]\n"
        "  --runs N   timed runs per implementation after one warm-up run (default 7)\n"
        "  --frames N W6/W7 frames in one timed run (default 10; an animation's steady state\n"
        "             with more: each run starts after the other implementations' runs)\n"
        "  --only     workloads among W1 W1c W2 W3 W4o W4f W5c W5r W6 W7 (default all)\n"
        "  --impl     implementations among ours ours-2t textbook cairo cairo-aa sdl2 (default "
        "all)\n"
        "             and ours-whole (the frame drawn whole), ours-bands (always in bands of\n"
        "             $DF_BAND_ROWS rows), ours-in-order (as ours, each band's commands in\n"
        "             order: no front-to-back fills): one-thread layouts to compare\n"
        "  --quick    the first 1 % of each workload (W6/W7: 100 objects): a smoke test\n"
        "  --check    exit 1 unless ours, ours-2t and textbook draw identical pixels, ours and "
        "cairo\n"
        "             differ in at most 0.5 % of the frame on the fills (W3, W4f, W5r)\n"
        "             and every W7 incremental picture of ours equals a full redraw\n");
}

std::vector<std::string> split_commas(std::string_view text) {
    std::vector<std::string> parts;
    while (!text.empty()) {
        const auto comma = text.find(',');
        const auto part = text.substr(0, comma);
        if (!part.empty()) {
            parts.emplace_back(part);
        }
        if (comma == std::string_view::npos) {
            break;
        }
        text.remove_prefix(comma + 1);
    }
    return parts;
}

std::optional<WorkloadId> workload_named(std::string_view name) {
    for (const WorkloadId id : df::bench::all_workloads) {
        if (df::bench::workload_name(id) == name) {
            return id;
        }
    }
    return std::nullopt;
}

std::optional<Options> parse_options(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--quick") {
            options.size = WorkloadSize::Quick;
        } else if (arg == "--check") {
            options.check = true;
        } else if (arg == "--runs" && has_value) {
            options.runs = std::atoi(argv[++i]);
            if (options.runs < 1) {
                fmt::print(stderr, "bench_race: --runs needs a positive count\n");
                return std::nullopt;
            }
        } else if (arg == "--frames" && has_value) {
            options.frames = std::atoi(argv[++i]);
            if (options.frames < 1) {
                fmt::print(stderr, "bench_race: --frames needs a positive count\n");
                return std::nullopt;
            }
        } else if (arg == "--only" && has_value) {
            for (const std::string& name : split_commas(argv[++i])) {
                const auto id = workload_named(name);
                if (!id) {
                    fmt::print(stderr, "bench_race: no workload '{}'\n", name);
                    return std::nullopt;
                }
                options.workloads.push_back(*id);
            }
        } else if (arg == "--impl" && has_value) {
            for (const std::string& name : split_commas(argv[++i])) {
                if (std::find(std::begin(all_implementations), std::end(all_implementations),
                              name) == std::end(all_implementations) &&
                    std::find(std::begin(layout_implementations), std::end(layout_implementations),
                              name) == std::end(layout_implementations)) {
                    fmt::print(stderr, "bench_race: no implementation '{}'\n", name);
                    return std::nullopt;
                }
                options.implementations.push_back(name);
            }
        } else {
            print_usage();
            return std::nullopt;
        }
    }
    if (options.workloads.empty()) {
        options.workloads.assign(std::begin(df::bench::all_workloads),
                                 std::end(df::bench::all_workloads));
    }
    if (options.implementations.empty()) {
        options.implementations.assign(std::begin(all_implementations),
                                       std::end(all_implementations));
    }
    return options;
}

std::unique_ptr<Painter> make_painter(std::string_view name) {
    if (name == "ours") {
        return df::bench::make_our_painter(1);
    }
    if (name == "ours-2t") {
        return df::bench::make_our_painter(2);
    }
    if (name == "ours-whole") {
        return df::bench::make_our_layout_painter(df::bench::OurLayout::Whole);
    }
    if (name == "ours-bands") {
        return df::bench::make_our_layout_painter(df::bench::OurLayout::Bands);
    }
    if (name == "ours-in-order") {
        return df::bench::make_our_layout_painter(df::bench::OurLayout::InOrder);
    }
    if (name == "textbook") {
        return df::bench::make_textbook_painter();
    }
    if (name == "cairo") {
        return df::bench::make_cairo_painter(df::bench::CairoAntialias::None);
    }
    if (name == "cairo-aa") {
        return df::bench::make_cairo_painter(df::bench::CairoAntialias::Default);
    }
    return df::bench::make_sdl_painter();
}

// How many units (pictures, clears or frames) one timed run holds: a single clear or frame is
// too short to time alone on a noisy machine.
int units_per_run(const Workload& workload, const Options& options) {
    const bool full = options.size == WorkloadSize::Full;
    switch (workload.kind) {
    case PrimitiveKind::Clear:
        return full ? 20 : 2;
    case PrimitiveKind::Star:
        return options.frames > 0 ? options.frames : full ? 10 : 2;
    default:
        return 1;
    }
}

// W5c, W6 and W7 are reported in ms per clear or frame, the others in ns per primitive.
bool per_frame(const Workload& workload) {
    return workload.kind == PrimitiveKind::Clear || workload.kind == PrimitiveKind::Star;
}

struct Stats {
    double median = 0.0;
    double min = 0.0;
    double max = 0.0;
};

Stats stats_of(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    const double median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    return {median, values.front(), values.back()};
}

std::string group_thousands(long long value) {
    // Written backwards into a buffer: g++ 12 -O3 -g warns -Wrestrict (a false positive of
    // libstdc++) for comma insertion or appends into a std::string.
    char text[32];
    char* start = std::end(text);
    unsigned long long magnitude = value < 0 ? 0ULL - static_cast<unsigned long long>(value)
                                             : static_cast<unsigned long long>(value);
    int digits = 0;
    do {
        if (digits > 0 && digits % 3 == 0) {
            *--start = ',';
        }
        *--start = static_cast<char>('0' + magnitude % 10);
        magnitude /= 10;
        ++digits;
    } while (magnitude != 0);
    if (value < 0) {
        *--start = '-';
    }
    return std::string(start, std::end(text));
}

std::string format_value(double value, bool milliseconds) {
    if (milliseconds) {
        if (value < 1.0) {
            return fmt::format("{:.3f}", value);
        }
        return value < 100.0 ? fmt::format("{:.2f}", value) : fmt::format("{:.0f}", value);
    }
    if (value < 100.0) {
        return fmt::format("{:.1f}", value);
    }
    return group_thousands(static_cast<long long>(value + 0.5));
}

struct Column {
    std::string name;
    std::unique_ptr<Painter> painter;
    bool supported = false;
    std::vector<double> values; // ns per primitive or ms per unit, one per run
};

struct Agreement {
    std::string peer;
    std::int64_t differing = 0;
};

struct Note {
    std::string implementation;
    std::string text;
};

struct Row {
    WorkloadId id = WorkloadId::W1;
    bool milliseconds = false;
    std::vector<std::optional<Stats>> stats; // per implementation, none where n/a
    std::string reference;                   // the implementation the others are compared with
    std::vector<Agreement> agreement;
    // W7: each implementation's incremental picture against its own full redraw.
    std::vector<Agreement> incremental;
    std::vector<Note> notes;
};

std::int64_t differing_pixels(const df::bench::PictureView& a, const df::bench::PictureView& b) {
    std::int64_t count = 0;
    for (int r = 0; r < a.height; ++r) {
        const std::uint32_t* pa = a.pixels + r * a.stride;
        const std::uint32_t* pb = b.pixels + r * b.stride;
        for (int x = 0; x < a.width; ++x) {
            count += pa[x] != pb[x];
        }
    }
    return count;
}

Row race(WorkloadId id, const Options& options) {
    const Workload workload = df::bench::make_workload(id, options.size);
    const int units = units_per_run(workload, options);
    const bool milliseconds = per_frame(workload);
    const double per_unit_divisor =
        milliseconds ? 1e6 : static_cast<double>(workload.primitive_count());

    std::vector<Column> columns;
    for (const std::string& name : options.implementations) {
        Column column;
        column.name = name;
        column.painter = make_painter(name);
        column.supported = column.painter->supports(workload.kind);
        if (column.supported) {
            column.painter->prepare(workload);
        }
        columns.push_back(std::move(column));
    }

    using Clock = std::chrono::steady_clock;
    for (int run = -1; run < options.runs; ++run) { // run -1 is the warm-up
        for (Column& column : columns) {
            if (!column.supported) {
                continue;
            }
            const auto start = Clock::now();
            for (int u = 0; u < units; ++u) {
                column.painter->run();
            }
            const auto stop = Clock::now();
            if (run >= 0) {
                const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
                column.values.push_back(ns / units / per_unit_divisor);
            }
        }
    }

    Row row;
    row.id = id;
    row.milliseconds = milliseconds;
    const Column* reference = nullptr;
    for (const Column& column : columns) {
        row.stats.push_back(column.supported ? std::optional(stats_of(column.values))
                                             : std::nullopt);
        if (column.supported && reference == nullptr) {
            reference = &column;
        }
    }
    for (const Column& column : columns) {
        if (column.supported && !column.painter->note().empty()) {
            row.notes.push_back({column.name, column.painter->note()});
        }
    }
    if (reference != nullptr) {
        row.reference = reference->name;
        for (const Column& column : columns) {
            if (&column != reference && column.supported) {
                row.agreement.push_back(
                    {column.name,
                     differing_pixels(reference->painter->picture(), column.painter->picture())});
            }
        }
    }
    // After the comparison above: this leaves every W7 picture a full redraw.
    if (workload.kind == PrimitiveKind::Star &&
        workload.moving_per_frame < workload.objects.size()) {
        for (Column& column : columns) {
            if (!column.supported) {
                continue;
            }
            const df::bench::PictureView now = column.painter->picture();
            std::vector<std::uint32_t> copy(static_cast<std::size_t>(now.height * now.stride));
            std::copy_n(now.pixels, copy.size(), copy.begin());
            column.painter->redraw_scene();
            const df::bench::PictureView before{copy.data(), now.width, now.height, now.stride};
            row.incremental.push_back(
                {column.name, differing_pixels(before, column.painter->picture())});
        }
    }
    return row;
}

void print_timing_table(const Options& options, const std::vector<Row>& rows) {
    fmt::print("\n| workload | unit |");
    for (std::size_t i = 0; i < options.implementations.size(); ++i) {
        fmt::print(" {} median (min–max) |", options.implementations[i]);
        if (i > 0) {
            fmt::print(" {}/{} |", options.implementations[i], options.implementations[0]);
        }
    }
    fmt::print("\n|---|---|");
    for (std::size_t i = 0; i < options.implementations.size(); ++i) {
        fmt::print("{}", i > 0 ? "---:|---:|" : "---:|");
    }
    fmt::print("\n");
    for (const Row& row : rows) {
        fmt::print("| {} | {} |", df::bench::workload_name(row.id),
                   row.milliseconds ? "ms/frame" : "ns/prim");
        const auto& first = row.stats.front();
        for (std::size_t i = 0; i < row.stats.size(); ++i) {
            const auto& s = row.stats[i];
            if (s) {
                fmt::print(" {} ({}–{}) |", format_value(s->median, row.milliseconds),
                           format_value(s->min, row.milliseconds),
                           format_value(s->max, row.milliseconds));
            } else {
                fmt::print(" n/a |");
            }
            if (i > 0) {
                if (s && first && first->median > 0.0) {
                    fmt::print(" {:.2f} |", s->median / first->median);
                } else {
                    fmt::print(" n/a |");
                }
            }
        }
        fmt::print("\n");
    }
}

void print_agreement_table(const std::vector<Row>& rows) {
    constexpr double frame_pixels = double{df::bench::frame_width} * df::bench::frame_height;
    fmt::print("\nPixel agreement: pixels that differ from the first implementation's picture "
               "(of {} in the frame)\n\n",
               group_thousands(static_cast<long long>(frame_pixels)));
    for (const Row& row : rows) {
        if (row.agreement.empty()) {
            continue;
        }
        fmt::print("- {} vs {}:", df::bench::workload_name(row.id), row.reference);
        for (const Agreement& a : row.agreement) {
            fmt::print(" {} {} ({:.3f} %);", a.peer, group_thousands(a.differing),
                       100.0 * static_cast<double>(a.differing) / frame_pixels);
        }
        fmt::print("\n");
    }
    for (const Row& row : rows) {
        if (row.incremental.empty()) {
            continue;
        }
        fmt::print("- {} incremental redraw vs a full redraw of the same poses:",
                   df::bench::workload_name(row.id));
        for (const Agreement& a : row.incremental) {
            fmt::print(" {} {};", a.peer, group_thousands(a.differing));
        }
        fmt::print("\n");
    }
    for (const Row& row : rows) {
        for (const Note& note : row.notes) {
            fmt::print("- {} {}: {}\n", df::bench::workload_name(row.id), note.implementation,
                       note.text);
        }
    }
}

// The targets of issue 6, judged from this run's medians (only where the run has the columns a
// target needs). Absolute targets are set on the reference machine of workloads.md; here they
// are scaled by how much slower this machine runs the same textbook code in this run.
struct Target {
    WorkloadId id;
    std::string what;
    double value = 0.0;
    double goal = 0.0;
    bool at_least = true; // value >= goal, else value <= goal
};

std::optional<double> median_of(const Options& options, const Row& row, std::string_view name) {
    for (std::size_t i = 0; i < options.implementations.size(); ++i) {
        if (options.implementations[i] == name && row.stats[i]) {
            return row.stats[i]->median;
        }
    }
    return std::nullopt;
}

std::vector<Target> targets_of(const Options& options, const std::vector<Row>& rows) {
    std::vector<Target> out;
    const Row* w6 = nullptr;
    for (const Row& row : rows) {
        if (row.id == WorkloadId::W6) {
            w6 = &row;
        }
    }
    for (const Row& row : rows) {
        const auto ours = median_of(options, row, "ours");
        if (!ours || *ours <= 0.0) {
            continue;
        }
        const auto faster = [&](std::string_view peer, double goal) {
            if (const auto t = median_of(options, row, peer)) {
                out.push_back({row.id, fmt::format("{} time / ours", peer), *t / *ours, goal});
            }
        };
        const auto two_threads = [&] {
            if (const auto t = median_of(options, row, "ours-2t"); t && *t > 0.0) {
                out.push_back({row.id, "ours / ours-2t (two threads)", *ours / *t, 1.7});
            }
        };
        // ours scaled to the reference machine: times the reference textbook / this run's.
        const auto scaled = [&](double reference_textbook, double goal, const char* unit) {
            if (const auto t = median_of(options, row, "textbook"); t && *t > 0.0) {
                out.push_back({row.id, fmt::format("ours at the reference scale ({})", unit),
                               *ours * reference_textbook / *t, goal, false});
            }
        };
        switch (row.id) {
        case WorkloadId::W1:
            faster("cairo", 6.0);
            faster("sdl2", 1.0);
            break;
        case WorkloadId::W2:
            scaled(38.0, 30.0, "ns");
            faster("cairo", 20.0);
            faster("sdl2", 4.0);
            break;
        case WorkloadId::W3:
            faster("cairo", 1.5);
            two_threads();
            break;
        case WorkloadId::W4o:
            faster("cairo", 25.0);
            break;
        case WorkloadId::W4f:
            faster("cairo", 3.0);
            break;
        case WorkloadId::W5c:
            if (const auto t = median_of(options, row, "textbook"); t && *t > 0.0) {
                out.push_back(
                    {row.id, "ours / textbook (std::fill of the frame)", *ours / *t, 1.5, false});
            }
            break;
        case WorkloadId::W5r:
            // 1,000 rectangles of 100x100 pixels: ns per rectangle to pixels per ns, on this
            // machine and, as W2's and W6's absolute targets, at the reference scale (this
            // machine's stores run the textbook's W5r 4-8x slower than the reference machine).
            out.push_back({row.id, "Gpix/s on this machine", 10000.0 / *ours, 12.0});
            if (const auto t = median_of(options, row, "textbook"); t && *t > 0.0) {
                out.push_back({row.id, "Gpix/s at the reference scale",
                               10000.0 / (*ours * 3915.0 / *t), 12.0});
            }
            break;
        case WorkloadId::W6:
            scaled(2.65, 1.5, "ms");
            faster("cairo", 15.0);
            faster("sdl2", 2.0);
            two_threads();
            break;
        case WorkloadId::W7:
            if (w6 != nullptr) {
                if (const auto full = median_of(options, *w6, "ours"); full && *full > 0.0) {
                    out.push_back({row.id, "ours W7 / ours W6", *ours / *full, 0.10, false});
                }
            }
            break;
        default:
            break;
        }
    }
    return out;
}

void print_targets(const Options& options, const std::vector<Row>& rows) {
    const std::vector<Target> targets = targets_of(options, rows);
    if (targets.empty() || options.size != WorkloadSize::Full) {
        return;
    }
    fmt::print("\nTargets (issue 6), from this run's medians:\n\n| workload | measure | this run | "
               "target | met |\n|---|---|---:|---:|---|\n");
    for (const Target& t : targets) {
        const bool met = t.at_least ? t.value >= t.goal : t.value <= t.goal;
        fmt::print("| {} | {} | {:.2f} | {} {} | {} |\n", df::bench::workload_name(t.id), t.what,
                   t.value, t.at_least ? ">=" : "<=", t.goal, met ? "yes" : "**no**");
    }
}

// --check: what docs/performance-race.md promises about the pictures.
bool agreement_holds(const std::vector<Row>& rows) {
    constexpr double frame_pixels = double{df::bench::frame_width} * df::bench::frame_height;
    bool holds = true;
    for (const Row& row : rows) {
        if (row.reference != "ours") {
            continue;
        }
        const bool fill =
            row.id == WorkloadId::W3 || row.id == WorkloadId::W4f || row.id == WorkloadId::W5r;
        for (const Agreement& a : row.agreement) {
            const double share = static_cast<double>(a.differing) / frame_pixels;
            if (((a.peer == "textbook" || a.peer == "ours-2t") && a.differing != 0) ||
                (a.peer == "cairo" && fill && share > 0.005)) {
                fmt::print(stderr, "bench_race --check: {} differs from ours in {} pixels on {}\n",
                           a.peer, a.differing, df::bench::workload_name(row.id));
                holds = false;
            }
        }
        for (const Agreement& a : row.incremental) {
            if ((a.peer == "ours" || a.peer == "ours-2t") && a.differing != 0) {
                fmt::print(stderr,
                           "bench_race --check: our incremental {} picture differs from "
                           "a full redraw in {} pixels\n",
                           df::bench::workload_name(row.id), a.differing);
                holds = false;
            }
        }
    }
    return holds;
}

int run_race(const Options& options) {
    fmt::print(
        "bench_race: 1920x1080 ARGB, {} run(s) after a warm-up, interleaved; {} workloads{}; "
        "Cairo {}, SDL {}; g++ {}; {}\n",
        options.runs, options.size == WorkloadSize::Full ? "full" : "quick",
        options.frames > 0 ? fmt::format(", {} W6/W7 frames a run", options.frames) : "",
        df::bench::cairo_version(), df::bench::sdl_version(), __VERSION__,
#ifdef NDEBUG
        "assertions off"
#else
        "assertions ON (not an optimised build?)"
#endif
    );
    std::vector<Row> rows;
    for (const WorkloadId id : options.workloads) {
        rows.push_back(race(id, options));
        const Row& row = rows.back();
        fmt::print("{} done:", df::bench::workload_name(id));
        for (std::size_t i = 0; i < row.stats.size(); ++i) {
            if (row.stats[i]) {
                fmt::print(" {} {}", options.implementations[i],
                           format_value(row.stats[i]->median, row.milliseconds));
            }
        }
        fmt::print(" {}\n", row.milliseconds ? "ms" : "ns");
        std::fflush(stdout);
    }
    print_timing_table(options, rows);
    print_agreement_table(rows);
    print_targets(options, rows);
    return options.check && !agreement_holds(rows) ? 1 : 0;
}

} // namespace

int main(int argc, char** argv) {
    // No display here or on CI: SDL's software renderer needs no video subsystem, and nothing
    // calls SDL_Init(SDL_INIT_VIDEO), but a dummy driver keeps SDL away from X11 regardless.
    setenv("SDL_VIDEODRIVER", "dummy", 0);
    const auto options = parse_options(argc, argv);
    if (!options) {
        return 2;
    }
    try {
        return run_race(*options);
    } catch (const std::exception& error) {
        fmt::print(stderr, "bench_race: {}\n", error.what());
        return 1;
    }
}
