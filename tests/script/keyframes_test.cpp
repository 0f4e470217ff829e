// Keyframe tracks (linear and ease-in-out interpolation of the ops' numbers, holding outside the
// keyframes, jumps), visibility steps, the Timeline, and a Scene's frames and times.
#include "script_checks.hpp"

#include <df/keyframes.hpp>

#include <cmath>

using df::Ease;
using df::TransformOp;

namespace {

double x_of(const df::KeyframeTrack& track, double t) {
    return track.ops_at(t).at(0).values[0];
}

} // namespace

TEST_CASE("Ease: linear is the identity, inout is smoothstep, both clamp to [0, 1]") {
    for (double u : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0}) {
        CAPTURE(u);
        CHECK(df::ease_fraction(Ease::Linear, u) == u);
        CHECK(df::ease_fraction(Ease::InOut, u) == Approx(3 * u * u - 2 * u * u * u));
    }
    CHECK(df::ease_fraction(Ease::InOut, 0.5) == 0.5);
    CHECK(df::ease_fraction(Ease::InOut, -1) == 0.0);
    CHECK(df::ease_fraction(Ease::Linear, 2) == 1.0);
    // Slow in and slow out: less than linear in the first half, more in the second.
    CHECK(df::ease_fraction(Ease::InOut, 0.2) < 0.2);
    CHECK(df::ease_fraction(Ease::InOut, 0.8) > 0.8);
}

TEST_CASE("A track interpolates between keyframes and holds the nearest outside them") {
    df::KeyframeTrack track;
    track.add(1.0, {TransformOp::translate(10, 0)});
    track.add(3.0, {TransformOp::translate(30, -20)});
    CHECK(x_of(track, 0.0) == 10.0);
    CHECK(x_of(track, 1.0) == 10.0);
    CHECK(x_of(track, 2.0) == 20.0);
    CHECK(track.ops_at(2.0)[0].values[1] == -10.0);
    CHECK(x_of(track, 3.0) == 30.0);
    CHECK(x_of(track, 99.0) == 30.0);
    CHECK(track.at(2.0) == df::Transform2D::translate(20, -10));
    CHECK(track.start_time() == 1.0);
    CHECK(track.end_time() == 3.0);
}

TEST_CASE("The later keyframe's ease times the motion towards it") {
    df::KeyframeTrack track;
    track.add(0.0, {TransformOp::translate(0, 0)});
    track.add(1.0, {TransformOp::translate(100, 0)}, Ease::InOut);
    track.add(2.0, {TransformOp::translate(200, 0)}, Ease::Linear);
    CHECK(x_of(track, 0.25) == Approx(100 * df::ease_fraction(Ease::InOut, 0.25)));
    CHECK(x_of(track, 0.5) == Approx(50));
    CHECK(x_of(track, 1.25) == Approx(125));
}

TEST_CASE("Angles, scale factors, fixed points, shear and matrix entries are interpolated") {
    df::KeyframeTrack track;
    track.add(0, {TransformOp::rotate(0, {10, 10}), TransformOp::scale(1, 1),
                  TransformOp::shear(0, 0), TransformOp::matrix(1, 0, 0, 0, 1, 0)});
    track.add(2, {TransformOp::rotate(720, {20, 10}), TransformOp::scale(3, 0.5),
                  TransformOp::shear(1, 0.5, {2, 2}), TransformOp::matrix(3, 0, 4, 0, 1, 0)});
    const auto ops = track.ops_at(0.5);
    CHECK(ops[0] == TransformOp::rotate(180, {12.5, 10}));
    CHECK(ops[1] == TransformOp::scale(1.5, 0.875));
    CHECK(ops[2] == TransformOp::shear(0.25, 0.125, {0.5, 0.5}));
    CHECK(ops[3] == TransformOp::matrix(1.5, 0, 1, 0, 1, 0));
    // Two full turns: half way is one full turn, the identity rotation about the pivot.
    const std::vector<TransformOp> at_one = track.ops_at(1.0);
    const df::Point p = at_one[0].transform().apply({30, 10});
    CHECK(p.x == Approx(30));
    CHECK(p.y == Approx(10).margin(1e-9));
}

