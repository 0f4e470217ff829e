// The built-in demo: a small landscape whose segments show what the display file does.
#include <df/viewer/demo.hpp>

#include <df/viewer/keyframes.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace df::viewer {

namespace {

constexpr SegmentName scenery = 1;
constexpr SegmentName sun = 2;
constexpr SegmentName tower = 3;
constexpr SegmentName blades = 4;
constexpr SegmentName red_card = 5;
constexpr SegmentName blue_card = 6;
constexpr SegmentName lamp = 7;
constexpr SegmentName wave = 8;
constexpr SegmentName ball = 9;
constexpr SegmentName spare = 99; // where the next wave is built

constexpr Point hub{640, 330};
constexpr Point ball_rest{470, 120}; // the ball's lowest point when it touches the ground
constexpr double ball_radius = 22;
constexpr double ground = 120;

void build_scenery(DisplayFile& file) {
    file.create_segment(scenery);
    file.set_fill(FillStyle::Solid, Color::rgb(34, 110, 52));
    file.bar({0, 0}, {800, ground});
    file.set_fill(FillStyle::Solid, Color::rgb(46, 140, 64));
    const std::array<Point, 6> hills{
        {{0, ground}, {0, 170}, {150, 210}, {330, 150}, {520, 190}, {800, ground}}};
    file.polygon(hills);
    // The lamp post; its light is segment 7.
    file.set_fill(FillStyle::Solid, colors::dark_gray);
    file.bar({357, ground}, {363, 250});
    file.set_color(colors::white);
    file.text({16, 588},
              "displayfile: one display file, nine segments   (press ? for the controls)");
    file.set_color(colors::light_gray);
    file.text({16, 572},
              "2 sun: rotate + keyframed path, ease in-out    4 blades: rotate about the hub");
    file.text({16, 560},
              "5 6 cards: priorities swap every 2 s           7 lamp: visibility switching");
    file.text({16, 548},
              "8 wave: rebuilt each frame, double buffering by rename   9 ball: squash, stretch");
    file.close_segment();
}

void build_sun(DisplayFile& file) {
    // Drawn about the origin; the image transformation puts it in the sky.
    file.create_segment(sun);
    file.set_color(colors::yellow);
    file.set_line_width(3);
    for (int k = 0; k < 12; ++k) {
        const double a = k * std::numbers::pi / 6.0;
        file.move({40 * std::cos(a), 40 * std::sin(a)});
        file.line({58 * std::cos(a), 58 * std::sin(a)});
    }
    file.set_fill(FillStyle::Solid, colors::yellow);
    file.fill_circle({0, 0}, 32);
    file.close_segment();
}

void build_windmill(DisplayFile& file) {
    file.create_segment(tower);
    file.set_color(colors::light_gray);
    file.set_fill(FillStyle::Solid, Color::rgb(150, 120, 90));
    const std::array<Point, 4> body{{{610, ground}, {670, ground}, {652, hub.y}, {628, hub.y}}};
    file.polygon(body);
    file.close_segment();

    file.create_segment(blades);
    file.set_color(colors::white);
    file.set_fill(FillStyle::Solid, Color::rgb(235, 235, 220));
    for (int k = 0; k < 4; ++k) {
        const double a = k * std::numbers::pi / 2.0;
        const double c = std::cos(a);
        const double s = std::sin(a);
        auto at = [&](double along, double across) {
            return Point{hub.x + along * c - across * s, hub.y + along * s + across * c};
        };
        const std::array<Point, 4> blade{{at(12, -4), at(110, -14), at(110, 14), at(12, 4)}};
        file.polygon(blade);
    }
    file.set_fill(FillStyle::Solid, colors::dark_gray);
    file.fill_circle(hub, 8);
    file.close_segment();
}

void build_cards(DisplayFile& file) {
    file.create_segment(red_card);
    file.set_fill(FillStyle::Solid, colors::light_red);
    file.bar({60, 200}, {200, 300});
    file.set_color(colors::black);
    file.text({72, 290}, "segment 5");
    file.close_segment();

    file.create_segment(blue_card);
    file.set_fill(FillStyle::Solid, colors::light_blue);
    file.bar({130, 150}, {270, 250});
    file.set_color(colors::black);
    file.text({142, 168}, "segment 6");
    file.close_segment();
}

void build_lamp(DisplayFile& file) {
    file.create_segment(lamp);
    file.set_color(colors::yellow);
    file.set_fill(FillStyle::Solid, Color::rgb(255, 240, 150));
    file.fill_circle({360, 262}, 14);
    file.set_marker(MarkerType::Star);
    file.mark({360, 262});
    file.close_segment();
}

void build_ball(DisplayFile& file) {
    // Resting on the ground; the transformation lifts, squashes and stretches it.
    file.create_segment(ball);
    file.set_fill(FillStyle::Solid, colors::light_magenta);
    file.fill_circle({ball_rest.x, ball_rest.y + ball_radius}, ball_radius);
    file.set_color(colors::white);
    file.set_line_width(3);
    file.arc({ball_rest.x, ball_rest.y + ball_radius}, ball_radius - 7, 100, 160);
    file.close_segment();
}

// The wave of time t built in the spare segment, which then replaces segment 8: the old
// picture stays whole until the new one is complete.
void rebuild_wave(DisplayFile& file, double t) {
    std::vector<Point> points;
    for (int x = 0; x <= 800; x += 8) {
        const double phase = x / 45.0 - 3.0 * t;
        points.push_back(
            {static_cast<double>(x), 60 + 14 * std::sin(phase) + 5 * std::sin(2.3 * phase)});
    }
    file.create_segment(spare);
    file.set_color(colors::light_cyan);
    file.set_line_width(2);
    file.polyline(points);
    file.close_segment();
    if (file.contains(wave)) {
        file.delete_segment(wave);
    }
    file.rename_segment(spare, wave);
    file.set_priority(wave, 0.3);
    file.set_detectability(wave, Detectability::Detectable);
}

Track<Point> sun_path() {
    Track<Point> path;
    path.key(0.0, {110, 430}).key(4.0, {400, 500}, Ease::InOut).key(8.0, {110, 430}, Ease::InOut);
    return path;
}

void update_demo(DisplayFile& file, double t) {
    static const Track<Point> path = sun_path();
    const Point at = path.at(t);
    file.set_transform(sun, Transform2D::rotate(20.0 * t).then(Transform2D::translate(at.x, at.y)));
    file.set_transform(blades, Transform2D::rotate_about(-45.0 * t, hub));

    const bool red_on_top = static_cast<long long>(std::floor(t / 2.0)) % 2 == 0;
    file.set_priority(red_card, red_on_top ? 0.6 : 0.5);
    file.set_priority(blue_card, red_on_top ? 0.5 : 0.6);

    file.set_visibility(lamp,
                        std::fmod(t, 1.0) < 0.5 ? Visibility::Visible : Visibility::Invisible);

    rebuild_wave(file, t);

    // One bounce a second: 0.1 s on the ground, squashed; then a parabola in time (slow at
    // the top, fast near the ground), stretched along the motion while it moves fast.
    const double u = std::fmod(t, 1.0);
    double height = 0.0;
    double sx = 1.3;
    double sy = 0.7;
    if (u >= 0.1) {
        const double v = (u - 0.1) / 0.9;
        height = 230 * 4 * v * (1 - v);
        const double speed = std::abs(1 - 2 * v); // 1 at the ground, 0 at the top
        sx = 1.0 - 0.15 * speed;
        sy = 1.0 + 0.25 * speed;
    }
    file.set_transform(
        ball, Transform2D::scale_about(sx, sy, ball_rest).then(Transform2D::translate(0, height)));
}

} // namespace

Animation make_demo() {
    Animation demo;
    demo.title = "dfview: built-in demo";
    demo.view.width = 800;
    demo.view.height = 600;
    demo.view.background = Color::rgb(22, 28, 64);
    demo.fps = 30.0;
    demo.duration = 8.0;
    DisplayFile& file = demo.file;
    build_scenery(file);
    build_sun(file);
    build_windmill(file);
    build_cards(file);
    build_lamp(file);
    build_ball(file);
    file.set_priority(sun, 0.1);
    file.set_priority(tower, 0.2);
    file.set_priority(blades, 0.25);
    file.set_priority(lamp, 0.4);
    file.set_priority(ball, 0.7);
    for (SegmentName name : {sun, tower, blades, red_card, blue_card, lamp, ball}) {
        file.set_detectability(name, Detectability::Detectable);
    }
    update_demo(file, 0.0);
    demo.update = update_demo;
    return demo;
}

} // namespace df::viewer
