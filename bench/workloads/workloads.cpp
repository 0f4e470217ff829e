// The W1…W7 generators and display-file builders. Each workload draws from a fresh
// SplitMix64(20240601), primitive after primitive, in this order (W = 1920, H = 1080):
//   W1   x0 = range(0, W-1), y0 = range(0, H-1), x1, y1 likewise, color
//   W1c  x0 = range(-W, 2W-1), y0 = range(-H, 2H-1), x1, y1 likewise, color
//   W2   x0 = range(20, W-21), y0 = range(20, H-21), then (dx = range(-20, 20),
//        dy = range(-20, 20)) drawn again until (dx, dy) != (0, 0) and dx² + dy² <= 400;
//        x1 = x0 + dx, y1 = y0 + dy; color
//   W3   n = range(3, 12), box corner bx = range(0, W-200), by = range(0, H-200), then n
//        vertices (bx + 200·unit(), by + 200·unit()), x before y; color
//   W4o, W4f  x = range(0, W-1), y = range(0, H-1), radius = range(5, 100), color
//   W5c  color (the clear color)
//   W5r  x = range(0, W-100), y = range(0, H-100), color (100x100 pixels from (x, y))
//   W6, W7  per object: translation (W·unit(), H·unit()), angle 360·unit() degrees, spin
//        -3 + 6·unit() degrees per move, the 50 radii 20 + 40·unit() of the vertices at angles
//        k·360/50 degrees (k = 0 … 49; the outline closes back to vertex 0), color
#include "workloads/workloads.hpp"

#include <cmath>
#include <numbers>

namespace df::bench {

namespace {

constexpr int w = frame_width;
constexpr int h = frame_height;

// Full sizes from workloads.md; a quick workload is the first 1 % of the same primitives.
std::size_t scaled(std::size_t full, WorkloadSize size) {
    return size == WorkloadSize::Full ? full : full / 100;
}

void make_lines(Workload& out, std::size_t count, int xlo, int xhi, int ylo, int yhi) {
    SplitMix64 random;
    out.lines.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        LineSegment s;
        s.x0 = random.range(xlo, xhi);
        s.y0 = random.range(ylo, yhi);
        s.x1 = random.range(xlo, xhi);
        s.y1 = random.range(ylo, yhi);
        s.color = random.color();
        out.lines.push_back(s);
    }
}

void make_short_lines(Workload& out, std::size_t count) {
    SplitMix64 random;
    out.lines.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        LineSegment s;
        s.x0 = random.range(20, w - 21);
        s.y0 = random.range(20, h - 21);
        int dx = 0;
        int dy = 0;
        do {
            dx = random.range(-20, 20);
            dy = random.range(-20, 20);
        } while ((dx == 0 && dy == 0) || dx * dx + dy * dy > 400);
        s.x1 = s.x0 + dx;
        s.y1 = s.y0 + dy;
        s.color = random.color();
        out.lines.push_back(s);
    }
}

void make_polygons(Workload& out, std::size_t count) {
    SplitMix64 random;
    out.polygons.reserve(count);
    out.vertices.reserve(count * 8);
    for (std::size_t i = 0; i < count; ++i) {
        PolygonShape p;
        p.count = static_cast<std::uint32_t>(random.range(3, 12));
        p.first = static_cast<std::uint32_t>(out.vertices.size());
        const double bx = random.range(0, w - 200);
        const double by = random.range(0, h - 200);
        for (std::uint32_t k = 0; k < p.count; ++k) {
            const double x = bx + 200.0 * random.unit();
            const double y = by + 200.0 * random.unit();
            out.vertices.push_back({x, y});
        }
        p.color = random.color();
        out.polygons.push_back(p);
    }
}

void make_circles(Workload& out, std::size_t count) {
    SplitMix64 random;
    out.circles.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        CircleShape c;
        c.x = random.range(0, w - 1);
        c.y = random.range(0, h - 1);
        c.radius = random.range(5, 100);
        c.color = random.color();
        out.circles.push_back(c);
    }
}