TEST_CASE("A reflect line steps instead of being interpolated") {
    df::KeyframeTrack track;
    track.add(0, {TransformOp::reflect_line(1, 0, 0)});
    track.add(1, {TransformOp::reflect_line(-1, 0, 5)});
    CHECK(track.ops_at(0.5)[0] == TransformOp::reflect_line(1, 0, 0));
    CHECK(track.ops_at(1.0)[0] == TransformOp::reflect_line(-1, 0, 5));
}

TEST_CASE("Keyframes at the same time make a jump; their ops need not match") {
    df::KeyframeTrack track;
    track.add(0, {TransformOp::translate(0, 0)});
    track.add(1, {TransformOp::translate(10, 0)});
    track.add(1, {TransformOp::rotate(90)});
    track.add(2, {TransformOp::rotate(180)});
    CHECK(x_of(track, 0.5) == 5.0);
    CHECK(track.ops_at(1.0)[0] == TransformOp::rotate(90));
    CHECK(track.ops_at(1.5)[0] == TransformOp::rotate(135));
}

TEST_CASE("Adding keyframes out of order sorts them; a mismatch is refused unchanged") {
    df::KeyframeTrack track;
    track.add(2, {TransformOp::translate(20, 0)});
    track.add(0, {TransformOp::translate(0, 0)});
    CHECK(x_of(track, 1) == 10.0);
    const df::KeyframeTrack before = track;
    CHECK_THROWS_AS(track.add(1, {TransformOp::rotate(3)}), df::Error);
    CHECK_THROWS_AS(track.add(1, {TransformOp::translate(1, 1), TransformOp::rotate(3)}),
                    df::Error);
    CHECK_THROWS_AS(track.add(std::nan(""), {TransformOp::translate(1, 1)}), df::Error);
    CHECK_THROWS_AS(track.add(5, {TransformOp::translate(INFINITY, 1)}), df::Error);
    CHECK(track == before);
}

TEST_CASE("Visibility switches at its times; before the first the segment keeps its own") {
    df::VisibilityTrack track;
    track.add(2, df::Visibility::Visible);
    track.add(1, df::Visibility::Invisible);
    CHECK(!track.at(0.5));
    CHECK(track.at(1) == df::Visibility::Invisible);
    CHECK(track.at(1.99) == df::Visibility::Invisible);
    CHECK(track.at(2) == df::Visibility::Visible);
    CHECK(track.at(100) == df::Visibility::Visible);
}

TEST_CASE("Timeline::apply sets the tracked segments that exist and skips the others") {
    df::Timeline timeline;
    timeline.add_key(1, 0, {TransformOp::translate(0, 0)});
    timeline.add_key(1, 1, {TransformOp::translate(10, 0)});
    timeline.add_key(5, 0, {TransformOp::rotate(90)});
    timeline.add_visibility(1, 0.5, df::Visibility::Invisible);
    CHECK_THROWS_AS(timeline.add_key(0, 0, {}), df::Error);
    CHECK(timeline.end_time() == 1.0);
    df::DisplayFile file;
    file.create_segment(1);
    file.close_segment();
    timeline.apply(0.25, file);
    CHECK(file.segment(1)->attributes.transform == df::Transform2D::translate(2.5, 0));
    CHECK(file.segment(1)->attributes.visibility == df::Visibility::Visible);
    timeline.apply(0.75, file);
    CHECK(file.segment(1)->attributes.transform == df::Transform2D::translate(7.5, 0));
    CHECK(file.segment(1)->attributes.visibility == df::Visibility::Invisible);
    CHECK(!file.contains(5));
}

TEST_CASE("format_ops writes ops that read back the same") {
    const std::vector<TransformOp> ops{TransformOp::identity(),
                                       TransformOp::translate(1, -0.5),
                                       TransformOp::scale(2, 3),
                                       TransformOp::scale(2, 3, {1, 0}),
                                       TransformOp::rotate(45),
                                       TransformOp::rotate(45, {0, 7}),
                                       TransformOp::reflect_x(),
                                       TransformOp::reflect_y(),
                                       TransformOp::reflect_origin(),
                                       TransformOp::reflect_diagonal(),
                                       TransformOp::reflect_line(1, 2, 3),
                                       TransformOp::shear(0.5, 0),
                                       TransformOp::shear(0.5, 0, {0, 2}),
                                       TransformOp::matrix(1, 2, 3, 4, 5, 6)};
    const std::string text = df::format_ops(ops);
    CHECK(text == "identity translate 1 -0.5 scale 2 3 scale 2 3 about 1 0 rotate 45 rotate 45 "
                  "about 0 7 reflect x reflect y reflect origin reflect diagonal reflect line 1 "
                  "2 3 shear 0.5 0 shear 0.5 0 ref 0 2 matrix 1 2 3 4 5 6");
    const df::Scene scene = df_test::load_body("create 1\nclose\nkey 1 0 " + text + "\n");
    CHECK(scene.timeline.transform_tracks().at(1).keys()[0].ops == ops);
}

