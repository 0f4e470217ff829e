// Running dfbgi from the tests: a shell-quoted command line, its status and output, and a lab
// program's headless run compared with its golden frame in tests/bgi/golden.
#pragma once

#include "golden.hpp"

#include <df/png.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace df::test {

inline std::string shell_quote(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) {
        if (c == '\'') {
            quoted += "'\\''";
        } else {
            quoted += c;
        }
    }
    return quoted + "'";
}

struct CommandResult {
    int status = -1;
    std::string output; // stdout and stderr
};

// Runs a shell command line, collecting what it prints on stdout (add 2>&1 for stderr too).
inline CommandResult run_command(const std::string& command_line) {
    CommandResult result;
    FILE* pipe = popen(command_line.c_str(), "r");
    if (pipe == nullptr) {
        return result;
    }
    std::array<char, 4096> buffer{};
    std::size_t got = 0;
    while ((got = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
        result.output.append(buffer.data(), got);
    }
    const int status = pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

inline std::filesystem::path lab_programs_dir() {
    return std::filesystem::path(DF_SOURCE_DIR) / "tests" / "bgi" / "programs";
}

// How a lab program is run: its scripted keys and clicks, and a cap for the endless ones.
struct LabScript {
    std::string keys;
    std::string mouse;
    long max_ms = 0;
    long max_frames = 0;
};

// Builds tests/bgi/programs/<program> with dfbgi, runs it headless (standard input from
// <stem>.in beside it when there is one) and compares its final frame with
// tests/bgi/golden/<stem>.png.
inline void check_lab_program(const std::string& program, const LabScript& script) {
    namespace fs = std::filesystem;
    const fs::path source = lab_programs_dir() / program;
    const std::string stem = source.stem().string();
    const fs::path out_dir = fs::path(DF_BINARY_DIR) / "bgi-lab" / stem;
    fs::create_directories(out_dir);
    const fs::path picture = out_dir / "final.png";
    std::error_code ignored;
    fs::remove(picture, ignored);
    std::string command = shell_quote(DF_DFBGI) + " run --headless --timeout 120 --output " +
                          shell_quote(picture.string());
    if (!script.keys.empty()) {
        command += " --keys " + shell_quote(script.keys);
    }
    if (!script.mouse.empty()) {
        command += " --mouse " + shell_quote(script.mouse);
    }
    if (script.max_ms > 0) {
        command += " --max-ms " + std::to_string(script.max_ms);
    }
    if (script.max_frames > 0) {
        command += " --max-frames " + std::to_string(script.max_frames);
    }
    command += " " + shell_quote(source.string());
    const fs::path input = lab_programs_dir() / (stem + ".in");
    command += " < " + shell_quote(fs::exists(input) ? input.string() : std::string("/dev/null"));
    // the program's stdout to a file, dfbgi's and the program's stderr into the test's output
    command += " 2>&1 > " + shell_quote((out_dir / "stdout.txt").string());
    INFO("command: " << command);
    const CommandResult ran = run_command(command);
    INFO("output:\n" << ran.output);
    REQUIRE(ran.status == 0);
    REQUIRE(fs::exists(picture));
    const Framebuffer frame = read_png(picture.string());
    const GoldenPaths paths{fs::path(DF_SOURCE_DIR) / "tests" / "bgi" / "golden",
                            fs::path(DF_BINARY_DIR) / "bgi-golden-out"};
    const GoldenResult result =
        compare_golden(stem, frame, paths, update_golden_from_environment(), GoldenTolerance{},
                       golden_detail::regenerate_command());
    if (result.status == GoldenStatus::Created || result.status == GoldenStatus::Updated) {
        WARN(result.message);
    }
    if (!result.passed()) {
        FAIL(result.message);
    }
    SUCCEED(result.message);
}

} // namespace df::test
