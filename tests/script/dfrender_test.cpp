// dfrender end to end: the built binary run on scripts in a scratch folder, its exit status
// (0 success, 1 script error, 2 usage error), --check, --table, --list, --save (rendering the
// saved scene gives the same pixels), frames written with a pattern, --time, --size, stdin;
// and the PNGs it writes for example scenes compared with tests/golden/dfrender/.
#include "files.hpp"
#include "golden.hpp"
#include "script_checks.hpp"

#include <df/interpreter.hpp>
#include <df/png.hpp>
#include <df/print.hpp>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using df::test::read_file;
using df::test::TemporaryFolder;

void write(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

struct Run {
    int status = -1;
    std::string out;
    std::string err;
};

// Runs dfrender with the arguments (a shell fragment) in the folder.
Run dfrender(const TemporaryFolder& folder, const std::string& arguments) {
    const std::string command = "cd '" + folder.path.string() + "' && '" DF_DFRENDER "' " +
                                arguments + " > stdout.txt 2> stderr.txt";
    const int raw = std::system(command.c_str());
    Run run;
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    run.out = read_file(folder / "stdout.txt");
    run.err = read_file(folder / "stderr.txt");
    return run;
}

df::Framebuffer rendered(const df::DisplayFile& file, const df::View& view) {
    df::Framebuffer framebuffer;
    df::render(file, view, framebuffer);
    return framebuffer;
}

const std::string house = R"(dfs 1
size 96 64
background blue
create 1
fill solid yellow
polygon 10 10 50 10 50 40 30 55 10 40
close
create 2
color white
circle 70 40 12
close
create 3
point 1 1
close
delete 3
rename 2 5
transform 5 rotate 30 about 70 40
color lightred
text 2 62 "hi"
)";

const std::string moving = R"(dfs 1
size 40 30
fps 4
create 1
fillcircle 5 15 4
close
key 1 0 translate 0 0
key 1 1 translate 30 0
)";

} // namespace

TEST_CASE("dfrender: usage errors exit 2") {
    TemporaryFolder folder("dfrender");
    write(folder / "house.dfs", house);
    CHECK(dfrender(folder, "").status == 2);
    CHECK(dfrender(folder, "house.dfs --no-such-option").status == 2);
    const Run nothing = dfrender(folder, "house.dfs");
    CHECK(nothing.status == 2);
    CHECK(nothing.err.find("nothing to do") != std::string::npos);
    const Run size = dfrender(folder, "house.dfs -o x.png --size 12by4");
    CHECK(size.status == 2);
    CHECK(size.err == "dfrender: --size 12by4: expected WxH such as 640x480\n");
    CHECK(dfrender(folder, "house.dfs -o x.png --size 0x4").status == 2);
    CHECK(dfrender(folder, "house.dfs -o 'frame-%s.png'").status == 2);
    CHECK(dfrender(folder, "house.dfs -o 'frame-%d-%d.png'").status == 2);
    CHECK(dfrender(folder, "house.dfs --list x").status == 2);
    CHECK(!fs::exists(folder / "x.png"));
}

TEST_CASE("dfrender: --help shows every option and an example") {
    TemporaryFolder folder("dfrender");
    const Run help = dfrender(folder, "--help");
    CHECK(help.status == 0);
    for (const char* option :
         {"-o", "--output", "--time", "--size", "--table", "--list", "--check", "--save", "--quiet",
          "--threads", "Examples:", "dfrender ball.dfs -o frames/frame-%04d.png"}) {
        CAPTURE(option);
        CHECK(help.out.find(option) != std::string::npos);
    }
}

TEST_CASE("dfrender: a script error exits 1 with the diagnostics on stderr") {
    TemporaryFolder folder("dfrender");
    write(folder / "bad.dfs", "dfs 1\ncreate 1\npolygn 1 2\nclose\nclose\n");
    const Run check = dfrender(folder, "bad.dfs --check");
    CHECK(check.status == 1);
    CHECK(check.err == "bad.dfs:3:1: error: unknown command 'polygn'; did you mean 'polygon'?\n"
                       "bad.dfs:5:1: error: No segment is open now\n");
    CHECK(dfrender(folder, "bad.dfs -o bad.png").status == 1);
    CHECK(!fs::exists(folder / "bad.png"));
    const Run missing = dfrender(folder, "missing.dfs --check");
    CHECK(missing.status == 1);
    CHECK(missing.err == "missing.dfs: error: cannot open: No such file or directory\n");
}

TEST_CASE("dfrender: --check validates only, also from standard input") {
    TemporaryFolder folder("dfrender");
    write(folder / "house.dfs", house);
    const Run check = dfrender(folder, "house.dfs --check");
    CHECK(check.status == 0);
    CHECK(check.out.empty());
    CHECK(check.err.empty());
    CHECK(dfrender(folder, "- --check < house.dfs").status == 0);
    write(folder / "bad.dfs", "dfs 1\nclose\n");
    const Run piped = dfrender(folder, "- --check < bad.dfs");
    CHECK(piped.status == 1);
    CHECK(piped.err == "<stdin>:2:1: error: No segment is open now\n");
}

