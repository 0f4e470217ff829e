// The example scenes: every examples/scenes/*.dfs loads without error, and the generated ones are
// exactly what their generators write now.
#include "script_checks.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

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
        CHECK(output_of(generator.string()) == read(scenes / (std::string(name) + ".dfs")));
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
