// The hostile scripts of docs/reliability.md, one row each: bytes that are not UTF-8, NUL
// bytes, truncated and empty files, a missing header, a wrong version, CRLF line ends, sizes
// and counts past the limits, a 10 GB file. Each gets one clear diagnostic at its place (or
// is accepted), within ScriptLimits, never an out-of-memory kill or a hang.
#include <df/script.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace std::string_literals;

struct ScriptRow {
    std::string what;
    std::string text;
    std::string diagnostic; // "LINE:COL: error: MESSAGE" (file name left out); empty: accepted
};

// The one diagnostic of the script without its file name, or "" if it loaded.
std::string outcome(const std::string& text, const df::ScriptLimits& limits = {}) {
    std::vector<df::Diagnostic> diagnostics;
    const auto scene = df::try_load_scene(text, "t.dfs", diagnostics, limits);
    if (scene) {
        return "";
    }
    REQUIRE(diagnostics.size() == 1);
    const std::string full = diagnostics.front().text();
    REQUIRE(full.rfind("t.dfs:", 0) == 0);
    return full.substr(6);
}

void check(const std::vector<ScriptRow>& rows, const df::ScriptLimits& limits = {}) {
    for (const ScriptRow& row : rows) {
        CAPTURE(row.what);
        CHECK(outcome(row.text, limits) == row.diagnostic);
    }
}

} // namespace

TEST_CASE("Hostile scripts: encodings, NUL bytes, truncation, headers, versions, line ends",
          "[reliability][hostile][script]") {
    check({
        {"invalid UTF-8 in a string", "dfs 1\ntext 1 1 \"\xff\"\n", "2:11: error: invalid UTF-8"},
        {"an overlong UTF-8 sequence", "dfs 1\n# \xc0\xaf\n", "2:3: error: invalid UTF-8"},
        {"a UTF-16 surrogate in UTF-8", "dfs 1\nmove 1 1 # \xed\xa0\x80\n",
         "2:12: error: invalid UTF-8"},
        {"a NUL byte in a number (shown as \\x00)", "dfs 1\nline 1\0 2\n"s,
         "2:6: error: expected a number, found '1\\x00'"},
        {"an escape sequence in a word (shown as \\x1B)", "dfs 1\n\x1b[2J 1\n",
         "2:1: error: unknown command '\\x1B[2J'"},
        {"a NUL byte inside a string (kept)", "dfs 1\ntext 1 1 \"a\0b\"\n"s, ""},
        {"truncated inside a polygon", "dfs 1\npolygon 0 0 10 0 10",
         "2:9: error: polygon has an odd number of coordinates: each point needs an x and a y"},
        {"truncated inside a string", "dfs 1\ntext 1 1 \"abc", "2:10: error: unterminated string"},
        {"an empty file", "", "1:1: error: missing header: a script begins with 'dfs 1'"},
        {"only a comment", "# nothing\n",
         "1:1: error: missing header: a script begins with 'dfs 1'"},
        {"a missing header", "line 1 1\n",
         "1:1: error: missing header: a script begins with 'dfs 1'"},
        {"a wrong version", "dfs 2\n",
         "1:5: error: unsupported format version '2': this program reads 'dfs 1'"},
        {"CRLF line ends", "dfs 1\r\nline 1 1\r\n\r\n", ""},
        {"a UTF-8 byte order mark",
         "\xEF\xBB\xBF"
         "dfs 1\n",
         ""},
    });
}

TEST_CASE("Hostile scripts: numbers that are not finite or out of range",
          "[reliability][hostile][script]") {
    check({
        {"nan", "dfs 1\nline nan 0\n", "2:6: error: expected a number, found 'nan'"},
        {"inf", "dfs 1\nline inf 0\n", "2:6: error: expected a number, found 'inf'"},
        {"1e400", "dfs 1\nline 1e400 0\n", "2:6: error: number '1e400' is out of range"},
        {"a segment name past int64", "dfs 1\ncreate 99999999999999999999\n",
         "2:1: error: Segment name is not a valid name"},
        {"size 100000 100000", "dfs 1\nsize 100000 100000\n",
         "2:6: error: size must be between 1 and 16384 pixels each way, found '100000'"},
        {"size 16384 16384 (the limit)", "dfs 1\nsize 16384 16384\n", ""},
        {"linewidth 100000", "dfs 1\nlinewidth 100000\n",
         "2:1: error: Line width is more than 4096"},
        {"textsize 0", "dfs 1\ntextsize 0\n",
         "2:10: error: textsize must be an integer of at least 1, found '0'"},
        {"an animation of 30 million frames",
         "dfs 1\ncreate 1\nclose\nkey 1 0 identity\nduration 1e6\n",
         "4:1: error: the animation plays 30000001 frames (1000000 s at 30 fps), more than 100000 "
         "(ScriptLimits::max_frames)"},
        {"an animation of 1e308 seconds",
         "dfs 1\ncreate 1\nclose\nkey 1 0 identity\nkey 1 1e308 identity\n",
         "5:1: error: the animation plays inf frames (1e+308 s at 30 fps), more than 100000 "
         "(ScriptLimits::max_frames)"},
    });
}

