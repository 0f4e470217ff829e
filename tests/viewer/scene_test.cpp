// animation_from_scene: a .dfs scene plays, steps and loops through the viewer like any
// animation, each frame the scene's own state at that frame's time.
#include <df/viewer/controller.hpp>
#include <df/viewer/scene.hpp>

#include <df/interpreter.hpp>

#include <catch2/catch.hpp>

using namespace df::viewer;

namespace {

constexpr const char* frame_script = R"(dfs 1
size 40 30
fps 4
create 1
bar 2 2 10 10
close
frame
transform 1 translate 10 0
frame
transform 1 translate 20 0
frame
)";

constexpr const char* key_script = R"(dfs 1
size 40 30
fps 10
create 1
bar 0 0 5 5
close
key 1 0 translate 0 0
key 1 1 translate 30 20
)";

df::Framebuffer rendered(const df::DisplayFile& file, const df::View& view) {
    df::Framebuffer target;
    df::render(file, view, target);
    return target;
}

} // namespace

TEST_CASE("A frame sequence loops over its frames at its fps", "[viewer][scene]") {
    const df::Scene scene = df::load_scene(frame_script, "frames.dfs");
    Controller c(animation_from_scene(scene, "frames"));
    CHECK(c.playback() == Playback::Playing);
    REQUIRE(c.loop_frames() == 3);
    CHECK(c.animation().fps == 4.0);
    for (std::int64_t k : {0, 1, 2, 1, 0, 2}) { // in any order: ← works for frame sequences
        CAPTURE(k);
        c.seek(k);
        CHECK(c.draw() ==
              rendered(scene.state_at(scene.frame_time(static_cast<std::size_t>(k))), scene.view));
    }
    c.seek(3);
    CHECK(c.frame_index() == 0);
}

TEST_CASE("A keyframed scene plays its frames up to and including the duration",
          "[viewer][scene]") {
    const df::Scene scene = df::load_scene(key_script, "keys.dfs");
    Controller c(animation_from_scene(scene, "keys"));
    REQUIRE(c.loop_frames() == static_cast<std::int64_t>(scene.frame_count()));
    CHECK(c.loop_frames() == 11);
    c.seek(10);
    c.draw();
    CHECK(c.file().segment(1)->attributes.transform == df::Transform2D::translate(30, 20));
    c.seek(5);
    c.draw();
    CHECK(c.file().segment(1)->attributes.transform == df::Transform2D::translate(15, 10));
}

TEST_CASE("A still scene is its final display file, paused", "[viewer][scene]") {
    const df::Scene scene = df::load_scene("dfs 1\nsize 20 10\ncreate 1\nbar 1 1 5 5\nclose\n");
    Controller c(animation_from_scene(scene, "still"));
    CHECK(c.playback() == Playback::Paused);
    CHECK(c.file() == scene.file);
    CHECK(c.view().width == 20);
    CHECK(c.draw() == rendered(scene.file, scene.view));
}

TEST_CASE("The user's visibility choice holds over a scene's keyvisible", "[viewer][scene]") {
    const df::Scene scene = df::load_scene("dfs 1\nsize 20 10\nfps 10\ncreate 1\nbar 1 1 5 5\n"
                                           "close\nkeyvisible 1 0 on\nkeyvisible 1 1 on\n");
    Controller c(animation_from_scene(scene, "blink"));
    c.handle(InputEvent::character_key('1'));
    for (std::int64_t k = 0; k < 5; ++k) {
        c.seek(k);
        c.draw();
        CHECK(c.file().segment(1)->attributes.visibility == df::Visibility::Invisible);
    }
}
