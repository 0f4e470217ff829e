// Saving and loading: load(save(file, view)) gives an equal display file and view, for the
// tricky cases written out and for thousands of random display files.
#include "random_scene.hpp"
#include "script_checks.hpp"

#include <df/interpreter.hpp>
#include <df/print.hpp>

#include <array>

namespace {

void require_round_trip(const df::DisplayFile& file, const df::View& view) {
    const std::string saved = df::save_scene(file, view);
    INFO("saved script:\n" << saved);
    std::vector<df::Diagnostic> diagnostics;
    const auto loaded = df::try_load_scene(saved, "saved.dfs", diagnostics);
    if (!loaded) {
        for (const df::Diagnostic& d : diagnostics) {
            UNSCOPED_INFO(d.text());
        }
        FAIL("the saved script does not load");
    }
    INFO("original:\n"
         << df::format_segment_table(file) << "loaded:\n"
         << df::format_segment_table(loaded->file));
    REQUIRE(loaded->file == file);
    REQUIRE(loaded->view == view);
    REQUIRE(loaded->file.current_attributes() == file.current_attributes());
    // Saving is a fixed point: the loaded scene saves to the same text.
    REQUIRE(df::save_scene(loaded->file, loaded->view) == saved);
}

} // namespace

TEST_CASE("Saving writes the view, the segments in store order, segment 0, then the open one") {
    df::DisplayFile file;
    file.create_segment(3);
    file.set_color(df::colors::red);
    file.line({10, 10});
    file.close_segment();
    file.set_priority(3, 0.5);
    file.set_visibility(3, df::Visibility::Invisible);
    file.set_transform(3, df::Transform2D::translate(0.1, -2));
    file.create_segment(1);
    file.close_segment();
    file.point({1, 2});
    file.create_segment(2);
    file.text({5, 6}, "hi \"you\"");
    file.set_highlighting(2, df::Highlighting::On);
    df::View view;
    view.width = 640;
    view.height = 480;
    view.window = df::Box{0, 1, 2, 3};
    view.clipping = df::Clipping::Off;
    CHECK(df::save_scene(file, view) == R"(dfs 1
size 640 480
background black
window 0 1 2 3
clip off

create 3
color red
line 10 10
close
visible 3 off
priority 3 0.5
transform 3 matrix 1 0 0.1 0 1 -2

create 1
close

# the unnamed segment 0
point 1 2

# segment 2 is left open
create 2
text 5 6 "hi \"you\""
highlight 2 on
)");
    require_round_trip(file, view);
}

TEST_CASE("Round trip: segment 0 with instructions while a named segment is open") {
    df::DisplayFile file;
    file.line({1, 1});
    file.set_color(df::colors::blue);
    file.create_segment(7);
    file.set_color(df::colors::green);
    file.move({2, 2});
    require_round_trip(file, df::View{});
}

TEST_CASE("Round trip: deletes and renames, double buffering by rename") {
    df::DisplayFile file;
    for (int name = 1; name <= 4; ++name) {
        file.create_segment(name);
        file.circle({10.0 * name, 10}, name);
        file.close_segment();
    }
    file.delete_segment(2);
    file.create_segment(9);
    file.circle({1, 1}, 9);
    file.close_segment();
    file.delete_segment(1);
    file.rename_segment(9, 1);
    file.new_frame();
    file.point({3, 3});
    require_round_trip(file, df::View{});
}

TEST_CASE("Round trip: awkward numbers and texts") {
    df::DisplayFile file;
    file.point({-0.0, 0.1});
    file.point({4.9e-324, 1.7976931348623157e308});
    file.point({1.0 / 3.0, -2.0 / 3.0});
    file.text({0, 0}, "");
    file.text({0, 0}, std::string("a\0b", 3));
    file.text({0, 0}, "\xff\xfe invalid \xc3 and valid \xc3\xa9 \\ \" \n\t\r\x7f #");
    file.set_line_style(df::LineStyle::Pattern, 0x0001);
    file.set_fill(df::FillStyle::Pattern, df::Color{0x12345678u}, 0x8000000000000001u);
    file.set_pick_id(-2147483647 - 1);
    df::View view;
    view.background = df::Color{0x00ABCDEFu};
    view.viewport = df::Box{-0.0, 1e-300, 5e300, -3};
    require_round_trip(file, view);
}

TEST_CASE("Round trip: load(save(x)) == x for 3000 random display files") {
    for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
        CAPTURE(seed);
        df_test::Random r(seed);
        const df::DisplayFile file = df_test::random_display_file(r, r.between(0, 60));
        const df::View view = df_test::random_view(r);
        require_round_trip(file, view);
    }
}

TEST_CASE("save_scene of a Scene keeps fps, duration and the keyframes") {
    const df::Scene scene = df_test::load_body(
        "create 1\ncircle 10 10 5\nclose\ncreate 2\nclose\nfps 12.5\nduration 4\n"
        "key 1 0 translate 0 0 rotate 0 about 10 10\nease inout\n"
        "key 1 2 translate 100 -0.5 rotate 720 about 10 10\nease linear\n"
        "key 1 3 translate 100 0 rotate 720 about 10 10\nkeyvisible 2 1 off\n"
        "keyvisible 2 2.5 on\nkey 2 1 scale 2 2 about 3 3 shear 0.5 0 ref 1 1 reflect line 1 2 "
        "3\n");
    const std::string saved = df::save_scene(scene);
    INFO(saved);
    const df::Scene loaded = df_test::load(saved);
    CHECK(loaded.file == scene.file);
    CHECK(loaded.view == scene.view);
    CHECK(loaded.timeline == scene.timeline);
    CHECK(loaded.fps == 12.5);
    CHECK(loaded.duration_set == 4.0);
    CHECK(df::save_scene(loaded) == saved);
}

TEST_CASE("Round trip: the saved scene renders the same pixels, for 100 random display files") {
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
        CAPTURE(seed);
        df_test::Random r(seed * 7919);
        const df::DisplayFile file = df_test::random_display_file(r, r.between(0, 40));
        df::View view = df_test::random_view(r);
        view.width = r.between(1, 160); // small frames keep the test quick
        view.height = r.between(1, 120);
        if (r.chance(0.5)) {
            view.window.reset(); // mostly pixels, so that something is drawn
        }
        const df::Scene loaded = df_test::load(df::save_scene(file, view));
        df::Framebuffer expected;
        df::Framebuffer actual;
        df::render(file, view, expected);
        df::render(loaded.file, loaded.view, actual);
        REQUIRE(actual == expected);
    }
}

// Found by the round-trip property (seeds 46 and 821): a translucent polyline or rect whose
// clip box is empty (a viewport outside the frame, or flipped) made render throw.
TEST_CASE("render does not throw for translucent lines outside the frame") {
    for (const char* script : {"dfs 1\nsize 35 50\nviewport 115 51 0 507\ncolor #22effa68\n"
                               "polyline -45 57 829 0 0 748\n",
                               "dfs 1\nsize 19 105\nviewport 165 0 659 135\ncolor #c7841883\n"
                               "rect 42 0 0 663\n"}) {
        CAPTURE(script);
        const df::Scene scene = df_test::load(script);
        df::Framebuffer framebuffer;
        CHECK_NOTHROW(df::render(scene.file, scene.view, framebuffer));
    }
}