TEST_CASE("dfrender: --table and --list print the final state's table and listing") {
    TemporaryFolder folder("dfrender");
    write(folder / "house.dfs", house);
    const df::Scene scene = df_test::load(house);
    const Run table = dfrender(folder, "house.dfs --table");
    CHECK(table.status == 0);
    CHECK(table.out == df::format_segment_table(scene.file));
    const Run list = dfrender(folder, "house.dfs --list 5");
    CHECK(list.status == 0);
    CHECK(list.out == df::format_listing(scene.file, 5));
    const Run both = dfrender(folder, "house.dfs --table --list 1");
    CHECK(both.out == df::format_segment_table(scene.file) + df::format_listing(scene.file, 1));
    const Run unknown = dfrender(folder, "house.dfs --list 2");
    CHECK(unknown.status == 1);
    CHECK(unknown.err == "dfrender: --list 2: Segment does not exist\n");
}

TEST_CASE("dfrender: -o renders the final state; --size overrides the frame size") {
    TemporaryFolder folder("dfrender");
    write(folder / "house.dfs", house);
    REQUIRE(dfrender(folder, "house.dfs -o out/house.png").status == 0);
    const df::Scene scene = df_test::load(house);
    CHECK(df::read_png((folder / "out/house.png").string()) == rendered(scene.file, scene.view));
    REQUIRE(dfrender(folder, "house.dfs -o small.png --size 20x10").status == 0);
    df::View small = scene.view;
    small.width = 20;
    small.height = 10;
    CHECK(df::read_png((folder / "small.png").string()) == rendered(scene.file, small));
}

TEST_CASE("dfrender: --save writes a scene that renders the same picture") {
    TemporaryFolder folder("dfrender");
    write(folder / "house.dfs", house);
    REQUIRE(dfrender(folder, "house.dfs --save saved.dfs").status == 0);
    const df::Scene original = df_test::load(house);
    const df::Scene saved = df::load_scene_file((folder / "saved.dfs").string());
    CHECK(saved.file == original.file);
    CHECK(saved.view == original.view);
    REQUIRE(dfrender(folder, "house.dfs -o a.png").status == 0);
    REQUIRE(dfrender(folder, "saved.dfs -o b.png").status == 0);
    CHECK(df::read_png((folder / "a.png").string()) == df::read_png((folder / "b.png").string()));
    // From standard input too.
    REQUIRE(dfrender(folder, "- --save piped.dfs < house.dfs").status == 0);
    CHECK(read_file(folder / "piped.dfs") == read_file(folder / "saved.dfs"));
}

TEST_CASE("dfrender: a pattern writes every frame of a keyframed scene; --time one of them") {
    TemporaryFolder folder("dfrender");
    write(folder / "moving.dfs", moving);
    const df::Scene scene = df_test::load(moving);
    REQUIRE(scene.frame_count() == 5);
    const Run run = dfrender(folder, "moving.dfs -o 'frames/f-%03d.png'");
    REQUIRE(run.status == 0);
    CHECK(run.err.empty()); // no progress line: stderr is not a terminal
    for (std::size_t i = 0; i < 5; ++i) {
        CAPTURE(i);
        const fs::path png = folder / "frames" / fmt::format("f-{:03}.png", i);
        REQUIRE(fs::exists(png));
        CHECK(df::read_png(png.string()) ==
              rendered(scene.state_at(scene.frame_time(i)), scene.view));
    }
    CHECK(!fs::exists(folder / "frames" / "f-005.png"));
    REQUIRE(dfrender(folder, "moving.dfs --time 0.5 -o half.png").status == 0);
    CHECK(df::read_png((folder / "half.png").string()) ==
          rendered(scene.state_at(0.5), scene.view));
    // Without a pattern, the final state.
    REQUIRE(dfrender(folder, "moving.dfs -o last.png").status == 0);
    CHECK(df::read_png((folder / "last.png").string()) ==
          rendered(scene.final_state(), scene.view));
}