void make_rects(Workload& out, std::size_t count) {
    SplitMix64 random;
    out.rects.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        RectShape r;
        r.x = random.range(0, w - 100);
        r.y = random.range(0, h - 100);
        r.width = 100;
        r.height = 100;
        r.color = random.color();
        out.rects.push_back(r);
    }
}

constexpr int star_vertices = 50;

void make_objects(Workload& out, std::size_t count) {
    SplitMix64 random;
    out.objects.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        StarObject o;
        o.translation = {w * random.unit(), h * random.unit()};
        o.angle_degrees = 360.0 * random.unit();
        o.spin_degrees = -3.0 + 6.0 * random.unit();
        o.outline.reserve(star_vertices + 1);
        for (int k = 0; k < star_vertices; ++k) {
            const double radius = 20.0 + 40.0 * random.unit();
            const double angle = 2.0 * std::numbers::pi * k / star_vertices;
            o.outline.push_back({radius * std::cos(angle), radius * std::sin(angle)});
        }
        o.outline.push_back(o.outline.front());
        o.color = random.color();
        out.objects.push_back(std::move(o));
    }
}

} // namespace

std::string_view workload_name(WorkloadId id) {
    switch (id) {
    case WorkloadId::W1:
        return "W1";
    case WorkloadId::W1c:
        return "W1c";
    case WorkloadId::W2:
        return "W2";
    case WorkloadId::W3:
        return "W3";
    case WorkloadId::W4o:
        return "W4o";
    case WorkloadId::W4f:
        return "W4f";
    case WorkloadId::W5c:
        return "W5c";
    case WorkloadId::W5r:
        return "W5r";
    case WorkloadId::W6:
        return "W6";
    case WorkloadId::W7:
        return "W7";
    }
    return "?";
}

std::size_t Workload::primitive_count() const {
    switch (kind) {
    case PrimitiveKind::Line:
        return lines.size();
    case PrimitiveKind::Polygon:
        return polygons.size();
    case PrimitiveKind::Circle:
    case PrimitiveKind::FilledCircle:
        return circles.size();
    case PrimitiveKind::Clear:
        return 1;
    case PrimitiveKind::Bar:
        return rects.size();
    case PrimitiveKind::Star:
        return objects.size();
    }
    return 0;
}

