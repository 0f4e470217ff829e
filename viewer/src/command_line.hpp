// The flags every viewer program shares, added to a CLI11 app (dfview adds its SCENE to them).
#pragma once

#include <df/viewer/animation.hpp>
#include <df/viewer/run.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace df::viewer {

// What the flags set; to_options() turns it into RunOptions once the app has parsed.
struct RunFlags {
    bool headless = false;
    std::int64_t frames = 0; // 0: not given
    std::string output_directory = "frames";
    std::string screenshot_directory = ".";
    bool hold = false;
    unsigned threads = 0; // 0: the cores available

    RunOptions to_options(const std::string& program_name) const;
};

void add_run_flags(CLI::App& app, RunFlags& flags);

// The program's name for messages: the last part of argv[0].
std::string program_name(int argc, const char* const* argv, const std::string& fallback);

} // namespace df::viewer
