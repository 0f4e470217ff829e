// The standard benchmark workloads W1…W7 of shared/bench/workloads.md as plain data, their
// generator (splitmix64, seed 20240601), the retained-scene state of W6/W7, and the builders
// that record a workload into a df::DisplayFile.
//
// Coordinates are device pixels on a 1920x1080 frame, origin bottom-left, y up (the project's
// device space). An implementation whose y runs down (Cairo, SDL2) draws the same picture with
// y' = height - y for continuous geometry (polygon vertices), which maps pixel centres to pixel
// centres, and with row height - 1 - y for a point that names pixel (x, y) (line end points,
// circle centres, rectangle rows); see docs/performance-race.md.
#pragma once

#include <df/color.hpp>
#include <df/display_file.hpp>
#include <df/geometry.hpp>
#include <df/transform.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace df::bench {

inline constexpr int frame_width = 1920;
inline constexpr int frame_height = 1080;
inline constexpr std::uint64_t workload_seed = 20240601;

// splitmix64 exactly as workloads.md gives it.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed = workload_seed) : state_(seed) {}

    std::uint64_t next() {
        state_ += 0x9E3779B97F4A7C15u;
        std::uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
        return z ^ (z >> 31);
    }
    // lo + next() % (hi - lo + 1): lo … hi inclusive.
    int range(int lo, int hi) {
        const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
        return lo + static_cast<int>(next() % span);
    }
    // (next() >> 11) / 2^53, in [0, 1).
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    // One draw: 0xFF000000 | (next() & 0xFFFFFF) | 0x404040, opaque and never too dark.
    Color color() {
        return {0xFF000000u | static_cast<std::uint32_t>(next() & 0xFFFFFFu) | 0x404040u};
    }

private:
    std::uint64_t state_;
};

enum class WorkloadId : std::uint8_t { W1, W1c, W2, W3, W4o, W4f, W5c, W5r, W6, W7 };

inline constexpr WorkloadId all_workloads[] = {
    WorkloadId::W1,  WorkloadId::W1c, WorkloadId::W2,  WorkloadId::W3, WorkloadId::W4o,
    WorkloadId::W4f, WorkloadId::W5c, WorkloadId::W5r, WorkloadId::W6, WorkloadId::W7};

std::string_view workload_name(WorkloadId id);

// What one primitive of a workload is, and so which field of Workload holds it.
enum class PrimitiveKind : std::uint8_t {
    Line,         // W1, W1c, W2
    Polygon,      // W3 (even-odd, solid fill, no outline)
    Circle,       // W4o (outline)
    FilledCircle, // W4f
    Clear,        // W5c
    Bar,          // W5r (filled rectangle)
    Star,         // W6, W7 (closed polyline objects of a retained scene)
};

// Full size (workloads.md) or the first 1 % of the same primitives (a smoke test).
enum class WorkloadSize : std::uint8_t { Full, Quick };

// A 1-pixel line from pixel (x0, y0) to pixel (x1, y1), both end points drawn.
struct LineSegment {
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
    Color color;
};

// vertices[first … first + count) of Workload::vertices, filled even-odd.
struct PolygonShape {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    Color color;
};

// Centred on pixel (x, y), so at the point (x + 0.5, y + 0.5); integer radius.
struct CircleShape {
    int x = 0;
    int y = 0;
    int radius = 0;
    Color color;
};

// Pixels x … x + width - 1 by y … y + height - 1 (the bar from corner (x, y) to corner
// (x + width, y + height): fills sample pixel centres).
struct RectShape {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
    Color color;
};

// A W6/W7 object: a closed polyline around its own origin (outline.front() == outline.back()),
// placed by rotation about the origin, then translation. Its angle after `moves` moves is
// angle_degrees + moves * spin_degrees.
struct StarObject {
    std::vector<Point> outline;
    Point translation;
    double angle_degrees = 0.0;
    double spin_degrees = 0.0;
    Color color;
};

struct Workload {
    WorkloadId id = WorkloadId::W1;
    PrimitiveKind kind = PrimitiveKind::Line;
    Color background = colors::black;
    std::vector<LineSegment> lines;
    std::vector<Point> vertices;
    std::vector<PolygonShape> polygons;
    std::vector<CircleShape> circles;
    std::vector<RectShape> rects;
    std::vector<StarObject> objects;
    // W6: every object moves in every frame; W7: this many (round robin).
    std::size_t moving_per_frame = 0;

    // Primitives in one picture: lines, polygons, circles, rectangles, objects (W5c: 1 clear).
    std::size_t primitive_count() const;
};

// The workload, generated from a fresh SplitMix64(workload_seed): W4o and W4f are the same
// circles, W6 and W7 the same objects. The order of draws is documented in workloads.cpp.
Workload make_workload(WorkloadId id, WorkloadSize size = WorkloadSize::Full);

// The retained scene of W6/W7 as it animates: frame 0 is the initial pose; each advance()
// moves every object (W6) or the next moving_per_frame objects in round robin (W7): object
// (k·moving_per_frame + j) mod n in the k-th advance, j = 0 … moving_per_frame - 1.
class SceneState {
public:
    explicit SceneState(const Workload& workload);

    // Goes to the next frame; returns the objects whose transform changed.
    std::span<const std::size_t> advance();
    std::int64_t frame() const { return frame_; }
    double angle_degrees(std::size_t object) const;
    // Object space → device space: rotate about the origin, then translate.
    Transform2D transform(std::size_t object) const;

private:
    const Workload* workload_;
    std::vector<std::int64_t> moves_;
    std::vector<std::size_t> moved_;
    std::int64_t frame_ = 0;
    std::size_t next_mover_ = 0;
};

// W1–W5: every primitive in segment 1, each preceded by its color (set_color for lines and
// circle outlines, set_fill(Solid, color) for polygons, filled circles and bars). W5c gives an
// empty display file: rendering it is one clear to workload.background.
DisplayFile record_primitives(const Workload& workload);

// W6/W7: object i in segment i + 1 (set_color, one polyline), with state's transform set.
DisplayFile record_scene(const Workload& workload, const SceneState& state);

// Sets the segment transforms of the objects that moved.
void pose_scene(DisplayFile& file, const SceneState& state, std::span<const std::size_t> moved);

} // namespace df::bench
