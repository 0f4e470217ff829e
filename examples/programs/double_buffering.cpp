// Double buffering by rename: every frame the next picture (a spirograph whose shape changes
// with time) is built in the spare segment 2 while segment 1 is still the one shown; then 1 is
// deleted and 2 renamed to 1. The segment table is on screen: watch the start and size.
#include <df/viewer.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using df::Point;

enum : df::SegmentName { shown = 1, spare = 2, caption = 3 };

// A hypotrochoid: a circle of radius r rolling inside one of radius R, pen at distance d.
std::vector<Point> spirograph(double t) {
    const double big = 150;
    const double small = 52 + 20 * std::sin(0.4 * t);
    const double pen = 60 + 30 * std::cos(0.3 * t);
    std::vector<Point> points;
    const int steps = 1200;
    for (int i = 0; i <= steps; ++i) {
        const double a = 20 * std::numbers::pi * i / steps;
        const double k = (big - small) / small;
        points.push_back({400 + (big - small) * std::cos(a) + pen * std::cos(k * a),
                          280 + (big - small) * std::sin(a) - pen * std::sin(k * a)});
    }
    return points;
}

void update(df::DisplayFile& file, double t) {
    // Build the next picture where nobody sees it yet…
    file.create_segment(spare);
    const auto hue = static_cast<std::uint8_t>(128 + 127 * std::sin(t));
    file.set_color(df::Color::rgb(255, hue, static_cast<std::uint8_t>(255 - hue)));
    file.polyline(spirograph(t));
    file.close_segment();
    // …then swap it in: the old picture goes, the spare takes its name.
    if (file.contains(shown)) {
        file.delete_segment(shown);
    }
    file.rename_segment(spare, shown);
    file.set_detectability(shown, df::Detectability::Detectable);
}

} // namespace

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "double buffering by rename";
    animation.view.width = 800;
    animation.view.height = 600;
    animation.view.background = df::Color::rgb(14, 16, 24);
    animation.duration = 2 * std::numbers::pi / 0.1; // both parameters come back round
    df::DisplayFile& file = animation.file;
    file.create_segment(caption);
    file.set_color(df::colors::light_gray);
    file.text({10, 20}, "each frame: create 2, draw, close, delete 1, rename 2 to 1");
    file.close_segment();
    update(file, 0.0);
    animation.update = update;
    animation.overlays.table = true;
    return df::viewer::run(argc, argv, std::move(animation),
                           "Double buffering by rename: each next picture is built in a spare "
                           "segment and renamed into place.");
}