Workload make_workload(WorkloadId id, WorkloadSize size) {
    Workload out;
    out.id = id;
    switch (id) {
    case WorkloadId::W1:
        out.kind = PrimitiveKind::Line;
        make_lines(out, scaled(100'000, size), 0, w - 1, 0, h - 1);
        break;
    case WorkloadId::W1c:
        out.kind = PrimitiveKind::Line;
        make_lines(out, scaled(100'000, size), -w, 2 * w - 1, -h, 2 * h - 1);
        break;
    case WorkloadId::W2:
        out.kind = PrimitiveKind::Line;
        make_short_lines(out, scaled(100'000, size));
        break;
    case WorkloadId::W3:
        out.kind = PrimitiveKind::Polygon;
        make_polygons(out, scaled(10'000, size));
        break;
    case WorkloadId::W4o:
        out.kind = PrimitiveKind::Circle;
        make_circles(out, scaled(10'000, size));
        break;
    case WorkloadId::W4f:
        out.kind = PrimitiveKind::FilledCircle;
        make_circles(out, scaled(10'000, size));
        break;
    case WorkloadId::W5c: {
        out.kind = PrimitiveKind::Clear;
        SplitMix64 random;
        out.background = random.color();
        break;
    }
    case WorkloadId::W5r:
        out.kind = PrimitiveKind::Bar;
        make_rects(out, scaled(1'000, size));
        break;
    case WorkloadId::W6:
    case WorkloadId::W7: {
        out.kind = PrimitiveKind::Star;
        // Quick: 100 objects (the first 10 %), so that a frame is still a scene.
        make_objects(out, size == WorkloadSize::Full ? 1'000 : 100);
        const bool all_move = id == WorkloadId::W6;
        out.moving_per_frame =
            all_move ? out.objects.size() : (size == WorkloadSize::Full ? 10 : 1);
        break;
    }
    }
    return out;
}

SceneState::SceneState(const Workload& workload)
    : workload_(&workload), moves_(workload.objects.size(), 0) {
    moved_.reserve(workload.moving_per_frame);
}

std::span<const std::size_t> SceneState::advance() {
    ++frame_;
    moved_.clear();
    const std::size_t n = workload_->objects.size();
    if (n == 0) {
        return moved_;
    }
    const std::size_t count = std::min(workload_->moving_per_frame, n);
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t i = next_mover_;
        next_mover_ = (next_mover_ + 1) % n;
        ++moves_[i];
        moved_.push_back(i);
    }
    return moved_;
}

double SceneState::angle_degrees(std::size_t object) const {
    const StarObject& o = workload_->objects[object];
    return o.angle_degrees + static_cast<double>(moves_[object]) * o.spin_degrees;
}

Transform2D SceneState::transform(std::size_t object) const {
    const Point t = workload_->objects[object].translation;
    return Transform2D::rotate(angle_degrees(object)).then(Transform2D::translate(t.x, t.y));
}

DisplayFile record_primitives(const Workload& workload) {
    DisplayFile file;
    if (workload.kind == PrimitiveKind::Clear) {
        return file;
    }
    // Every primitive costs a color instruction and one or two more.
    file.reserve(2 * workload.primitive_count() + 1,
                 workload.vertices.size() * 2 + workload.rects.size() * 4);
    file.create_segment(1);
    switch (workload.kind) {
    case PrimitiveKind::Line:
        for (const LineSegment& s : workload.lines) {
            file.set_color(s.color);
            file.move({static_cast<double>(s.x0), static_cast<double>(s.y0)});
            file.line({static_cast<double>(s.x1), static_cast<double>(s.y1)});
        }
        break;
    case PrimitiveKind::Polygon:
        for (const PolygonShape& p : workload.polygons) {
            file.set_fill(FillStyle::Solid, p.color);
            file.polygon(std::span<const Point>(workload.vertices).subspan(p.first, p.count));
        }
        break;
    case PrimitiveKind::Circle:
        for (const CircleShape& c : workload.circles) {
            file.set_color(c.color);
            file.circle({c.x + 0.5, c.y + 0.5}, c.radius);
        }
        break;
    case PrimitiveKind::FilledCircle:
        for (const CircleShape& c : workload.circles) {
            file.set_fill(FillStyle::Solid, c.color);
            file.fill_circle({c.x + 0.5, c.y + 0.5}, c.radius);
        }
        break;
    case PrimitiveKind::Bar:
        for (const RectShape& r : workload.rects) {
            file.set_fill(FillStyle::Solid, r.color);
            file.bar({static_cast<double>(r.x), static_cast<double>(r.y)},
                     {static_cast<double>(r.x + r.width), static_cast<double>(r.y + r.height)});
        }
        break;
    case PrimitiveKind::Clear:
    case PrimitiveKind::Star:
        break;
    }
    file.close_segment();
    return file;
}

DisplayFile record_scene(const Workload& workload, const SceneState& state) {
    DisplayFile file;
    std::size_t points = 0;
    for (const StarObject& o : workload.objects) {
        points += o.outline.size();
    }
    file.reserve(2 * workload.objects.size(), 2 * points);
    for (std::size_t i = 0; i < workload.objects.size(); ++i) {
        const auto name = static_cast<SegmentName>(i + 1);
        file.create_segment(name);
        file.set_color(workload.objects[i].color);
        file.polyline(workload.objects[i].outline);
        file.close_segment();
        file.set_transform(name, state.transform(i));
    }
    return file;
}

void pose_scene(DisplayFile& file, const SceneState& state, std::span<const std::size_t> moved) {
    for (const std::size_t i : moved) {
        file.set_transform(static_cast<SegmentName>(i + 1), state.transform(i));
    }
}

} // namespace df::bench
