// Controller: events → actions → changes of playback, view, overlays and the display file.
#include <df/viewer/controller.hpp>

#include <df/png.hpp>
#include <df/viewing.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <vector>

using namespace df::viewer;
using df::Point;

namespace {

// Two detectable squares: segment 1 on the left (pick id 11), segment 2 on the right, both
// visible, in a 200x100 frame. update records the times it is called with.
struct Recorder {
    std::vector<double> times;
};

Animation two_squares(Recorder* recorder = nullptr) {
    Animation animation;
    animation.view.width = 200;
    animation.view.height = 100;
    animation.fps = 10.0;
    animation.duration = 2.0; // 20 frames a loop
    df::DisplayFile& file = animation.file;
    file.create_segment(1);
    file.set_pick_id(11);
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.bar({20, 20}, {60, 60});
    file.close_segment();
    file.create_segment(2);
    file.set_pick_id(22);
    file.set_fill(df::FillStyle::Solid, df::colors::blue);
    file.bar({120, 20}, {160, 60});
    file.close_segment();
    file.set_detectability(1, df::Detectability::Detectable);
    file.set_detectability(2, df::Detectability::Detectable);
    if (recorder != nullptr) {
        animation.update = [recorder](df::DisplayFile&, double t) {
            recorder->times.push_back(t);
        };
    } else {
        animation.update = [](df::DisplayFile&, double) {
        };
    }
    return animation;
}

df::Visibility visibility(const Controller& c, df::SegmentName name) {
    return c.file().segment(name)->attributes.visibility;
}

df::Highlighting highlighting(const Controller& c, df::SegmentName name) {
    return c.file().segment(name)->attributes.highlighting;
}

} // namespace

TEST_CASE("Playback starts at frame 0, playing, and update gets t = frame / fps",
          "[viewer][controller]") {
    Recorder recorder;
    Controller c(two_squares(&recorder));
    CHECK(c.playback() == Playback::Playing);
    CHECK(c.frame_index() == 0);
    CHECK(c.loop_frames() == 20);
    c.draw();
    c.seek(7);
    c.draw();
    REQUIRE(recorder.times.size() == 2);
    CHECK(recorder.times[0] == 0.0);
    CHECK(recorder.times[1] == Approx(0.7));
}

TEST_CASE("A still picture (no update) starts paused and space does not start it",
          "[viewer][controller]") {
    Animation still = two_squares();
    still.update = nullptr;
    Controller c(std::move(still));
    CHECK(c.playback() == Playback::Paused);
    c.handle(InputEvent::character_key(' '));
    CHECK(c.playback() == Playback::Paused);
    CHECK_FALSE(c.message().empty());
}