TEST_CASE("A keyframed scene: duration, frame count and times, state at a time, final state") {
    const df::Scene scene = df_test::load_body(
        "create 1\ncircle 0 0 5\nclose\nfps 10\nkey 1 0 translate 0 0\nkey 1 2 translate 40 0\n");
    CHECK(scene.animated());
    CHECK(scene.duration() == 2.0);
    CHECK(scene.frame_count() == 21); // 0, 0.1, … 2.0
    CHECK(scene.frame_time(20) == 2.0);
    CHECK(scene.state_at(1.0).segment(1)->attributes.transform ==
          df::Transform2D::translate(20, 0));
    CHECK(scene.final_state().segment(1)->attributes.transform ==
          df::Transform2D::translate(40, 0));
    // The scene's own file is the script's state, keyframes not applied.
    CHECK(scene.file.segment(1)->attributes.transform.is_identity());
    std::vector<double> xs;
    scene.for_each_frame([&](const df::FrameView& frame) {
        CHECK(frame.count == 21);
        CHECK(frame.time == scene.frame_time(frame.index));
        xs.push_back(frame.file.segment(1)->attributes.transform.c());
    });
    REQUIRE(xs.size() == 21);
    CHECK(xs[5] == Approx(10));
    CHECK(xs[20] == 40);
    // `duration` overrides the keyframes' end.
    CHECK(df_test::load_body("create 1\nclose\nkey 1 1 identity\nduration 0.5\n").frame_count() ==
          16);
}

TEST_CASE("A frame sequence replays the display file as it stood at each frame") {
    const df::Scene scene = df_test::load_body(
        "size 100 100\ncreate 1\nclose\nframe\npoint 1 1\nframe\nnewframe\npoint 2 2\n"
        "size 50 50\nframe\npoint 3 3\n");
    CHECK(scene.frame_count() == 3);
    std::vector<std::size_t> sizes;
    std::vector<int> widths;
    scene.for_each_frame([&](const df::FrameView& frame) {
        sizes.push_back(frame.file.instructions().size());
        widths.push_back(frame.view.width);
        CHECK(frame.time == frame.index / 30.0);
    });
    CHECK(sizes == std::vector<std::size_t>{0, 1, 1});
    CHECK(widths == std::vector<int>{100, 100, 50});
    // The final state holds what follows the last frame too.
    CHECK(scene.file.instructions().size() == 2);
    CHECK(scene.state_at(0.0).instructions().empty());
    CHECK(scene.state_at(1.5 / 30).instructions().size() == 1);
    CHECK(scene.state_at(99).instructions().size() == 1);
    CHECK(scene.duration() == Approx(2.0 / 30));
}

TEST_CASE("Keyframes apply to the frames of a frame sequence at their times") {
    const df::Scene scene = df_test::load_body("fps 1\ncreate 1\nclose\nkey 1 0 translate 0 0\n"
                                               "key 1 2 translate 20 0\nframe\nframe\nframe\n");
    std::vector<double> xs;
    scene.for_each_frame([&](const df::FrameView& frame) {
        xs.push_back(frame.file.segment(1)->attributes.transform.c());
    });
    CHECK(xs == std::vector<double>{0, 10, 20});
}

TEST_CASE("A static scene has one frame, its final state") {
    const df::Scene scene = df_test::load_body("create 1\npoint 1 1\nclose\n");
    CHECK(!scene.animated());
    CHECK(scene.frame_count() == 1);
    int calls = 0;
    scene.for_each_frame([&](const df::FrameView& frame) {
        ++calls;
        CHECK(frame.file == scene.file);
    });
    CHECK(calls == 1);
}
