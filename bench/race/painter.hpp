// The race's common ground: Painter, the interface every implementation (ours, the textbook
// baseline, Cairo, SDL2) runs a workload through, and PixelScene, the W6/W7 scene as device
// pixels with the damage rectangles of an incremental redraw, which the peers share.
#pragma once

#include "workloads/workloads.hpp"

#include <df/framebuffer.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace df::bench {

// Read-only pixels of a finished picture: ARGB, memory row 0 at the top, stride in pixels.
struct PictureView {
    const std::uint32_t* pixels = nullptr;
    int width = 0;
    int height = 0;
    std::ptrdiff_t stride = 0;
};

class Painter {
public:
    virtual ~Painter() = default;
    virtual std::string_view name() const = 0;
    // False where the implementation has no such primitive (SDL2: even-odd polygons).
    virtual bool supports(PrimitiveKind kind) const = 0;
    // Untimed: takes the workload (records a display file; W7 draws its first full frame).
    // The workload outlives the painter's use of it.
    virtual void prepare(const Workload& workload) = 0;
    // One timed unit: W1–W5r the whole picture (a clear, then every primitive); W5c one clear;
    // W6/W7 one frame (advance the scene, redraw). Finished when it returns (flushed).
    virtual void run() = 0;
    // W6/W7 only, untimed: clears and draws the whole scene at its current pose, so that W7's
    // incremental picture can be checked against it.
    virtual void redraw_scene() = 0;
    virtual PictureView picture() const = 0;
    // Anything worth printing under the tables about the last unit (empty: nothing).
    virtual std::string note() const { return {}; }
};

// threads: 1 ("ours") or more ("ours-2t" for 2), see our_painter.cpp.
std::unique_ptr<Painter> make_our_painter(unsigned threads);
// Whole: cleared and drawn whole; Bands: always in bands; InOrder: as "ours" (bands when the
// probe says so) but every band drawn in order, without painting opaque fills front to back.
enum class OurLayout : std::uint8_t { Whole, Bands, InOrder };
std::unique_ptr<Painter> make_our_layout_painter(OurLayout layout);
std::unique_ptr<Painter> make_textbook_painter();
enum class CairoAntialias : std::uint8_t { None, Default };
std::unique_ptr<Painter> make_cairo_painter(CairoAntialias antialias);
std::unique_ptr<Painter> make_sdl_painter();
std::string cairo_version();
std::string sdl_version();

// Inclusive device-pixel box (origin bottom-left, y up).
struct PixelBox {
    int x0 = 0;
    int y0 = 0;
    int x1 = -1;
    int y1 = -1;
    bool empty() const { return x0 > x1 || y0 > y1; }
    bool intersects(const PixelBox& o) const {
        return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
    }
};

struct PixelPoint {
    int x = 0;
    int y = 0;
};

// The midpoint circle (Hearn & Baker; p0 = 1 - r, then p += 2x + 1 or, stepping y down too,
// p += 2(x - y) + 1): visit(x, y) for the points of the octant from (0, r) to x = y; the other
// seven follow by symmetry. The textbook baseline and the SDL2 path share it, so their circles
// are the same pixels.
template <class Visit>
void circle_octant(int radius, Visit&& visit) {
    int x = 0;
    int y = radius;
    int p = 1 - radius;
    while (x <= y) {
        visit(x, y);
        ++x;
        if (p < 0) {
            p += 2 * x + 1;
        } else {
            --y;
            p += 2 * (x - y) + 1;
        }
    }
}

// The filled disc of the same circle as one span per row: emit(dy, half) for dy = -r … r, the
// row's pixels running from -half to +half about the centre (the widest octant point on that
// row, so each pixel is written once). half_widths is scratch space.
template <class Emit>
void circle_spans(int radius, std::vector<int>& half_widths, Emit&& emit) {
    half_widths.assign(static_cast<std::size_t>(radius) + 1, 0);
    circle_octant(radius, [&](int x, int y) {
        auto& a = half_widths[static_cast<std::size_t>(x)];
        auto& b = half_widths[static_cast<std::size_t>(y)];
        a = a > y ? a : y;
        b = b > x ? b : x;
    });
    for (int dy = -radius; dy <= radius; ++dy) {
        emit(dy, half_widths[static_cast<std::size_t>(dy < 0 ? -dy : dy)]);
    }
}

// W6/W7 for an application that transforms its own geometry: every object's outline at its
// current pose as the pixels its vertices name (floor of the transformed point), and its box:
// those pixels' bounds padded by 2 (an antialiased stroke reaches a pixel past its path).
// advance() moves the scene on and lists the damage: for each moved object the union of its
// old and new boxes, cut to the frame.
class PixelScene {
public:
    PixelScene() = default;
    explicit PixelScene(const Workload& workload);

    void advance();
    std::size_t size() const { return boxes_.size(); }
    std::span<const PixelPoint> outline(std::size_t object) const;
    const PixelBox& box(std::size_t object) const { return boxes_[object]; }
    Color color(std::size_t object) const { return workload_->objects[object].color; }
    std::span<const PixelBox> damage() const { return damage_; }

private:
    void place(std::size_t object);

    const Workload* workload_ = nullptr;
    std::optional<SceneState> state_;
    std::size_t points_per_object_ = 0;
    std::vector<PixelPoint> points_;
    std::vector<PixelBox> boxes_;
    std::vector<PixelBox> damage_;
};

} // namespace df::bench
