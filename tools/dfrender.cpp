// dfrender: renders a .dfs scene to PNG files (the final state, one time, or every frame),
// prints its segment table or a segment's listing, validates it, or saves it again.
#include <df/interpreter.hpp>
#include <df/png.hpp>
#include <df/print.hpp>
#include <df/renderer.hpp>
#include <df/script.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <unistd.h>

namespace {

constexpr int exit_ok = 0;
constexpr int exit_script_error = 1;
constexpr int exit_usage = 2;

struct Options {
    std::string scene;
    std::string output;
    std::optional<double> time;
    std::string size;
    bool table = false;
    std::optional<long long> list;
    bool check = false;
    std::string save;
    bool quiet = false;
    unsigned threads = 0; // 0: the cores available
    df::ScriptLimits limits;
};

struct UsageError {
    std::string message;
};

// An output name with one printf-style integer conversion (%d, %4d, %04d) and %% for a '%'.
class FramePattern {
public:
    explicit FramePattern(const std::string& pattern) {
        std::size_t i = 0;
        while (i < pattern.size()) {
            const char c = pattern[i];
            if (c != '%') {
                (conversions_ == 0 ? prefix_ : suffix_) += c;
                ++i;
                continue;
            }
            if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
                (conversions_ == 0 ? prefix_ : suffix_) += '%';
                i += 2;
                continue;
            }
            std::size_t j = i + 1;
            zero_ = j < pattern.size() && pattern[j] == '0';
            if (zero_) {
                ++j;
            }
            int width = 0;
            while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100) {
                width = width * 10 + (pattern[j] - '0');
                ++j;
            }
            if (j >= pattern.size() || pattern[j] != 'd') {
                throw UsageError{fmt::format("-o {}: a '%' must be %d, %0Nd or %%", pattern)};
            }
            width_ = width;
            ++conversions_;
            i = j + 1;
        }
        if (conversions_ > 1) {
            throw UsageError{fmt::format("-o {}: only one %d may be given", pattern)};
        }
    }

    bool has_number() const { return conversions_ == 1; }

    std::string name(std::size_t index) const {
        if (!has_number()) {
            return prefix_;
        }
        const std::string number =
            zero_ ? fmt::format("{:0{}}", index, width_) : fmt::format("{:{}}", index, width_);
        return prefix_ + number + suffix_;
    }

private:
    std::string prefix_;
    std::string suffix_;
    int conversions_ = 0;
    bool zero_ = false;
    int width_ = 0;
};

std::pair<int, int> parse_size(const std::string& text) {
    const std::size_t x = text.find('x');
    const auto number = [&](std::string_view s) {
        int value = 0;
        if (s.empty() || s.size() > 5) {
            throw UsageError{fmt::format("--size {}: expected WxH such as 640x480", text)};
        }
        for (char c : s) {
            if (c < '0' || c > '9') {
                throw UsageError{fmt::format("--size {}: expected WxH such as 640x480", text)};
            }
            value = value * 10 + (c - '0');
        }
        if (value < 1 || value > df::max_frame_dimension) {
            throw UsageError{fmt::format("--size {}: width and height must be between 1 and {}",
                                         text, df::max_frame_dimension)};
        }
        return value;
    };
    if (x == std::string::npos) {
        throw UsageError{fmt::format("--size {}: expected WxH such as 640x480", text)};
    }
    const std::string_view all(text);
    return {number(all.substr(0, x)), number(all.substr(x + 1))};
}

void make_parent_folder(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) {
        std::filesystem::create_directories(parent);
    }
}

void write_to(const std::string& path, const df::Framebuffer& picture) {
    make_parent_folder(path);
    df::write_png(path, picture);
}

class Progress {
public:
    Progress(bool quiet, std::size_t total)
        : shown_(!quiet && total > 1 && ::isatty(STDERR_FILENO) == 1), total_(total) {}
    void update(std::size_t done) const {
        if (shown_) {
            fmt::print(stderr, "\rframe {}/{}", done, total_);
            std::fflush(stderr);
        }
    }
    void finish() const {
        if (shown_) {
            fmt::print(stderr, "\n");
        }
    }

private:
    bool shown_;
    std::size_t total_;
};

