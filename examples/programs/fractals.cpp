// Fractals: the Koch snowflake, the Hilbert curve and the Sierpinski triangle side by side,
// each a segment rebuilt when its level changes (+ and - for all three, or k, h, g to pick
// one and +, - for it alone).
#include <df/viewer.hpp>

#include <array>
#include <cmath>
#include <fmt/core.h>
#include <memory>
#include <numbers>
#include <vector>

namespace {

using df::Point;
using df::viewer::EventContext;
using df::viewer::EventResult;
using df::viewer::InputEvent;

enum : df::SegmentName { koch = 1, hilbert = 2, sierpinski = 3, labels = 4 };

constexpr int max_koch = 6;
constexpr int max_hilbert = 7;
constexpr int max_sierpinski = 7;

enum class Selected : unsigned char { All, Koch, Hilbert, Sierpinski };

struct State {
    int koch_level = 3;
    int hilbert_level = 4;
    int sierpinski_level = 4;
    Selected selected = Selected::All;
};

// Each edge a → b becomes four: a, a + d/3, the peak of the bump, a + 2d/3, b.
void koch_edge(std::vector<Point>& out, Point a, Point b, int level) {
    if (level == 0) {
        out.push_back(a);
        return;
    }
    const Point d{(b.x - a.x) / 3, (b.y - a.y) / 3};
    const Point p1{a.x + d.x, a.y + d.y};
    const Point p3{a.x + 2 * d.x, a.y + 2 * d.y};
    // The bump: d turned by +60 degrees (outwards for a clockwise triangle).
    const double c = 0.5;
    const double s = std::sqrt(3.0) / 2;
    const Point p2{p1.x + d.x * c - d.y * s, p1.y + d.x * s + d.y * c};
    koch_edge(out, a, p1, level - 1);
    koch_edge(out, p1, p2, level - 1);
    koch_edge(out, p2, p3, level - 1);
    koch_edge(out, p3, b, level - 1);
}

// The Hilbert curve of order n in a box: the classic index-to-cell walk over a 2^n grid.
Point hilbert_cell(std::uint32_t n_side, std::uint32_t index) {
    std::uint32_t x = 0;
    std::uint32_t y = 0;
    for (std::uint32_t s = 1, t = index; s < n_side; s *= 2, t /= 4) {
        const std::uint32_t rx = 1 & (t / 2);
        const std::uint32_t ry = 1 & (t ^ rx);
        if (ry == 0) {
            if (rx == 1) {
                x = s - 1 - x;
                y = s - 1 - y;
            }
            std::swap(x, y);
        }
        x += s * rx;
        y += s * ry;
    }
    return {static_cast<double>(x), static_cast<double>(y)};
}

void sierpinski_triangles(df::DisplayFile& file, Point a, Point b, Point c, int level) {
    if (level == 0) {
        const std::array<Point, 3> triangle{{a, b, c}};
        file.polygon(triangle);
        return;
    }
    const Point ab{(a.x + b.x) / 2, (a.y + b.y) / 2};
    const Point bc{(b.x + c.x) / 2, (b.y + c.y) / 2};
    const Point ca{(c.x + a.x) / 2, (c.y + a.y) / 2};
    sierpinski_triangles(file, a, ab, ca, level - 1);
    sierpinski_triangles(file, ab, b, bc, level - 1);
    sierpinski_triangles(file, ca, bc, c, level - 1);
}

void replace(df::DisplayFile& file, df::SegmentName name) {
    if (file.contains(name)) {
        file.delete_segment(name);
    }
    file.create_segment(name);
}

void rebuild(df::DisplayFile& file, const State& state) {
    replace(file, koch);
    {
        const Point centre{150, 190};
        const double r = 120;
        std::array<Point, 3> corners;
        for (int k = 0; k < 3; ++k) {
            const double a = std::numbers::pi / 2 - k * 2 * std::numbers::pi / 3; // clockwise
            corners[static_cast<std::size_t>(k)] = {centre.x + r * std::cos(a),
                                                    centre.y + r * std::sin(a)};
        }
        std::vector<Point> outline;
        for (std::size_t k = 0; k < 3; ++k) {
            koch_edge(outline, corners[k], corners[(k + 1) % 3], state.koch_level);
        }
        file.set_color(df::colors::light_cyan);
        file.set_fill(df::FillStyle::Solid, df::Color::rgb(30, 80, 110));
        file.polygon(outline);
        file.set_fill(df::FillStyle::Hollow, df::colors::light_cyan);
        file.polygon(outline);
    }
    file.close_segment();

    replace(file, hilbert);
    {
        const auto side = std::uint32_t{1} << state.hilbert_level;
        const double cell = 230.0 / side;
        std::vector<Point> curve;
        for (std::uint32_t i = 0; i < side * side; ++i) {
            const Point c = hilbert_cell(side, i);
            curve.push_back({335 + (c.x + 0.5) * cell, 75 + (c.y + 0.5) * cell});
        }
        file.set_color(df::colors::yellow);
        file.polyline(curve);
    }
    file.close_segment();

    replace(file, sierpinski);
    file.set_fill(df::FillStyle::Solid, df::colors::light_magenta);
    sierpinski_triangles(file, {610, 75}, {870, 75}, {740, 75 + 130 * std::sqrt(3.0)},
                         state.sierpinski_level);
    file.close_segment();

    replace(file, labels);
    file.set_color(df::colors::light_gray);
    auto mark = [&](Selected which) {
        return state.selected == which ? " <" : "";
    };
    file.text({60, 40}, fmt::format("Koch level {}{}", state.koch_level, mark(Selected::Koch)));
    file.text({370, 40},
              fmt::format("Hilbert order {}{}", state.hilbert_level, mark(Selected::Hilbert)));
    file.text({640, 40}, fmt::format("Sierpinski level {}{}", state.sierpinski_level,
                                     mark(Selected::Sierpinski)));
    file.text({10, 350}, "+ / - change the level; k, h, g pick one fractal, a all three");
    file.close_segment();
    for (df::SegmentName name : {koch, hilbert, sierpinski}) {
        file.set_detectability(name, df::Detectability::Detectable);
    }
}

void step(int& level, int delta, int lowest, int highest) {
    level = std::clamp(level + delta, lowest, highest);
}

EventResult on_event(State& state, const InputEvent& event, EventContext& context) {
    if (event.type != InputEvent::Type::KeyDown || event.key != df::viewer::Key::Character) {
        return EventResult::Ignored;
    }
    switch (event.character) {
    case 'k':
        state.selected = Selected::Koch;
        break;
    case 'h':
        state.selected = Selected::Hilbert;
        break;
    case 'g':
        state.selected = Selected::Sierpinski;
        break;
    case 'a':
        state.selected = Selected::All;
        break;
    case '+':
    case '=':
    case '-': {
        const int delta = event.character == '-' ? -1 : 1;
        const Selected s = state.selected;
        if (s == Selected::All || s == Selected::Koch) {
            step(state.koch_level, delta, 0, max_koch);
        }
        if (s == Selected::All || s == Selected::Hilbert) {
            step(state.hilbert_level, delta, 1, max_hilbert);
        }
        if (s == Selected::All || s == Selected::Sierpinski) {
            step(state.sierpinski_level, delta, 0, max_sierpinski);
        }
        break;
    }
    default:
        return EventResult::Ignored;
    }
    rebuild(context.file, state);
    return EventResult::Handled;
}

} // namespace

int main(int argc, char** argv) {
    auto state = std::make_shared<State>();
    df::viewer::Animation animation;
    animation.title = "fractals";
    animation.view.width = 900;
    animation.view.height = 360;
    animation.view.background = df::Color::rgb(16, 18, 26);
    rebuild(animation.file, *state);
    animation.on_event = [state](const InputEvent& event, EventContext& context) {
        return on_event(*state, event, context);
    };
    animation.controls = {
        {"+ / -", "one level more / less (for the chosen fractal, or all)"},
        {"k h g", "choose the Koch snowflake, the Hilbert curve, the Sierpinski triangle"},
        {"a", "choose all three"},
    };
    return df::viewer::run(argc, argv, std::move(animation),
                           "Fractals: the Koch snowflake, the Hilbert curve and the Sierpinski "
                           "triangle, with keys for the level.");
}
