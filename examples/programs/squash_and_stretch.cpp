// A bouncing ball with squash and stretch and slow-in/slow-out (two of the twelve principles
// of animation): the height is a parabola in time per bounce (slow at the top, fast at the
// ground), each bounce lower; on contact the ball squashes, in flight it stretches along its
// speed; it crosses the frame with ease-in-out. Its shadow shrinks as it rises.
#include <df/viewer.hpp>

#include <algorithm>
#include <cmath>

namespace {

using df::Point;
using df::Transform2D;
using df::viewer::Ease;
using df::viewer::Track;

constexpr double width = 800;
constexpr double height = 450;
constexpr double ground = 70;
constexpr double radius = 30;
constexpr double loop_seconds = 5;

enum : df::SegmentName { floor_segment = 1, shadow = 2, ball = 3 };

void build(df::DisplayFile& file) {
    file.create_segment(floor_segment);
    file.set_fill(df::FillStyle::Hatch, df::colors::dark_gray);
    file.bar({0, 0}, {width, ground});
    file.set_color(df::colors::light_gray);
    file.move({0, ground});
    file.line({width, ground});
    file.text({12, height - 12}, "squash and stretch, slow in and slow out");
    file.close_segment();

    // Both drawn with the contact point at the origin; transformations place them.
    file.create_segment(shadow);
    file.set_fill(df::FillStyle::Solid, df::Color::rgba(0, 0, 0, 140));
    file.fill_ellipse({0, 0}, radius, 6);
    file.close_segment();

    file.create_segment(ball);
    file.set_fill(df::FillStyle::Solid, df::colors::light_red);
    file.fill_circle({0, radius}, radius);
    file.set_color(df::colors::white);
    file.set_line_width(2);
    file.arc({0, radius}, radius - 8, 100, 160); // a highlight, to see the squash
    file.close_segment();
    file.set_priority(shadow, 0.2);
    file.set_priority(ball, 0.5);
    file.set_detectability(ball, df::Detectability::Detectable);
}

struct Bounce {
    double start;  // seconds
    double length; // seconds in the air
    double peak;   // height of the top
};

constexpr Bounce bounces[] = {
    {0.0, 1.1, 300}, {1.2, 0.9, 200}, {2.2, 0.7, 120}, {3.0, 0.5, 60}, {3.6, 0.35, 25}};
constexpr double contact = 0.1; // seconds on the ground between bounces

void update(df::DisplayFile& file, double t) {
    static const Track<double> across = Track<double>{}.key(0.0, 90).key(4.2, 700, Ease::InOut);
    double h = 0.0;
    double speed = 0.0; // |dh/dt| relative to the bounce's largest
    bool squashed =
        t >= bounces[std::size(bounces) - 1].start + bounces[std::size(bounces) - 1].length;
    for (const Bounce& b : bounces) {
        const double u = (t - b.start) / b.length;
        if (u >= 0.0 && u < 1.0) {
            h = b.peak * 4 * u * (1 - u); // slow at the top (u = ½), fast near the ground
            speed = std::abs(1 - 2 * u);
            squashed = false;
            break;
        }
        if (t >= b.start + b.length && t < b.start + b.length + contact) {
            squashed = true;
        }
    }
    double sx = 1.0 - 0.12 * speed;
    double sy = 1.0 + 0.22 * speed;
    if (squashed) {
        sx = 1.25;
        sy = 0.75;
    }
    const double x = across.at(t);
    file.set_transform(
        ball, Transform2D::scale_about(sx, sy, {0, 0}).then(Transform2D::translate(x, ground + h)));
    const double shrink = std::clamp(1.0 - h / 400.0, 0.3, 1.0);
    file.set_transform(
        shadow, Transform2D::scale(shrink * sx, shrink).then(Transform2D::translate(x, ground)));
}

} // namespace

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "bouncing ball";
    animation.view.width = static_cast<int>(width);
    animation.view.height = static_cast<int>(height);
    animation.view.background = df::Color::rgb(40, 44, 60);
    animation.duration = loop_seconds;
    build(animation.file);
    update(animation.file, 0.0);
    animation.update = update;
    return df::viewer::run(argc, argv, std::move(animation),
                           "A bouncing ball with squash and stretch and slow-in/slow-out.");
}
