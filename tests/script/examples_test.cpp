// The example scenes: every examples/scenes/*.dfs loads without error, and the generated ones are
// exactly what their generators write now.
#include "files.hpp"
#include "script_checks.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using df::test::read_file;

std::string output_of(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
        out.append(buffer, n);
    }
    REQUIRE(::pclose(pipe) == 0);
    return out;
}

const fs::path scenes = fs::path(DF_SOURCE_DIR) / "examples" / "scenes";

} // namespace

TEST_CASE("Every example scene loads without error") {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(scenes)) {
        if (entry.path().extension() != ".dfs") {
            continue;
        }
        CAPTURE(entry.path().string());
        try {
            const df::Scene scene = df::load_scene_file(entry.path().string());
            CHECK(scene.frame_count() >= 1);
        } catch (const df::ScriptError& error) {
            FAIL(error.what());
        }
        ++count;
    }
    CHECK(count >= 11);
}

TEST_CASE("The animated examples are animated") {
    for (const char* name : {"bouncing_ball.dfs", "rotating_wheel.dfs", "sunrise_sunset.dfs"}) {
        CAPTURE(name);
        const df::Scene scene = df::load_scene_file((scenes / name).string());
        CHECK(scene.animated());
        CHECK(scene.frame_count() > 60);
    }
}

TEST_CASE("The generated examples are what their generators write") {
    for (const char* name : {"koch_snowflake", "hilbert_curve", "bouncing_ball"}) {
        CAPTURE(name);
        const fs::path generator = fs::path(DF_BINARY_DIR) / "examples" / name;
        REQUIRE(fs::exists(generator));
        INFO("regenerate with: " << generator.string() << " > " << (scenes / name).string()
                                 << ".dfs");
        CHECK(output_of(generator.string()) == read_file(scenes / (std::string(name) + ".dfs")));
    }
}

TEST_CASE("The Koch snowflake has 768 edges and the Hilbert curve 1024 points") {
    const df::Scene koch = df::load_scene_file((scenes / "koch_snowflake.dfs").string());
    const df::SegmentView interior = koch.file.view(1);
    const auto* polygon = std::get_if<df::op::Polygon>(&interior.instructions.back());
    REQUIRE(polygon);
    CHECK(polygon->points.count == 2 * 768);
    const df::Scene hilbert = df::load_scene_file((scenes / "hilbert_curve.dfs").string());
    const df::SegmentView curve = hilbert.file.view(1);
    const auto* polyline = std::get_if<df::op::Polyline>(&curve.instructions.back());
    REQUIRE(polyline);
    CHECK(polyline->points.count == 2 * 1024);
}

TEST_CASE("Every whole script in the docs loads; the tutorial's broken one fails as it says") {
    for (const char* page : {"docs/dfs.md", "docs/tutorial.md"}) {
        const std::string text = read_file(fs::path(DF_SOURCE_DIR) / page);
        int scripts = 0;
        for (std::size_t at = text.find("```dfs\n"); at != std::string::npos;
             at = text.find("```dfs\n", at + 1)) {
            const std::size_t begin = at + 7;
            const std::string script = text.substr(begin, text.find("```", begin) - begin);
            if (!script.starts_with("dfs 1\n")) {
                continue;
            }
            CAPTURE(page, script);
            std::vector<df::Diagnostic> diagnostics;
            CHECK(df::try_load_scene(script, page, diagnostics));
            for (const df::Diagnostic& d : diagnostics) {
                UNSCOPED_INFO(d.text());
            }
            ++scripts;
        }
        CHECK(scripts >= 4);
    }
    CHECK(df_test::errors_of("dfs 1\ncreate 1\npolygn 50 20 250 20 150 230\nclose 1\n") ==
          std::vector<std::string>{
              "test.dfs:3:1: error: unknown command 'polygn'; did you mean 'polygon'?",
              "test.dfs:4:7: error: unexpected '1' at the end of the close command"});
}
