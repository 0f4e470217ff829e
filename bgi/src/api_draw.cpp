// Entry points: the drawing primitives (pixels, lines and the current position, rectangles and
// bars, circles, arcs, ellipses, sectors, polygons, flood fill), recorded into the display file
// in viewport-relative BGI coordinates.
#include "api.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using df::DisplayFile;
using df::Point;
using df::bgi::State;
using df::bgi::state;

// BGI angles are counter-clockwise on the screen (y down); the world is y down too, so a
// screen arc from start to end is the world arc from -end to -start.
struct WorldAngles {
    double start;
    double end;
};
WorldAngles world_angles(int start, int end) {
    return {-static_cast<double>(end), -static_cast<double>(start)};
}

int rounded(double v) {
    return static_cast<int>(std::lround(v));
}

// The end points getarccoords reports (viewport-relative, as the arc was given).
void set_arc_coords(int x, int y, int start, int end, int rx, int ry) {
    const double s = start * std::numbers::pi / 180.0;
    const double e = end * std::numbers::pi / 180.0;
    state().arc = {x,
                   y,
                   x + rounded(rx * std::cos(s)),
                   y - rounded(ry * std::sin(s)),
                   x + rounded(rx * std::cos(e)),
                   y - rounded(ry * std::sin(e))};
}

bool full_turn(int start, int end) {
    return end - start >= 360 || (start == 0 && end == 360);
}

// The vertical radius of a circle of radius r under the aspect ratio (1 on VGA).
int aspect_radius(int r) {
    const State& s = state();
    if (s.aspect_x == s.aspect_y) {
        return r;
    }
    return rounded(static_cast<double>(r) * s.aspect_x / s.aspect_y);
}

std::vector<Point> world_points(int count, const int* points) {
    std::vector<Point> result;
    if (count <= 0 || points == nullptr) {
        return result;
    }
    result.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        result.push_back(state().world(points[2 * i], points[2 * i + 1]));
    }
    return result;
}

// A line between viewport-relative points, with the write mode.
void draw_line(int x1, int y1, int x2, int y2) {
    State& s = state();
    const Point a = s.world(x1, y1);
    const Point b = s.world(x2, y2);
    s.record_with_write_mode(s.viewport.left + x1, s.viewport.top + y1, s.viewport.left + x2,
                             s.viewport.top + y2, [a, b](DisplayFile& f) {
                                 f.move(a);
                                 f.line(b);
                             });
}

} // namespace

DFBGI_WEAK void putpixel(int x, int y, int color) {
    state().record_pixel(x, y, color);
}

DFBGI_WEAK void line(int x1, int y1, int x2, int y2) {
    draw_line(x1, y1, x2, y2);
}

DFBGI_WEAK void lineto(int x, int y) {
    State& s = state();
    draw_line(s.cp_x, s.cp_y, x, y);
    s.cp_x = x;
    s.cp_y = y;
}

DFBGI_WEAK void linerel(int dx, int dy) {
    State& s = state();
    const int x = s.cp_x + dx;
    const int y = s.cp_y + dy;
    draw_line(s.cp_x, s.cp_y, x, y);
    s.cp_x = x;
    s.cp_y = y;
}

DFBGI_WEAK void moveto(int x, int y) {
    state().cp_x = x;
    state().cp_y = y;
}

DFBGI_WEAK void moverel(int dx, int dy) {
    state().cp_x += dx;
    state().cp_y += dy;
}

DFBGI_WEAK int getx(void) {
    return state().cp_x;
}
DFBGI_WEAK int gety(void) {
    return state().cp_y;
}

DFBGI_WEAK void rectangle(int left, int top, int right, int bottom) {
    State& s = state();
    const Point a = s.world(left, top);
    const Point b = s.world(right, bottom);
    s.record_with_write_mode(s.viewport.left + left, s.viewport.top + top, s.viewport.left + right,
                             s.viewport.top + bottom, [a, b](DisplayFile& f) { f.rect(a, b); });
}

DFBGI_WEAK void bar(int left, int top, int right, int bottom) {
    State& s = state();
    // The corners of the pixels' squares: fills take the pixels whose centres lie inside.
    const Point a = s.world(std::min(left, right) - 0.5, std::min(top, bottom) - 0.5);
    const Point b = s.world(std::max(left, right) + 0.5, std::max(top, bottom) + 0.5);
    s.record(State::Attributes::Fill, [a, b](DisplayFile& f) { f.bar(a, b); });
}

DFBGI_WEAK void bar3d(int left, int top, int right, int bottom, int depth, int topflag) {
    State& s = state();
    const Point a = s.world(std::min(left, right) - 0.5, std::min(top, bottom) - 0.5);
    const Point b = s.world(std::max(left, right) + 0.5, std::max(top, bottom) + 0.5);
    const auto p = [&s](int x, int y) {
        return s.world(x, y);
    };
    const int d = depth;
    s.record(State::Attributes::Fill, [&](DisplayFile& f) {
        f.bar(a, b);
        f.rect(p(left, top), p(right, bottom));
        if (d != 0) {
            if (topflag != 0) {
                const Point top_face[4] = {p(left, top), p(left + d, top - d),
                                           p(right + d, top - d), p(right, top)};
                f.polyline(top_face);
            }
            const Point side[3] = {p(right + d, top - d), p(right + d, bottom - d),
                                   p(right, bottom)};
            f.polyline(side);
        }
    });
}