TEST_CASE("dfrender: every frame of an animation is df::render's picture, on 1 or 2 threads") {
    // One segment of seven moves: after the first frame the renderer redraws only the damage.
    const std::string scene_text = R"(dfs 1
size 120 90
background darkgray
fps 4
create 1
fill solid lightblue
bar 5 5 115 20
close
create 2
color yellow
circle 30 50 15
close
create 3
polygon 60 30 100 30 80 70
close
create 4
color white
move 0 0
line 119 89
close
create 5
text 4 80 "abc"
close
create 6
fill hatch lightred
fillellipse 95 65 18 10
close
create 7
color lightgreen
fillcircle 10 45 6
close
key 7 0 rotate 0 about 10 45 translate 0 0
key 7 2 rotate 90 about 10 45 translate 90 10
)";
    TemporaryFolder folder("dfrender");
    write(folder / "scene.dfs", scene_text);
    const df::Scene scene = df_test::load(scene_text);
    REQUIRE(scene.frame_count() == 9);
    for (const char* threads : {"1", "2"}) {
        CAPTURE(threads);
        const std::string out = std::string("t") + threads;
        REQUIRE(dfrender(folder, "scene.dfs --threads " + std::string(threads) + " -o '" + out +
                                     "/f-%d.png'")
                    .status == 0);
        for (std::size_t i = 0; i < scene.frame_count(); ++i) {
            CAPTURE(i);
            const fs::path png = folder / out / fmt::format("f-{}.png", i);
            REQUIRE(fs::exists(png));
            CHECK(df::read_png(png.string()) ==
                  rendered(scene.state_at(scene.frame_time(i)), scene.view));
        }
    }
    CHECK(dfrender(folder, "scene.dfs --threads x -o f.png").status == 2);
}

TEST_CASE("dfrender: a frame sequence writes one file per frame command") {
    TemporaryFolder folder("dfrender");
    write(folder / "frames.dfs", "dfs 1\nsize 8 8\npoint 1 1\nframe\nnewframe\npoint 5 5\n"
                                 "frame\nframe\n");
    REQUIRE(dfrender(folder, "frames.dfs -o 'f%d.png' --quiet").status == 0);
    CHECK(fs::exists(folder / "f0.png"));
    CHECK(fs::exists(folder / "f2.png"));
    CHECK(!fs::exists(folder / "f3.png"));
    CHECK(df::read_png((folder / "f1.png").string()) == df::read_png((folder / "f2.png").string()));
    CHECK(!(df::read_png((folder / "f0.png").string()) ==
            df::read_png((folder / "f1.png").string())));
}

namespace {

const fs::path source_dir = DF_SOURCE_DIR;

std::string quoted(const fs::path& path) {
    return "'" + path.string() + "'";
}

// The PNG dfrender wrote must be the golden tests/golden/dfrender/<name>.png.
void check_png_golden(const fs::path& png, const std::string& name) {
    REQUIRE(fs::exists(png));
    df::test::check_golden("dfrender/" + name, df::read_png(png.string()));
}

} // namespace

TEST_CASE("dfrender golden: a static scene, also read from standard input") {
    TemporaryFolder folder("dfrender");
    const fs::path scene = source_dir / "examples/scenes/transformations.dfs";
    REQUIRE(dfrender(folder, quoted(scene) + " -o static.png").status == 0);
    check_png_golden(folder / "static.png", "transformations");
    REQUIRE(dfrender(folder, "- -o stdin.png < " + quoted(scene)).status == 0);
    check_png_golden(folder / "stdin.png", "transformations");
}

TEST_CASE("dfrender golden: --time renders a keyframed scene at that time") {
    TemporaryFolder folder("dfrender");
    const fs::path scene = source_dir / "examples/scenes/rotating_wheel.dfs";
    REQUIRE(dfrender(folder, quoted(scene) + " --time 1.5 -o wheel.png").status == 0);
    check_png_golden(folder / "wheel.png", "rotating_wheel-t1.5");
}

TEST_CASE("dfrender golden: a pattern writes each frame of a frame sequence") {
    TemporaryFolder folder("dfrender");
    const fs::path scene = source_dir / "tests/script/scenes/frame_sequence.dfs";
    REQUIRE(dfrender(folder, quoted(scene) + " -o 'out/frame-%04d.png'").status == 0);
    for (int i = 0; i < 3; ++i) {
        CAPTURE(i);
        const std::string name = fmt::format("frame-{:04}", i);
        check_png_golden(folder / "out" / (name + ".png"), "frame_sequence-" + name);
    }
    CHECK(!fs::exists(folder / "out" / "frame-0003.png"));
}

TEST_CASE("dfrender golden: --size maps the window onto a frame of the new size") {
    TemporaryFolder folder("dfrender");
    const fs::path scene = source_dir / "examples/scenes/lines_quadrants.dfs";
    REQUIRE(dfrender(folder, quoted(scene) + " --size 400x300 -o small.png").status == 0);
    check_png_golden(folder / "small.png", "lines_quadrants-400x300");
}

TEST_CASE("dfrender golden: a scene saved with --save renders as the original, keyframes too") {
    TemporaryFolder folder("dfrender");
    const fs::path scene = source_dir / "examples/scenes/sunrise_sunset.dfs";
    REQUIRE(
        dfrender(folder, quoted(scene) + " --save saved.dfs --time 8.5 -o original.png").status ==
        0);
    check_png_golden(folder / "original.png", "sunrise_sunset-t8.5");
    REQUIRE(dfrender(folder, "saved.dfs --time 8.5 -o saved.png").status == 0);
    check_png_golden(folder / "saved.png", "sunrise_sunset-t8.5");
}
