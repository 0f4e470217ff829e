// The Cohen-Sutherland line clipping demo: a clip window you can drag (and resize with + and
// -), lines drawn whole in grey and clipped in green, and each end point's 4-bit region code
// (top, bottom, right, left: 1001 is above and to the left) written beside it. The codes and
// the clipping are the interpreter's own (clip/cohen_sutherland.hpp, the seed's steps).
#include <df/viewer.hpp>

#include "clip/cohen_sutherland.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>

namespace {

using df::Point;
using df::viewer::EventContext;
using df::viewer::EventResult;
using df::viewer::InputEvent;

enum : df::SegmentName { whole_lines = 1, clip_window = 2, clipped_lines = 3, codes = 4 };

using df::clip::region_code;
namespace region = df::clip::region;

std::string code_text(df::clip::RegionCode code) {
    std::string text;
    for (df::clip::RegionCode bit : {region::top, region::bottom, region::right, region::left}) {
        text += (code & bit) ? '1' : '0';
    }
    return text;
}

std::optional<std::pair<Point, Point>> clip(Point a, Point b, const df::clip::Rect& w) {
    if (const auto inside = df::clip::cohen_sutherland({a, b}, w)) {
        return std::pair{inside->a, inside->b};
    }
    return std::nullopt;
}

constexpr std::array<std::pair<Point, Point>, 9> lines{{
    {{60, 80}, {740, 520}},
    {{100, 500}, {700, 120}},
    {{320, 260}, {460, 330}},
    {{50, 300}, {300, 560}},
    {{420, 40}, {430, 560}},
    {{600, 540}, {760, 380}},
    {{150, 150}, {650, 170}},
    {{30, 420}, {780, 440}},
    {{480, 300}, {780, 60}},
}};

struct State {
    df::clip::Rect window{250, 180, 550, 420};
    std::optional<Point> grabbed; // where the drag started, relative to the window's corner
};

// Segments 2, 3 and 4 depend on the window: rebuilt whenever it moves.
void rebuild(df::DisplayFile& file, const State& state) {
    for (df::SegmentName name : {clip_window, clipped_lines, codes}) {
        if (file.contains(name)) {
            file.delete_segment(name);
        }
    }
    const df::clip::Rect& w = state.window;
    file.create_segment(clip_window);
    file.set_color(df::colors::yellow);
    file.set_line_width(2);
    file.rect({w.xmin, w.ymin}, {w.xmax, w.ymax});
    file.close_segment();

    file.create_segment(clipped_lines);
    file.set_color(df::colors::light_green);
    file.set_line_width(3);
    for (const auto& [a, b] : lines) {
        if (const auto inside = clip(a, b, w)) {
            file.move(inside->first);
            file.line(inside->second);
        }
    }
    file.close_segment();

    file.create_segment(codes);
    file.set_color(df::colors::light_cyan);
    for (const auto& [a, b] : lines) {
        for (Point p : {a, b}) {
            file.mark(p);
            // Labels right of their point, or left of it near the right edge.
            const double x = p.x > 740 ? p.x - 38 : p.x + 6;
            file.text({x, p.y + 14}, code_text(region_code(p, w)));
        }
    }
    file.close_segment();
    file.set_priority(clip_window, 0.5);
    file.set_priority(clipped_lines, 0.6);
    file.set_priority(codes, 0.7);
}

void build(df::DisplayFile& file, const State& state) {
    file.create_segment(whole_lines);
    file.set_color(df::colors::dark_gray);
    file.set_line_style(df::LineStyle::Dashed);
    for (const auto& [a, b] : lines) {
        file.move(a);
        file.line(b);
    }
    file.set_color(df::colors::light_gray);
    file.text({10, 590}, "Cohen-Sutherland: drag the window, + and - resize it; codes are TBRL");
    file.close_segment();
    rebuild(file, state);
}

bool inside(Point p, const df::clip::Rect& w) {
    return p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax;
}

EventResult on_event(State& state, const InputEvent& event, EventContext& context) {
    using Type = InputEvent::Type;
    df::clip::Rect& w = state.window;
    if (event.is_character('+') || event.is_character('-')) {
        const double grow = event.is_character('+') ? 20 : -20;
        if (w.xmax - w.xmin + 2 * grow >= 40 && w.ymax - w.ymin + 2 * grow >= 40) {
            w = {w.xmin - grow, w.ymin - grow, w.xmax + grow, w.ymax + grow};
            rebuild(context.file, state);
        }
        return EventResult::Handled;
    }
    if (event.type == Type::MouseDown && event.button == df::viewer::MouseButton::Left &&
        inside(context.world, w)) {
        state.grabbed = Point{context.world.x - w.xmin, context.world.y - w.ymin};
        return EventResult::Handled;
    }
    if (state.grabbed && event.type == Type::MouseMove) {
        const double width = w.xmax - w.xmin;
        const double height = w.ymax - w.ymin;
        const double xmin = context.world.x - state.grabbed->x;
        const double ymin = context.world.y - state.grabbed->y;
        w = {xmin, ymin, xmin + width, ymin + height};
        rebuild(context.file, state);
        return EventResult::Handled;
    }
    if (state.grabbed && event.type == Type::MouseUp) {
        state.grabbed.reset();
        return EventResult::Handled;
    }
    return EventResult::Ignored;
}

} // namespace

int main(int argc, char** argv) {
    auto state = std::make_shared<State>();
    df::viewer::Animation animation;
    animation.title = "Cohen-Sutherland line clipping";
    animation.view.width = 800;
    animation.view.height = 600;
    animation.view.background = df::Color::rgb(20, 22, 30);
    build(animation.file, *state);
    animation.on_event = [state](const InputEvent& event, EventContext& context) {
        return on_event(*state, event, context);
    };
    animation.controls = {
        {"drag", "inside the yellow window: move it (outside: pan the view)"},
        {"+ / -", "grow / shrink the clip window"},
    };
    return df::viewer::run(argc, argv, std::move(animation),
                           "Cohen-Sutherland line clipping with a draggable clip window and the "
                           "region code of every end point.");
}
