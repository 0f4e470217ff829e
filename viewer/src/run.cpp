// run(): headless frame writing, the shared command-line flags, and the choice of mode.
#include <df/viewer/run.hpp>

#include "command_line.hpp"

#include <df/error.hpp>
#include <df/png.hpp>

#include <fmt/core.h>

#include <filesystem>
#include <stdexcept>

namespace df::viewer {

std::string frame_file_name(std::int64_t frame) {
    return fmt::format("frame_{:04}.png", frame);
}

std::vector<std::string> write_frames(Controller& controller, std::int64_t frames,
                                      const std::string& directory) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) {
        throw PngError(fmt::format("cannot create {}: {}", directory, error.message()));
    }
    std::vector<std::string> paths;
    for (std::int64_t k = 0; k < frames; ++k) {
        controller.seek(k);
        const Framebuffer& shown = controller.draw();
        const std::string path = (fs::path(directory) / frame_file_name(k)).string();
        write_png(path, shown);
        paths.push_back(path);
    }
    return paths;
}

int run(Animation animation, const RunOptions& options) {
    const std::string& name = options.program_name;
    try {
        Controller controller(std::move(animation),
                              RenderOptions{options.threads, Incremental::On});
        controller.set_screenshot_directory(options.screenshot_directory);
        if (options.mode == Mode::Window) {
            return run_window(controller, options);
        }
        std::int64_t frames = 1;
        if (options.frames) {
            frames = *options.frames;
        } else if (controller.loop_frames() && controller.animation().update) {
            frames = *controller.loop_frames();
        }
        write_frames(controller, frames, options.output_directory);
        fmt::print("{}: wrote {} frame{} to {}/\n", name, frames, frames == 1 ? "" : "s",
                   options.output_directory);
        return 0;
    } catch (const df::Error& error) {
        fmt::print(stderr, "{}: error: {} ({})\n", name, error.what(),
                   error_code_name(error.code()));
    } catch (const std::exception& error) {
        fmt::print(stderr, "{}: error: {}\n", name, error.what());
    }
    return 1;
}

RunOptions RunFlags::to_options(const std::string& name) const {
    RunOptions options;
    options.mode = headless ? Mode::Headless : Mode::Window;
    if (frames > 0) {
        options.frames = frames;
    }
    options.output_directory = output_directory;
    options.screenshot_directory = screenshot_directory;
    options.after_last_frame = hold ? AfterLastFrame::Hold : AfterLastFrame::Quit;
    options.program_name = name;
    options.threads = threads;
    return options;
}

void add_run_flags(CLI::App& app, RunFlags& flags) {
    app.add_flag("--headless", flags.headless,
                 "write the frames as PNG files instead of opening a window");
    app.add_option("--frames", flags.frames,
                   "how many frames: headless, how many to write (default: one loop); in a "
                   "window, stop after this many")
        ->check(CLI::PositiveNumber);
    app.add_option("-o,--output", flags.output_directory,
                   "headless: the directory for frame_0000.png ... (created if needed)")
        ->capture_default_str();
    app.add_option("--screenshots", flags.screenshot_directory,
                   "the directory where `s` writes dfview-NNNN.png")
        ->capture_default_str();
    app.add_flag("--hold", flags.hold,
                 "in a window with --frames: keep showing the last frame until quit");
    app.add_option("--threads", flags.threads,
                   "threads that draw each frame (default 0: the cores available)")
        ->check(CLI::Range(0u, 256u));
}

std::string program_name(int argc, const char* const* argv, const std::string& fallback) {
    if (argc < 1 || argv == nullptr || argv[0] == nullptr) {
        return fallback;
    }
    const std::string name = std::filesystem::path(argv[0]).filename().string();
    return name.empty() ? fallback : name;
}

std::string controls_text(const Animation& animation) {
    std::string text = "Controls in the window:\n";
    for (const Control& control : viewer_controls()) {
        text += fmt::format("  {:<9} {}\n", control.keys, control.effect);
    }
    if (!animation.controls.empty()) {
        text += "This program's own:\n";
        for (const Control& control : animation.controls) {
            text += fmt::format("  {:<9} {}\n", control.keys, control.effect);
        }
    }
    return text;
}

std::variant<RunOptions, int> parse_command_line(int argc, const char* const* argv,
                                                 const Animation& animation,
                                                 const std::string& description) {
    const std::string name = program_name(argc, argv, animation.title);
    CLI::App app{description, name};
    RunFlags flags;
    add_run_flags(app, flags);
    app.footer(controls_text(animation));
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }
    return flags.to_options(name);
}

int run(int argc, const char* const* argv, Animation animation, const std::string& description) {
    auto parsed = parse_command_line(argc, argv, animation, description);
    if (const int* status = std::get_if<int>(&parsed)) {
        return *status;
    }
    return run(std::move(animation), std::get<RunOptions>(parsed));
}

} // namespace df::viewer
