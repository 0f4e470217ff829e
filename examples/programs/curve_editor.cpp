// A Bézier / B-spline editor: drag the control points; the control polygon, the Bézier curve
// of all the points and the uniform cubic B-spline over them are redrawn as you drag. Keys add
// and remove points and choose which curves are shown.
#include <df/viewer.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace {

using df::Point;
using df::viewer::EventContext;
using df::viewer::EventResult;
using df::viewer::InputEvent;

enum : df::SegmentName { legend = 1, polygon = 2, bezier = 3, bspline = 4, points = 5 };

enum class Shown : unsigned char { Both, BezierOnly, BSplineOnly };

struct State {
    std::vector<Point> control{{90, 120},  {180, 460}, {380, 520},
                               {470, 140}, {640, 110}, {720, 470}};
    std::optional<std::size_t> dragged;
    Point pointer{400, 300};
    Shown shown = Shown::Both;
    std::uint32_t order = 4;
};

void rebuild(df::DisplayFile& file, const State& state) {
    for (df::SegmentName name : {polygon, bezier, bspline, points}) {
        if (file.contains(name)) {
            file.delete_segment(name);
        }
    }
    file.create_segment(polygon);
    file.set_color(df::colors::dark_gray);
    file.set_line_style(df::LineStyle::Dashed);
    if (state.control.size() >= 2) {
        file.polyline(state.control);
    }
    file.close_segment();

    file.create_segment(bezier);
    file.set_color(df::colors::yellow);
    file.set_line_width(2);
    if (state.control.size() >= 2) {
        file.bezier(state.control);
    }
    file.close_segment();

    file.create_segment(bspline);
    file.set_color(df::colors::light_cyan);
    file.set_line_width(2);
    if (state.control.size() >= state.order) {
        file.bspline(state.order, state.control);
    }
    file.close_segment();

    file.create_segment(points);
    file.set_color(df::colors::light_red);
    file.set_fill(df::FillStyle::Solid, df::colors::light_red);
    for (const Point& p : state.control) {
        file.fill_circle(p, 5);
    }
    file.close_segment();

    file.set_visibility(bezier, state.shown != Shown::BSplineOnly ? df::Visibility::Visible
                                                                  : df::Visibility::Invisible);
    file.set_visibility(bspline, state.shown != Shown::BezierOnly ? df::Visibility::Visible
                                                                  : df::Visibility::Invisible);
    file.set_priority(bezier, 0.4);
    file.set_priority(bspline, 0.5);
    file.set_priority(points, 0.9);
}

void build(df::DisplayFile& file, const State& state) {
    file.create_segment(legend);
    file.set_color(df::colors::yellow);
    file.text({10, 590}, "Bezier curve of all the points");
    file.set_color(df::colors::light_cyan);
    file.text({10, 578}, "uniform cubic B-spline (order 4)");
    file.set_color(df::colors::light_gray);
    file.text({10, 566},
              "drag a red point; a adds one at the pointer, x removes the last, b shows");
    file.close_segment();
    rebuild(file, state);
}

EventResult on_event(State& state, const InputEvent& event, EventContext& context) {
    using Type = InputEvent::Type;
    if (event.type == Type::MouseMove) {
        state.pointer = context.world;
    }
    if (event.is_character('a')) {
        state.control.push_back(state.pointer);
        rebuild(context.file, state);
        return EventResult::Handled;
    }
    if (event.is_character('x')) {
        if (state.control.size() > 2) {
            state.control.pop_back();
            rebuild(context.file, state);
        }
        return EventResult::Handled;
    }
    if (event.is_character('b')) {
        state.shown = state.shown == Shown::Both         ? Shown::BezierOnly
                      : state.shown == Shown::BezierOnly ? Shown::BSplineOnly
                                                         : Shown::Both;
        rebuild(context.file, state);
        return EventResult::Handled;
    }
    if (event.type == Type::MouseDown && event.button == df::viewer::MouseButton::Left) {
        for (std::size_t i = 0; i < state.control.size(); ++i) {
            const Point& p = state.control[i];
            if (std::hypot(context.world.x - p.x, context.world.y - p.y) < 9) {
                state.dragged = i;
                return EventResult::Handled;
            }
        }
        return EventResult::Ignored;
    }
    if (state.dragged && event.type == Type::MouseMove) {
        state.control[*state.dragged] = context.world;
        rebuild(context.file, state);
        return EventResult::Handled;
    }
    if (state.dragged && event.type == Type::MouseUp) {
        state.dragged.reset();
        return EventResult::Handled;
    }
    return EventResult::Ignored;
}

} // namespace

int main(int argc, char** argv) {
    auto state = std::make_shared<State>();
    df::viewer::Animation animation;
    animation.title = "Bezier and B-spline editor";
    animation.view.width = 800;
    animation.view.height = 600;
    animation.view.background = df::Color::rgb(22, 24, 32);
    build(animation.file, *state);
    animation.on_event = [state](const InputEvent& event, EventContext& context) {
        return on_event(*state, event, context);
    };
    animation.controls = {
        {"drag", "a red control point: move it (elsewhere: pan the view)"},
        {"a", "add a control point at the pointer"},
        {"x", "remove the last control point"},
        {"b", "show both curves / the Bezier only / the B-spline only"},
    };
    return df::viewer::run(argc, argv, std::move(animation),
                           "A Bezier / B-spline editor with draggable control points.");
}
