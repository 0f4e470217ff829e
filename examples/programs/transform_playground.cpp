// A 2D transformation playground (the seeds' exercise: scaling, rotation about an arbitrary
// point, reflection, shear): keys compose one more transformation onto segment 1's image
// transformation, about the pivot (drag it with the mouse); the segment table is on screen.
#include <df/viewer.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <string>

namespace {

using df::Point;
using df::Transform2D;
using df::viewer::EventContext;
using df::viewer::EventResult;
using df::viewer::InputEvent;

enum : df::SegmentName { shape = 1, pivot_mark = 2, ghost = 3, last_op = 4, spare = 9 };

struct State {
    Transform2D transform;
    Point pivot{300, 200};
    bool dragging = false;
};

void draw_house(df::DisplayFile& file) {
    const std::array<Point, 5> outline{
        {{380, 200}, {480, 200}, {480, 280}, {430, 330}, {380, 280}}};
    file.polygon(outline);
}

void build(df::DisplayFile& file, const State& state) {
    file.create_segment(ghost);
    file.set_color(df::colors::dark_gray);
    file.set_line_style(df::LineStyle::Dashed);
    file.set_fill(df::FillStyle::Hollow, df::colors::dark_gray);
    draw_house(file);
    file.close_segment();

    file.create_segment(shape);
    file.set_color(df::colors::white);
    file.set_fill(df::FillStyle::Solid, df::colors::light_blue);
    draw_house(file);
    file.set_fill(df::FillStyle::Solid, df::colors::brown);
    file.bar({440, 200}, {462, 245}); // the door
    file.set_fill(df::FillStyle::Solid, df::colors::yellow);
    file.bar({395, 240}, {415, 260}); // the window
    file.close_segment();

    file.create_segment(pivot_mark); // drawn at the origin, moved to the pivot
    file.set_color(df::colors::light_red);
    file.set_marker(df::MarkerType::Cross);
    file.mark({0, 0});
    file.circle({0, 0}, 8);
    file.close_segment();
    file.set_transform(pivot_mark, Transform2D::translate(state.pivot.x, state.pivot.y));

    file.set_priority(ghost, 0.1);
    file.set_priority(shape, 0.5);
    file.set_priority(pivot_mark, 0.9);
    file.set_detectability(shape, df::Detectability::Detectable);
}

void say(df::DisplayFile& file, const std::string& text) {
    file.create_segment(spare);
    file.set_color(df::colors::light_green);
    file.text({10, 20}, text);
    file.close_segment();
    if (file.contains(last_op)) {
        file.delete_segment(last_op);
    }
    file.rename_segment(spare, last_op);
}

// The transformation a key stands for, about the pivot p, and its description.
std::optional<std::pair<Transform2D, std::string>> operation(char32_t key, Point p) {
    switch (key) {
    case 'r':
        return std::pair{Transform2D::rotate_about(15, p), "rotate 15 about the pivot"};
    case 'R':
        return std::pair{Transform2D::rotate_about(-15, p), "rotate -15 about the pivot"};
    case '+':
        return std::pair{Transform2D::scale_about(1.2, 1.2, p), "scale 1.2 about the pivot"};
    case '-':
        return std::pair{Transform2D::scale_about(1 / 1.2, 1 / 1.2, p),
                         "scale 1/1.2 about the pivot"};
    case 'w':
        return std::pair{Transform2D::scale_about(1.2, 1, p), "scale x by 1.2 about the pivot"};
    case 'x':
        return std::pair{*Transform2D::reflect_line(0, 1, -p.y),
                         "reflect about the line y = pivot y"};
    case 'y':
        return std::pair{*Transform2D::reflect_line(1, 0, -p.x),
                         "reflect about the line x = pivot x"};
    case 'd':
        return std::pair{*Transform2D::reflect_line(1, -1, p.y - p.x),
                         "reflect about the diagonal through the pivot"};
    case 'h':
        return std::pair{Transform2D::shear(0.25, 0, p),
                         "shear x by 0.25, reference line y = pivot y"};
    case 'H':
        return std::pair{Transform2D::shear(-0.25, 0, p), "shear x by -0.25"};
    case 'v':
        return std::pair{Transform2D::shear(0, 0.25, p),
                         "shear y by 0.25, reference line x = pivot x"};
    case 'V':
        return std::pair{Transform2D::shear(0, -0.25, p), "shear y by -0.25"};
    default:
        return std::nullopt;
    }
}

EventResult on_event(State& state, const InputEvent& event, EventContext& context) {
    df::DisplayFile& file = context.file;
    using Type = InputEvent::Type;
    if (event.type == Type::KeyDown && event.key == df::viewer::Key::Character) {
        if (event.character == 'i') {
            state.transform = Transform2D::identity();
            file.set_transform(shape, state.transform);
            say(file, "identity");
            return EventResult::Handled;
        }
        if (const auto op = operation(event.character, state.pivot)) {
            state.transform = state.transform.then(op->first);
            file.set_transform(shape, state.transform);
            say(file, op->second);
            return EventResult::Handled;
        }
        return EventResult::Ignored;
    }
    const double grab = 10.0; // world units; the view is 1:1 until zoomed
    if (event.type == Type::MouseDown && event.button == df::viewer::MouseButton::Left &&
        std::hypot(context.world.x - state.pivot.x, context.world.y - state.pivot.y) < grab) {
        state.dragging = true;
        return EventResult::Handled;
    }
    if (state.dragging && event.type == Type::MouseMove) {
        state.pivot = context.world;
        file.set_transform(pivot_mark, Transform2D::translate(state.pivot.x, state.pivot.y));
        return EventResult::Handled;
    }
    if (state.dragging && event.type == Type::MouseUp) {
        state.dragging = false;
        say(file, "pivot at " + std::to_string(std::lround(state.pivot.x)) + " " +
                      std::to_string(std::lround(state.pivot.y)));
        return EventResult::Handled;
    }
    return EventResult::Ignored;
}

} // namespace

int main(int argc, char** argv) {
    auto state = std::make_shared<State>();
    df::viewer::Animation animation;
    animation.title = "2D transformation playground";
    animation.view.width = 800;
    animation.view.height = 600;
    animation.view.background = df::Color::rgb(24, 26, 34);
    build(animation.file, *state);
    say(animation.file,
        "keys compose a transformation about the pivot (drag the red cross); ? lists them");
    animation.overlays.table = true;
    animation.on_event = [state](const InputEvent& event, EventContext& context) {
        return on_event(*state, event, context);
    };
    animation.controls = {
        {"r / R", "rotate +15 / -15 degrees about the pivot"},
        {"+ / -", "scale by 1.2 / 1/1.2 about the pivot"},
        {"w", "scale x only by 1.2 about the pivot"},
        {"x / y", "reflect about the horizontal / vertical line through the pivot"},
        {"d", "reflect about the diagonal through the pivot"},
        {"h / H", "shear x by +0.25 / -0.25 (reference line through the pivot)"},
        {"v / V", "shear y by +0.25 / -0.25"},
        {"i", "back to the identity"},
        {"drag +", "move the pivot (the red cross)"},
    };
    return df::viewer::run(argc, argv, std::move(animation),
                           "A 2D transformation playground: scaling, rotation about a point, "
                           "reflection and shear on a segment, with the segment table on screen.");
}
