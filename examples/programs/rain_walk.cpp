// A man walking in the rain with an umbrella (the seeds' animation exercise): the man, his legs
// and the umbrella are segments moved by image transformations; the rain is rebuilt every
// frame by double buffering by rename, leaving out the drops the umbrella shelters.
#include <df/viewer.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace {

using df::Point;
using df::Transform2D;

constexpr double width = 800;
constexpr double height = 500;
constexpr double ground = 80;
constexpr double walk_speed = 70; // pixels per second
constexpr double loop_seconds = 13;
constexpr Point hip{0, ground + 60}; // the man is drawn at x = 0 and moved by his transform
constexpr double canopy_radius = 62;
constexpr Point canopy_centre{18, ground + 175};

enum : df::SegmentName {
    scenery = 1,
    body = 2,
    left_leg = 3,
    right_leg = 4,
    umbrella = 5,
    rain = 6,
    spare = 9
};

// He enters on the left and leaves on the right once a loop; at t = 0 he is on his way.
double man_x(double t) {
    return -60 + walk_speed * df::viewer::looped(t + 3, loop_seconds);
}

void build(df::DisplayFile& file) {
    file.create_segment(scenery);
    file.set_fill(df::FillStyle::Solid, df::Color::rgb(60, 64, 70));
    file.bar({0, 0}, {width, ground});
    file.set_color(df::colors::dark_gray);
    for (double x = 20; x < width; x += 110) { // puddles
        file.ellipse({x, ground / 2}, 30, 5);
    }
    file.set_color(df::colors::light_gray);
    file.text({12, height - 12}, "a man walking in the rain with an umbrella");
    file.close_segment();

    file.create_segment(body);
    file.set_color(df::colors::white);
    file.set_line_width(3);
    file.circle({0, hip.y + 78}, 12); // head
    file.move(hip);
    file.line({0, hip.y + 64}); // trunk
    file.move({0, hip.y + 52});
    file.line({14, hip.y + 40}); // arm to the handle
    file.line({18, hip.y + 55});
    file.move({0, hip.y + 52});
    file.line({-14, hip.y + 22}); // the free arm
    file.close_segment();

    for (df::SegmentName leg : {left_leg, right_leg}) {
        file.create_segment(leg);
        file.set_color(df::colors::white);
        file.set_line_width(3);
        file.move(hip);
        file.line({0, ground + 28});
        file.line({6, ground});
        file.close_segment();
    }

    file.create_segment(umbrella);
    file.set_color(df::colors::light_red);
    file.set_fill(df::FillStyle::Solid, df::colors::red);
    file.pie_slice(canopy_centre, canopy_radius, 0, 180);
    file.set_color(df::colors::light_gray);
    file.set_line_width(2);
    file.move({canopy_centre.x, canopy_centre.y + 8});
    file.line({18, hip.y + 55}); // the shaft down to his hand
    file.arc({24, hip.y + 55}, 6, 180, 360);
    file.close_segment();

    file.set_priority(left_leg, 0.4);
    file.set_priority(body, 0.5);
    file.set_priority(right_leg, 0.6);
    file.set_priority(umbrella, 0.7);
    for (df::SegmentName name : {body, left_leg, right_leg, umbrella}) {
        file.set_detectability(name, df::Detectability::Detectable);
    }
}

// A drop's fixed x and phase from its index (a small integer hash: the same rain every run).
double hashed(std::uint32_t i, std::uint32_t salt) {
    std::uint32_t h = i * 2654435761u + salt * 40503u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return static_cast<double>(h % 10000u) / 10000.0;
}

void rebuild_rain(df::DisplayFile& file, double t) {
    const double x = man_x(t);
    const double left = x + canopy_centre.x - canopy_radius;
    const double right = x + canopy_centre.x + canopy_radius;
    file.create_segment(spare);
    file.set_color(df::Color::rgb(150, 170, 230));
    for (std::uint32_t i = 0; i < 220; ++i) {
        const double drop_x = hashed(i, 1) * (width + 100);
        const double fall = std::fmod(hashed(i, 2) * height + 420 * t, height - ground + 20);
        const double top = height - fall;
        const Point a{drop_x, top};
        const Point b{drop_x - 4, top - 14};
        if (b.y < ground) {
            continue;
        }
        if (drop_x > left && drop_x < right && top < canopy_centre.y + 4) {
            continue; // sheltered by the umbrella
        }
        file.move(a);
        file.line(b);
    }
    file.close_segment();
    if (file.contains(rain)) {
        file.delete_segment(rain);
    }
    file.rename_segment(spare, rain);
    file.set_priority(rain, 0.2);
}

void update(df::DisplayFile& file, double t) {
    const Transform2D walk = Transform2D::translate(man_x(t), 0);
    const double swing = 28.0 * std::sin(2.0 * std::numbers::pi * 1.2 * t);
    // A slight bob: the hip is highest when the legs pass each other.
    const Transform2D bob =
        Transform2D::translate(0, 3.0 * std::abs(std::cos(2.0 * std::numbers::pi * 1.2 * t)));
    file.set_transform(body, bob.then(walk));
    file.set_transform(umbrella, bob.then(walk));
    file.set_transform(left_leg, Transform2D::rotate_about(swing, hip).then(walk));
    file.set_transform(right_leg, Transform2D::rotate_about(-swing, hip).then(walk));
    rebuild_rain(file, t);
}

} // namespace

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "rain walk";
    animation.view.width = static_cast<int>(width);
    animation.view.height = static_cast<int>(height);
    animation.view.background = df::Color::rgb(28, 32, 48);
    animation.duration = loop_seconds;
    build(animation.file);
    update(animation.file, 0.0);
    animation.update = update;
    return df::viewer::run(argc, argv, std::move(animation),
                           "A man walking in the rain with an umbrella.");
}
