// The Cohen-Sutherland line clipping demo: a clip window you can drag (and resize with + and
// -), lines drawn whole in grey and clipped in green, and each end point's 4-bit region code
// (top, bottom, right, left: 1001 is above and to the left) written beside it. The clipping
// follows the seed's steps: codes for both ends; accept when both are 0000; reject when their
// AND is not 0000; else move an outside end to the window edge its code names, and repeat.
#include <df/viewer.hpp>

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

constexpr unsigned left_bit = 1;
constexpr unsigned right_bit = 2;
constexpr unsigned bottom_bit = 4;
constexpr unsigned top_bit = 8;

struct Window {
    double xmin, ymin, xmax, ymax;
};

unsigned region_code(Point p, const Window& w) {
    unsigned code = 0;
    if (p.x < w.xmin) {
        code |= left_bit;
    } else if (p.x > w.xmax) {
        code |= right_bit;
    }
    if (p.y < w.ymin) {
        code |= bottom_bit;
    } else if (p.y > w.ymax) {
        code |= top_bit;
    }
    return code;
}

std::string code_text(unsigned code) {
    std::string text;
    for (unsigned bit : {top_bit, bottom_bit, right_bit, left_bit}) {
        text += (code & bit) ? '1' : '0';
    }
    return text;
}

std::optional<std::pair<Point, Point>> clip(Point a, Point b, const Window& w) {
    unsigned code_a = region_code(a, w);
    unsigned code_b = region_code(b, w);
    for (int round = 0; round < 8; ++round) { // each round moves an end onto an edge: 4 suffice
        if ((code_a | code_b) == 0) {
            return std::pair{a, b};
        }
        if ((code_a & code_b) != 0) {
            return std::nullopt;
        }
        const unsigned out = code_a != 0 ? code_a : code_b;
        Point p;
        if (out & top_bit) {
            p = {a.x + (b.x - a.x) * (w.ymax - a.y) / (b.y - a.y), w.ymax};
        } else if (out & bottom_bit) {
            p = {a.x + (b.x - a.x) * (w.ymin - a.y) / (b.y - a.y), w.ymin};
        } else if (out & right_bit) {
            p = {w.xmax, a.y + (b.y - a.y) * (w.xmax - a.x) / (b.x - a.x)};
        } else {
            p = {w.xmin, a.y + (b.y - a.y) * (w.xmin - a.x) / (b.x - a.x)};
        }
        if (out == code_a) {
            a = p;
            code_a = region_code(a, w);
        } else {
            b = p;
            code_b = region_code(b, w);
        }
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
    Window window{250, 180, 550, 420};
    std::optional<Point> grabbed; // where the drag started, relative to the window's corner
};

// Segments 2, 3 and 4 depend on the window: rebuilt whenever it moves.
void rebuild(df::DisplayFile& file, const State& state) {
    for (df::SegmentName name : {clip_window, clipped_lines, codes}) {
        if (file.contains(name)) {
            file.delete_segment(name);
        }
    }
    const Window& w = state.window;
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
            file.text({p.x + 6, p.y + 14}, code_text(region_code(p, w)));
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

bool inside(Point p, const Window& w) {
    return p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax;
}

EventResult on_event(State& state, const InputEvent& event, EventContext& context) {
    using Type = InputEvent::Type;
    Window& w = state.window;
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
