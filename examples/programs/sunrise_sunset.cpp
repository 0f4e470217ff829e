// Sunrise and sunset: the sun follows an arc across the sky while the sky's colour is
// keyframed through night, dawn, day and dusk (the sky segment is rebuilt by rename with the
// colour of the moment) and the stars switch their visibility at dusk and dawn.
#include <df/viewer.hpp>

#include <array>
#include <cmath>
#include <numbers>

namespace {

using df::Point;
using df::viewer::Ease;
using df::viewer::Track;

constexpr double width = 800;
constexpr double height = 450;
constexpr double horizon = 130;
constexpr double day_seconds = 12;

enum : df::SegmentName { sky = 1, stars = 2, sun = 3, hills = 4, spare = 9 };

// Sky colour channels over one day: night, dawn (orange), day (blue), dusk (red), night.
struct SkyTracks {
    Track<double> red;
    Track<double> green;
    Track<double> blue;
};

SkyTracks sky_tracks() {
    SkyTracks tracks;
    struct Key {
        double time;
        double r, g, b;
    };
    const std::array<Key, 6> keys{{{0.0, 10, 12, 40},
                                   {2.0, 235, 130, 70},
                                   {4.0, 110, 170, 235},
                                   {8.0, 110, 170, 235},
                                   {10.0, 220, 80, 60},
                                   {12.0, 10, 12, 40}}};
    for (const Key& k : keys) {
        tracks.red.key(k.time, k.r, Ease::InOut);
        tracks.green.key(k.time, k.g, Ease::InOut);
        tracks.blue.key(k.time, k.b, Ease::InOut);
    }
    return tracks;
}

df::Color channel_color(double r, double g, double b) {
    auto byte = [](double v) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    };
    return df::Color::rgb(byte(r), byte(g), byte(b));
}

void build(df::DisplayFile& file) {
    file.create_segment(stars);
    file.set_color(df::colors::white);
    for (int i = 0; i < 60; ++i) {
        const double x = std::fmod(i * 137.508, width);
        const double y = horizon + 40 + std::fmod(i * 71.3, height - horizon - 50);
        file.point({x, y});
        if (i % 7 == 0) {
            file.set_marker(df::MarkerType::Plus);
            file.mark({x, y});
        }
    }
    file.close_segment();

    file.create_segment(sun);
    file.set_fill(df::FillStyle::Solid, df::colors::yellow);
    file.set_color(df::colors::yellow);
    file.fill_circle({0, 0}, 34);
    file.close_segment();

    file.create_segment(hills);
    file.set_fill(df::FillStyle::Solid, df::Color::rgb(30, 70, 40));
    const std::array<Point, 7> far{{{0, 0},
                                    {0, horizon + 20},
                                    {180, horizon + 45},
                                    {380, horizon},
                                    {560, horizon + 35},
                                    {800, horizon + 10},
                                    {800, 0}}};
    file.polygon(far);
    file.set_fill(df::FillStyle::Solid, df::Color::rgb(20, 50, 28));
    file.bar({0, 0}, {width, horizon - 30});
    file.set_color(df::colors::light_gray);
    file.text({12, 20}, "sunrise and sunset: keyframed sky colour, an arc for the sun");
    file.close_segment();

    file.set_priority(stars, 0.2);
    file.set_priority(sun, 0.3);
    file.set_priority(hills, 0.9);
    file.set_detectability(sun, df::Detectability::Detectable);
}

void rebuild_sky(df::DisplayFile& file, df::Color color) {
    file.create_segment(spare);
    file.set_fill(df::FillStyle::Solid, color);
    file.bar({0, 0}, {width, height});
    file.close_segment();
    if (file.contains(sky)) {
        file.delete_segment(sky);
    }
    file.rename_segment(spare, sky);
    file.set_priority(sky, 0.0);
}

void update(df::DisplayFile& file, double t) {
    static const SkyTracks tracks = sky_tracks();
    rebuild_sky(file, channel_color(tracks.red.at(t), tracks.green.at(t), tracks.blue.at(t)));
    // The sun is up from 1 s to 11 s: an arc from the left horizon over to the right one.
    const double u = (t - 1.0) / 10.0;
    const double angle = std::numbers::pi * (1.0 - u);
    const Point centre{400 + 340 * std::cos(angle), horizon - 40 + 280 * std::sin(angle)};
    file.set_transform(sun, df::Transform2D::translate(centre.x, centre.y));
    file.set_visibility(sun, u > -0.05 && u < 1.05 ? df::Visibility::Visible
                                                   : df::Visibility::Invisible);
    const bool night = t < 1.5 || t > 10.5;
    file.set_visibility(stars, night ? df::Visibility::Visible : df::Visibility::Invisible);
}

} // namespace

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "sunrise and sunset";
    animation.view.width = static_cast<int>(width);
    animation.view.height = static_cast<int>(height);
    animation.duration = day_seconds;
    build(animation.file);
    update(animation.file, 0.0);
    animation.update = update;
    return df::viewer::run(argc, argv, std::move(animation), "Sunrise and sunset.");
}
