// Our display-file segments for BGI programs (dfbgi/runtime.h): create, close, delete,
// rename, and the segment attributes, each redrawing the active page when it changes what
// is shown.
#include "api.hpp"

#include <df/transform.hpp>

namespace {

using df::DisplayFile;
using df::Transform2D;
using df::bgi::State;
using df::bgi::state;

// BGI pixel (x, y) is the world point (x + 0.5, y + 0.5): a map of BGI coordinates is
// conjugated by that half-pixel shift.
Transform2D world_transform(const Transform2D& bgi) {
    return Transform2D::translate(0.5, 0.5) * bgi * Transform2D::translate(-0.5, -0.5);
}

int set_transform(int name, const Transform2D& bgi) {
    const Transform2D world = world_transform(bgi);
    return state().segment_call([&](DisplayFile& f) { f.set_transform(name, world); },
                                State::Redraw::Yes);
}

} // namespace

extern "C" {

int dfbgi_create_segment(int name) {
    return state().create_segment(name);
}

int dfbgi_close_segment(void) {
    return state().segment_call([](DisplayFile& f) { f.close_segment(); }, State::Redraw::No);
}

int dfbgi_delete_segment(int name) {
    return state().segment_call([name](DisplayFile& f) { f.delete_segment(name); },
                                State::Redraw::Yes);
}

int dfbgi_rename_segment(int old_name, int new_name) {
    return state().segment_call(
        [old_name, new_name](DisplayFile& f) { f.rename_segment(old_name, new_name); },
        State::Redraw::Yes);
}

int dfbgi_set_segment_visibility(int name, int visible) {
    const auto visibility = visible != 0 ? df::Visibility::Visible : df::Visibility::Invisible;
    return state().segment_call([=](DisplayFile& f) { f.set_visibility(name, visibility); },
                                State::Redraw::Yes);
}

int dfbgi_set_segment_priority(int name, double priority) {
    return state().segment_call([=](DisplayFile& f) { f.set_priority(name, priority); },
                                State::Redraw::Yes);
}

int dfbgi_set_segment_transform(int name, double a, double b, double c, double d, double e,
                                double f) {
    return set_transform(name, Transform2D::matrix(a, b, c, d, e, f));
}

int dfbgi_set_segment_translation(int name, double dx, double dy) {
    return set_transform(name, Transform2D::translate(dx, dy));
}

// Counter-clockwise on the screen is clockwise in y-down coordinates.
int dfbgi_set_segment_rotation(int name, double degrees, double cx, double cy) {
    return set_transform(name, Transform2D::rotate_about(-degrees, {cx, cy}));
}

int dfbgi_set_segment_scaling(int name, double sx, double sy, double cx, double cy) {
    return set_transform(name, Transform2D::scale_about(sx, sy, {cx, cy}));
}

} // extern "C"