TEST_CASE("Space pauses and resumes; the clock continues from the paused frame",
          "[viewer][controller]") {
    Controller c(two_squares());
    c.tick(0);
    c.tick(350'000'000); // 3.5 frames at 10 fps
    CHECK(c.frame_index() == 3);
    c.handle(InputEvent::character_key(' '));
    CHECK(c.playback() == Playback::Paused);
    c.tick(5'000'000'000);
    CHECK(c.frame_index() == 3);
    CHECK_FALSE(c.next_deadline());
    c.handle(InputEvent::character_key(' '));
    CHECK(c.playback() == Playback::Playing);
    c.tick(6'000'000'000);
    CHECK(c.frame_index() == 3);
    c.tick(6'100'000'000);
    CHECK(c.frame_index() == 4);
    CHECK(c.next_deadline() == 6'200'000'000);
}

TEST_CASE("Late ticks skip frames instead of queueing them", "[viewer][controller]") {
    Controller c(two_squares());
    c.tick(0);
    c.tick(1'250'000'000);
    CHECK(c.frame_index() == 12);
}

TEST_CASE("Playback loops after the duration", "[viewer][controller]") {
    Controller c(two_squares());
    c.tick(0);
    c.tick(2'050'000'000);
    CHECK(c.frame_index() == 0);
    c.tick(2'350'000'000);
    CHECK(c.frame_index() == 3);
}

TEST_CASE("Right and left step one frame and pause; Home restarts; steps wrap around the loop",
          "[viewer][controller]") {
    Controller c(two_squares());
    c.handle(InputEvent::key_down(Key::Right));
    CHECK(c.playback() == Playback::Paused);
    CHECK(c.frame_index() == 1);
    c.handle(InputEvent::key_down(Key::Right));
    CHECK(c.frame_index() == 2);
    c.handle(InputEvent::key_down(Key::Left));
    c.handle(InputEvent::key_down(Key::Left));
    CHECK(c.frame_index() == 0);
    c.handle(InputEvent::key_down(Key::Left));
    CHECK(c.frame_index() == 19);
    c.handle(InputEvent::key_down(Key::Home));
    CHECK(c.frame_index() == 0);
}

TEST_CASE("Without a duration, stepping back stops at frame 0", "[viewer][controller]") {
    Animation animation = two_squares();
    animation.duration.reset();
    Controller c(std::move(animation));
    CHECK_FALSE(c.loop_frames());
    c.handle(InputEvent::key_down(Key::Left));
    CHECK(c.frame_index() == 0);
    c.seek(1000);
    CHECK(c.frame_index() == 1000);
}

TEST_CASE("t, f and ? toggle their overlays", "[viewer][controller]") {
    Controller c(two_squares());
    c.draw();
    CHECK_FALSE(c.needs_redraw());
    c.handle(InputEvent::character_key('t'));
    CHECK(c.overlays().table);
    CHECK(c.needs_redraw());
    c.handle(InputEvent::character_key('f'));
    CHECK(c.overlays().stats);
    c.handle(InputEvent::character_key('?'));
    CHECK(c.overlays().help);
    c.handle(InputEvent::character_key('t'));
    CHECK_FALSE(c.overlays().table);
}

TEST_CASE("An overlay changes the picture only while it is up", "[viewer][controller]") {
    Controller c(two_squares());
    const df::Framebuffer plain = c.draw();
    c.handle(InputEvent::character_key('t'));
    const df::Framebuffer with_table = c.draw();
    CHECK_FALSE(with_table == plain);
    c.handle(InputEvent::character_key('t'));
    CHECK(c.draw() == plain);
}

TEST_CASE("Digit keys toggle a segment's visibility and hold it over the animation",
          "[viewer][controller]") {
    Animation animation = two_squares();
    // The animation itself shows segment 2 at every frame.
    animation.update = [](df::DisplayFile& file, double) {
        file.set_visibility(2, df::Visibility::Visible);
    };
    Controller c(std::move(animation));
    c.handle(InputEvent::character_key('2'));
    CHECK(visibility(c, 2) == df::Visibility::Invisible);
    CHECK(c.visibility_overrides().at(2) == df::Visibility::Invisible);
    c.seek(5);
    c.draw();
    CHECK(visibility(c, 2) == df::Visibility::Invisible);
    c.handle(InputEvent::character_key('2'));
    CHECK(c.visibility_overrides().empty());
    c.draw();
    CHECK(visibility(c, 2) == df::Visibility::Visible);
    CHECK(visibility(c, 1) == df::Visibility::Visible);
}

TEST_CASE("A digit for a segment that does not exist says so and changes nothing",
          "[viewer][controller]") {
    Controller c(two_squares());
    const std::uint64_t revision = c.file().revision();
    c.handle(InputEvent::character_key('7'));
    CHECK(c.message() == "no segment 7");
    CHECK(c.file().revision() == revision);
}

TEST_CASE("Hiding a segment removes its pixels from the picture", "[viewer][controller]") {
    Controller c(two_squares());
    const df::Framebuffer both = c.draw();
    c.handle(InputEvent::character_key('1'));
    const df::Framebuffer one = c.draw();
    // Memory row 100-1-40 is device row 40, through both squares.
    CHECK(both.at(40, 59) == df::colors::red.argb);
    CHECK(one.at(40, 59) == df::colors::black.argb);
    CHECK(one.at(140, 59) == df::colors::blue.argb);
}

TEST_CASE("A click picks the segment under the pointer, highlights and names it",
          "[viewer][controller]") {
    Controller c(two_squares());
    c.draw();
    c.handle(InputEvent::mouse_down({40.5, 40.5}));
    c.handle(InputEvent::mouse_up({40.5, 40.5}));
    REQUIRE(c.picked());
    CHECK(c.picked()->segment == 1);
    CHECK(c.picked()->pick_id == 11);
    CHECK(highlighting(c, 1) == df::Highlighting::On);
    // Another click moves the highlight.
    c.handle(InputEvent::mouse_down({140.5, 40.5}));
    c.handle(InputEvent::mouse_up({140.5, 40.5}));
    REQUIRE(c.picked());
    CHECK(c.picked()->segment == 2);
    CHECK(highlighting(c, 1) == df::Highlighting::Off);
    CHECK(highlighting(c, 2) == df::Highlighting::On);
    // A click on nothing drops it.
    c.handle(InputEvent::mouse_down({100.5, 90.5}));
    c.handle(InputEvent::mouse_up({100.5, 90.5}));
    CHECK_FALSE(c.picked());
    CHECK(highlighting(c, 2) == df::Highlighting::Off);
}

TEST_CASE("The highlight of a picked segment survives an update that rebuilds it",
          "[viewer][controller]") {
    Animation animation = two_squares();
    animation.update = [](df::DisplayFile& file, double t) {
        // Double buffering by rename: segment 2 rebuilt in 9, renamed into place.
        file.create_segment(9);
        file.set_fill(df::FillStyle::Solid, df::colors::blue);
        file.bar({120 + t, 20}, {160 + t, 60});
        file.close_segment();
        file.delete_segment(2);
        file.rename_segment(9, 2);
        file.set_detectability(2, df::Detectability::Detectable);
    };
    Controller c(std::move(animation));
    c.draw();
    c.handle(action::Pick{{140.5, 40.5}});
    REQUIRE(c.picked());
    c.seek(3);
    c.draw();
    REQUIRE(c.picked());
    CHECK(c.picked()->segment == 2);
    CHECK(highlighting(c, 2) == df::Highlighting::On);
}

TEST_CASE("The wheel zooms about the pointer: the world point under it stays put",
          "[viewer][controller]") {
    Controller c(two_squares());
    const Point pointer{50.5, 30.5};
    const Point before = c.device_to_world(pointer);
    c.handle(InputEvent::wheel_turn(pointer, 2));
    const df::Box window = *c.view().window;
    CHECK(window.xmax - window.xmin == Approx(200 / 1.5625));
    CHECK(window.ymax - window.ymin == Approx(100 / 1.5625));
    const Point after = c.device_to_world(pointer);
    CHECK(after.x == Approx(before.x));
    CHECK(after.y == Approx(before.y));
    c.handle(InputEvent::character_key('0'));
    CHECK(*c.view().window == df::Box{0, 0, 200, 100});
}

TEST_CASE("A drag pans the window so that the picture follows the pointer",
          "[viewer][controller]") {
    Controller c(two_squares());
    c.handle(InputEvent::wheel_turn({100, 50}, 1)); // zoomed: 1 device pixel = 0.8 world
    const Point grabbed = c.device_to_world({60, 40});
    c.handle(InputEvent::mouse_down({60, 40}));
    c.handle(InputEvent::mouse_move({70, 45}, 1));
    c.handle(InputEvent::mouse_move({80, 50}, 1));
    c.handle(InputEvent::mouse_up({80, 50}));
    CHECK_FALSE(c.picked());
    const Point under = c.device_to_world({80, 50});
    CHECK(under.x == Approx(grabbed.x));
    CHECK(under.y == Approx(grabbed.y));
}

TEST_CASE("A resize gives the frame the new size and keeps the picture's aspect ratio",
          "[viewer][controller]") {
    Controller c(two_squares());
    c.handle(InputEvent::resize(400, 400));
    CHECK(c.frame().width() == 400);
    CHECK(c.frame().height() == 400);
    const df::View view = c.view();
    CHECK(view.width == 400);
    CHECK(view.height == 400);
    // 200x100 scaled by 2 and centred: bands of 100 pixels above and below.
    CHECK(*view.viewport == df::Box{0, 100, 400, 300});
    CHECK(*view.window == df::Box{0, 0, 200, 100});
    const df::Framebuffer& shown = c.draw();
    CHECK(shown.width() == 400);
    CHECK(shown.height() == 400);
    // Device (80, 180) is world (40, 40): inside the red square.
    CHECK(shown.at(80, 399 - 180) == df::colors::red.argb);
}

TEST_CASE("A resize of a scene with its own viewport scales that viewport",
          "[viewer][controller]") {
    Animation animation = two_squares();
    animation.view.viewport = df::Box{10, 10, 110, 60};
    Controller c(std::move(animation));
    c.handle(action::Resize{100, 100});
    // s = min(100/200, 100/100) = 0.5; the 100x50 picture is centred: offset (0, 25).
    CHECK(*c.view().viewport == df::Box{5, 30, 55, 55});
}

TEST_CASE("c switches clipping off and on", "[viewer][controller]") {
    Controller c(two_squares());
    CHECK(c.view().clipping == df::Clipping::On);
    c.handle(InputEvent::character_key('c'));
    CHECK(c.view().clipping == df::Clipping::Off);
    CHECK(c.message() == "clipping off");
    c.handle(InputEvent::character_key('c'));
    CHECK(c.view().clipping == df::Clipping::On);
}

TEST_CASE("s writes the front buffer as a PNG without overwriting earlier ones",
          "[viewer][controller]") {
    namespace fs = std::filesystem;
    const fs::path directory = fs::path(DF_BINARY_DIR) / "viewer_test_screenshots";
    fs::remove_all(directory);
    Controller c(two_squares());
    c.set_screenshot_directory(directory.string());
    const df::Framebuffer shown = c.draw();
    c.handle(InputEvent::character_key('s'));
    REQUIRE(c.last_screenshot());
    CHECK(fs::path(*c.last_screenshot()).filename() == "dfview-0001.png");
    CHECK(df::read_png(*c.last_screenshot()) == shown);
    c.handle(InputEvent::character_key('s'));
    CHECK(fs::path(*c.last_screenshot()).filename() == "dfview-0002.png");
}

TEST_CASE("q, Esc and closing the window request quit", "[viewer][controller]") {
    for (const InputEvent& event :
         {InputEvent::character_key('q'), InputEvent::key_down(Key::Escape), InputEvent::quit()}) {
        Controller c(two_squares());
        c.handle(event);
        CHECK(c.quit_requested());
    }
}

TEST_CASE("The program's event handler sees events first and may take them",
          "[viewer][controller]") {
    Animation animation = two_squares();
    std::vector<Point> world_points;
    animation.on_event = [&](const InputEvent& event, EventContext& context) {
        if (event.is_character('t')) {
            context.file.set_visibility(1, df::Visibility::Invisible);
            return EventResult::Handled;
        }
        if (event.type == InputEvent::Type::MouseDown) {
            world_points.push_back(context.world);
            return EventResult::Handled;
        }
        return EventResult::Ignored;
    };
    Controller c(std::move(animation));
    c.handle(InputEvent::wheel_turn({0, 0}, 1)); // zoom about the origin: world = device / 1.25
    c.handle(InputEvent::character_key('t'));
    CHECK_FALSE(c.overlays().table);
    CHECK(visibility(c, 1) == df::Visibility::Invisible);
    c.handle(InputEvent::character_key('f'));
    CHECK(c.overlays().stats);
    // A press the program took is not a click of the viewer's.
    c.handle(InputEvent::mouse_down({50, 25}));
    c.handle(InputEvent::mouse_up({50, 25}));
    CHECK_FALSE(c.picked());
    REQUIRE(world_points.size() == 1);
    CHECK(world_points[0].x == Approx(40));
    CHECK(world_points[0].y == Approx(20));
}

TEST_CASE("A change the handler makes to a still picture asks for a redraw",
          "[viewer][controller]") {
    Animation animation = two_squares();
    animation.update = nullptr;
    Controller c(std::move(animation));
    c.draw();
    CHECK_FALSE(c.needs_redraw());
    c.file().set_priority(1, 0.5);
    CHECK(c.needs_redraw());
}

TEST_CASE("A status message expires after its lifetime", "[viewer][controller]") {
    Controller c(two_squares());
    c.tick(1'000);
    c.handle(InputEvent::character_key('c'));
    CHECK(c.message() == "clipping off");
    c.tick(1'000 + message_lifetime - 1);
    CHECK(c.message() == "clipping off");
    c.tick(1'000 + message_lifetime);
    CHECK(c.message().empty());
}