DFBGI_WEAK void circle(int x, int y, int radius) {
    State& s = state();
    const Point c = s.world(x, y);
    const int ry = aspect_radius(radius);
    set_arc_coords(x, y, 0, 360, radius, ry);
    s.record(State::Attributes::Line, [&](DisplayFile& f) {
        if (ry == radius) {
            f.circle(c, radius);
        } else {
            f.ellipse(c, radius, ry);
        }
    });
}

DFBGI_WEAK void arc(int x, int y, int stangle, int endangle, int radius) {
    State& s = state();
    const Point c = s.world(x, y);
    const int ry = aspect_radius(radius);
    set_arc_coords(x, y, stangle, endangle, radius, ry);
    const WorldAngles w = world_angles(stangle, endangle);
    s.record(State::Attributes::Line, [&](DisplayFile& f) {
        if (ry == radius) {
            f.arc(c, radius, w.start, w.end);
        } else {
            f.elliptical_arc(c, radius, ry, w.start, w.end);
        }
    });
}

DFBGI_WEAK void ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius) {
    State& s = state();
    const Point c = s.world(x, y);
    set_arc_coords(x, y, stangle, endangle, xradius, yradius);
    const WorldAngles w = world_angles(stangle, endangle);
    const bool whole = full_turn(stangle, endangle);
    s.record(State::Attributes::Line, [&](DisplayFile& f) {
        if (whole) {
            f.ellipse(c, xradius, yradius);
        } else {
            f.elliptical_arc(c, xradius, yradius, w.start, w.end);
        }
    });
}

DFBGI_WEAK void fillellipse(int x, int y, int xradius, int yradius) {
    State& s = state();
    const Point c = s.world(x, y);
    s.record(State::Attributes::Fill, [&](DisplayFile& f) { f.fill_ellipse(c, xradius, yradius); });
}

DFBGI_WEAK void pieslice(int x, int y, int stangle, int endangle, int radius) {
    State& s = state();
    const Point c = s.world(x, y);
    const int ry = aspect_radius(radius);
    set_arc_coords(x, y, stangle, endangle, radius, ry);
    const WorldAngles w = world_angles(stangle, endangle);
    const bool whole = full_turn(stangle, endangle);
    s.record(State::Attributes::Fill, [&](DisplayFile& f) {
        if (whole) {
            f.fill_ellipse(c, radius, ry);
        } else if (ry == radius) {
            f.pie_slice(c, radius, w.start, w.end);
        } else {
            f.sector(c, radius, ry, w.start, w.end);
        }
    });
}

DFBGI_WEAK void sector(int x, int y, int stangle, int endangle, int xradius, int yradius) {
    State& s = state();
    const Point c = s.world(x, y);
    set_arc_coords(x, y, stangle, endangle, xradius, yradius);
    const WorldAngles w = world_angles(stangle, endangle);
    const bool whole = full_turn(stangle, endangle);
    s.record(State::Attributes::Fill, [&](DisplayFile& f) {
        if (whole) {
            f.fill_ellipse(c, xradius, yradius);
        } else {
            f.sector(c, xradius, yradius, w.start, w.end);
        }
    });
}

DFBGI_WEAK void getarccoords(struct arccoordstype* arccoords) {
    if (arccoords == nullptr) {
        return;
    }
    const auto& a = state().arc;
    *arccoords = {a.x, a.y, a.xstart, a.ystart, a.xend, a.yend};
}

DFBGI_WEAK void drawpoly(int numpoints, const int* polypoints) {
    State& s = state();
    const std::vector<Point> points = world_points(numpoints, polypoints);
    if (points.size() < 2) {
        return;
    }
    int x0 = polypoints[0], x1 = x0, y0 = polypoints[1], y1 = y0;
    for (int i = 1; i < numpoints; ++i) {
        x0 = std::min(x0, polypoints[2 * i]);
        x1 = std::max(x1, polypoints[2 * i]);
        y0 = std::min(y0, polypoints[2 * i + 1]);
        y1 = std::max(y1, polypoints[2 * i + 1]);
    }
    s.record_with_write_mode(s.viewport.left + x0, s.viewport.top + y0, s.viewport.left + x1,
                             s.viewport.top + y1,
                             [&points](DisplayFile& f) { f.polyline(points); });
}

DFBGI_WEAK void fillpoly(int numpoints, const int* polypoints) {
    State& s = state();
    const std::vector<Point> points = world_points(numpoints, polypoints);
    if (points.size() < 3) {
        return;
    }
    s.record(State::Attributes::Fill, [&points](DisplayFile& f) { f.polygon(points); });
}

DFBGI_WEAK void floodfill(int x, int y, int border) {
    State& s = state();
    const Point seed = s.world(x, y);
    const df::Color border_color{df::bgi::logical_color(border)};
    s.record(State::Attributes::Fill, [&](DisplayFile& f) { f.boundary_fill(seed, border_color); });
}