int run(const Options& options) {
    std::optional<std::pair<int, int>> size;
    if (!options.size.empty()) {
        size = parse_size(options.size);
    }
    std::optional<FramePattern> pattern;
    if (!options.output.empty()) {
        pattern.emplace(options.output);
    }
    if (!options.check && options.output.empty() && !options.table && !options.list &&
        options.save.empty()) {
        throw UsageError{"nothing to do: give -o OUT.png, --table, --list N, --save OUT.dfs or "
                         "--check"};
    }
    if (options.time && !std::isfinite(*options.time)) {
        throw UsageError{"--time must be a finite number of seconds"};
    }

    df::Scene scene;
    try {
        scene = df::load_scene_file(options.scene, options.limits);
    } catch (const df::ScriptError& error) {
        fmt::print(stderr, "{}\n", error.what());
        return exit_script_error;
    }
    if (options.check) {
        return exit_ok;
    }
    if (size) {
        scene.view.width = size->first;
        scene.view.height = size->second;
    }
    const auto with_size = [&](df::View view) {
        if (size) {
            view.width = size->first;
            view.height = size->second;
        }
        return view;
    };
    // The display file the table, the listing and a single picture show.
    const df::DisplayFile shown =
        options.time ? scene.state_at(*options.time) : scene.final_state();
    if (options.table) {
        fmt::print("{}", df::format_segment_table(shown));
    }
    if (options.list) {
        if (!shown.contains(*options.list)) {
            fmt::print(stderr, "dfrender: --list {}: Segment does not exist\n", *options.list);
            return exit_script_error;
        }
        fmt::print("{}", df::format_listing(shown, *options.list));
    }
    if (!options.save.empty()) {
        df::write_file_atomically(options.save, df::save_scene(scene));
    }
    if (!pattern) {
        return exit_ok;
    }
    // The Renderer draws in bands on its threads, and a frame of an animation redraws only
    // where segments changed since the frame before (the same pixels as df::render).
    df::Renderer renderer(df::RenderOptions{options.threads, df::Incremental::On});
    if (!pattern->has_number() || options.time || !scene.animated()) {
        const std::size_t index =
            options.time
                ? static_cast<std::size_t>(std::max(0.0, std::floor(*options.time * scene.fps)))
                : 0;
        df::Framebuffer picture;
        renderer.render(shown, scene.view, picture);
        write_to(pattern->name(index), picture);
        return exit_ok;
    }
    const Progress progress(options.quiet, scene.frame_count());
    scene.for_each_frame([&](const df::FrameView& frame) {
        write_to(pattern->name(frame.index),
                 renderer.render_frame(frame.file, with_size(frame.view)));
        progress.update(frame.index + 1);
    });
    progress.finish();
    return exit_ok;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    CLI::App app{"dfrender: render a .dfs display-file scene to PNG"};
    app.add_option("scene", options.scene, "the scene script (.dfs), or - for standard input")
        ->required();
    app.add_option("-o,--output", options.output,
                   "the PNG to write; with frames or keyframes a pattern such as "
                   "out/frame-%04d.png writes every frame")
        ->type_name("OUT.png");
    app.add_option("--time", options.time,
                   "render (and show in --table/--list) the state at this time in seconds")
        ->type_name("T");
    app.add_option("--size", options.size, "override the frame size, e.g. 640x480")
        ->type_name("WxH");
    app.add_flag("--table", options.table, "print the segment table");
    app.add_option("--list", options.list, "print the instructions of segment N")->type_name("N");
    app.add_flag("--check", options.check, "only check the script; exit 1 on an error");
    app.add_option("--save", options.save,
                   "write the display file as it stands at the end of the script as a .dfs")
        ->type_name("OUT.dfs");
    app.add_flag("-q,--quiet", options.quiet, "no progress line while writing frames");
    app.add_option("--threads", options.threads,
                   "threads that draw each picture (default 0: the cores available)")
        ->type_name("N")
        ->check(CLI::Range(0u, 256u));
    // The resource limits (docs/reliability.md), for scenes bigger than the defaults allow.
    df::ScriptLimits& limits = options.limits;
    app.add_option("--max-script-bytes", limits.max_bytes, "largest script read (default 16 MiB)")
        ->type_name("N");
    app.add_option("--max-frames", limits.max_frames, "most frames a scene may have (100000)")
        ->type_name("N");
    app.add_option("--max-keyframes", limits.max_keyframes, "most keyframes (65536)")
        ->type_name("N");
    app.add_option("--max-instructions", limits.display_file.max_instructions,
                   "most instructions in the display file (2^28)")
        ->type_name("N");
    app.add_option("--max-segments", limits.display_file.max_segments,
                   "most segments in the display file (65536)")
        ->type_name("N");
    app.add_option("--max-points", limits.display_file.max_points_per_primitive,
                   "most vertices of one primitive (2^24)")
        ->type_name("N");
    app.footer("Exit status: 0 success, 1 script error, 2 usage error.\n\n"
               "Examples:\n"
               "  dfrender house.dfs -o house.png\n"
               "  dfrender ball.dfs -o frames/frame-%04d.png\n"
               "  dfrender ball.dfs --time 0.5 -o ball-half.png --size 320x240\n"
               "  dfrender scene.dfs --table --list 1\n"
               "  dfrender scene.dfs --check\n"
               "  cat scene.dfs | dfrender - --save copy.dfs");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int status = app.exit(error);
        return status == 0 ? exit_ok : exit_usage;
    }
    try {
        return run(options);
    } catch (const UsageError& error) {
        fmt::print(stderr, "dfrender: {}\n", error.message);
        return exit_usage;
    } catch (const std::exception& error) {
        fmt::print(stderr, "dfrender: {}\n", error.what());
        return exit_script_error;
    }
}