TEST_CASE("Hostile scripts: deeply repeated commands stop at their limits",
          "[reliability][hostile][script]") {
    df::ScriptLimits limits;
    limits.max_frames = 1000;
    limits.max_keyframes = 500;
    limits.display_file.max_instructions = 2000;
    limits.display_file.max_points_per_primitive = 1000;
    limits.display_file.max_segments = 100;

    std::string frames = "dfs 1\n";
    for (int i = 0; i < 1001; ++i) {
        frames += "frame\n";
    }
    std::string keys = "dfs 1\ncreate 1\nclose\n";
    for (int i = 0; i < 501; ++i) {
        keys += "key 1 " + std::to_string(501 - i) + " translate 1 2\n"; // latest first
    }
    std::string points = "dfs 1\n";
    for (int i = 0; i < 2001; ++i) {
        points += "point 1 1\n";
    }
    std::string polygon = "dfs 1\npolygon";
    for (int i = 0; i < 1001; ++i) {
        polygon += " " + std::to_string(i) + " " + std::to_string(i % 7);
    }
    std::string segments = "dfs 1\n";
    for (int i = 1; i <= 101; ++i) {
        segments += "create " + std::to_string(i) + "\nclose\n";
    }
    check({{"101 segments", segments, "202:1: error: Display file has too many segments (100)"},
           {"1001 frame commands", frames,
            "1002:1: error: more than 1000 frames (ScriptLimits::max_frames)"},
           {"501 keyframes", keys,
            "504:1: error: more than 500 keyframes (ScriptLimits::max_keyframes)"},
           {"2001 points", points, "2002:1: error: Display file is full (2000 instructions)"},
           {"a polygon of 1001 points", polygon + "\n",
            "2:1: error: polygon has more than 1000 points"}},
          limits);
}

TEST_CASE("Hostile scripts: scripts may hold 65536 segments, programs 2^20",
          "[reliability][hostile][script]") {
    CHECK(df::ScriptLimits{}.display_file.max_segments == 65536);
    CHECK(df::Limits{}.max_segments == std::size_t{1} << 20);
}

TEST_CASE("Hostile scripts: a script over the size limit is refused before it is parsed",
          "[reliability][hostile][script]") {
    df::ScriptLimits limits;
    limits.max_bytes = 1 << 20;
    std::string line = "dfs 1\npolygon";
    while (line.size() <= limits.max_bytes) {
        line += " 1 2 3 4 5 6 7 8";
    }
    std::vector<df::Diagnostic> diagnostics;
    CHECK_FALSE(df::try_load_scene(line, "long.dfs", diagnostics, limits));
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics.front().text() ==
          "long.dfs: error: the script is larger than 1048576 bytes (ScriptLimits::max_bytes)");
}

TEST_CASE("Hostile scripts: a 10 GB file is refused after reading 16 MiB of it",
          "[reliability][hostile][script]") {
    // A sparse file: 10 GB long on paper, a few bytes on disk. A "billion-vertex polygon"
    // line needs more than 4 GB of text, so this is that case too.
    const std::filesystem::path path =
        std::filesystem::path(DF_BINARY_DIR) / "reliability_10gb_line.dfs";
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << "dfs 1\npolygon 0 0 1 0 1 1";
    }
    REQUIRE(::truncate(path.c_str(), 10'000'000'000) == 0);
    try {
        (void)df::load_scene_file(path.string());
        FAIL("a 10 GB script loaded");
    } catch (const df::ScriptError& error) {
        CHECK(std::string(error.what()) ==
              path.string() +
                  ": error: the script is larger than 16777216 bytes (ScriptLimits::max_bytes)");
    }
    std::filesystem::remove(path);
}
