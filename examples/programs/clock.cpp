// A clock with moving hands: the face is built once; each hand is a segment drawn pointing to
// 12 and rotated about the centre by its image transformation. The second hand ticks with a
// short ease-in-out step; the digital read-out is rebuilt each second by rename.
#include <df/viewer.hpp>

#include <cmath>
#include <fmt/core.h>
#include <numbers>

namespace {

using df::Point;
using df::Transform2D;

constexpr Point centre{250, 250};
constexpr double face_radius = 200;
constexpr double start_seconds = 10 * 3600 + 9 * 60 + 30; // the clock starts at 10:09:30

enum : df::SegmentName {
    face = 1,
    hour_hand = 2,
    minute_hand = 3,
    second_hand = 4,
    readout = 5,
    spare = 9
};

void hand(df::DisplayFile& file, df::SegmentName name, double length, double tail,
          std::uint32_t width, df::Color color) {
    file.create_segment(name);
    file.set_color(color);
    file.set_line_width(width);
    file.move({centre.x, centre.y - tail});
    file.line({centre.x, centre.y + length});
    file.close_segment();
    file.set_detectability(name, df::Detectability::Detectable);
}

void build(df::DisplayFile& file) {
    file.create_segment(face);
    file.set_fill(df::FillStyle::Solid, df::Color::rgb(245, 240, 225));
    file.fill_circle(centre, face_radius);
    file.set_color(df::colors::dark_gray);
    file.set_line_width(4);
    file.circle(centre, face_radius);
    for (int k = 0; k < 60; ++k) {
        const double a = k * std::numbers::pi / 30.0;
        const double inner = k % 5 == 0 ? face_radius - 24 : face_radius - 10;
        file.set_line_width(k % 5 == 0 ? 3 : 1);
        file.move({centre.x + inner * std::sin(a), centre.y + inner * std::cos(a)});
        file.line({centre.x + (face_radius - 4) * std::sin(a),
                   centre.y + (face_radius - 4) * std::cos(a)});
    }
    file.set_color(df::colors::black);
    file.set_text_size(2);
    for (int h = 1; h <= 12; ++h) {
        const double a = h * std::numbers::pi / 6.0;
        const std::string label = std::to_string(h);
        const double half = 8.0 * static_cast<double>(label.size()); // 16 px cells at size 2
        file.text({centre.x + 150 * std::sin(a) - half, centre.y + 150 * std::cos(a) + 8}, label);
    }
    file.close_segment();

    hand(file, hour_hand, 105, 15, 8, df::colors::black);
    hand(file, minute_hand, 160, 20, 5, df::colors::dark_gray);
    hand(file, second_hand, 175, 35, 2, df::colors::red);
    file.set_priority(hour_hand, 0.3);
    file.set_priority(minute_hand, 0.4);
    file.set_priority(second_hand, 0.5);
}

void rebuild_readout(df::DisplayFile& file, long long seconds) {
    file.create_segment(spare);
    file.set_color(df::colors::light_green);
    file.set_text_size(2);
    file.text({centre.x - 64, 30}, fmt::format("{:02}:{:02}:{:02}", (seconds / 3600) % 24,
                                               (seconds / 60) % 60, seconds % 60));
    file.close_segment();
    if (file.contains(readout)) {
        file.delete_segment(readout);
    }
    file.rename_segment(spare, readout);
}

void update(df::DisplayFile& file, double t) {
    const double now = start_seconds + t;
    const double whole = std::floor(now);
    // The second hand jumps to the next second in the first 0.15 s of it, easing in and out.
    const double step = df::viewer::eased(df::viewer::Ease::InOut, (now - whole) / 0.15);
    const double seconds = std::fmod(whole, 60.0) + step;
    const double minutes = std::fmod(now / 60.0, 60.0);
    const double hours = std::fmod(now / 3600.0, 12.0);
    // Clockwise is a negative angle.
    file.set_transform(second_hand, Transform2D::rotate_about(-6.0 * seconds, centre));
    file.set_transform(minute_hand, Transform2D::rotate_about(-6.0 * minutes, centre));
    file.set_transform(hour_hand, Transform2D::rotate_about(-30.0 * hours, centre));
    rebuild_readout(file, static_cast<long long>(whole));
}

} // namespace

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "clock";
    animation.view.width = 500;
    animation.view.height = 500;
    animation.view.background = df::Color::rgb(30, 34, 44);
    build(animation.file);
    update(animation.file, 0.0);
    animation.update = update;
    return df::viewer::run(argc, argv, std::move(animation), "A clock with moving hands.");
}
