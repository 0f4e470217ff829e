// LineArt: recording a segment's opaque solid 1-pixel strokes in runs, and drawing them again.
#include "pipeline/line_art.hpp"

#include "pipeline/device_space.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

namespace df::pipeline {

namespace {

// The Sink of a recording walk: strokes become runs, anything else ends the recording.
class LineArtRecorder {
public:
    explicit LineArtRecorder(LineArt& art) : art_(art) {}

    bool ok() const { return ok_; }

    void pick_id(std::int32_t) {}

    void polyline(std::span<const Point> points, raster::PolylineClosure closure,
                  const raster::Stroke& stroke, int&) {
        shape(points, closure, stroke);
    }
    void shape(std::span<const Point> points, raster::PolylineClosure closure,
               const raster::Stroke& stroke) {
        if (!ok_ || points.empty()) {
            return;
        }
        if (!raster::thin_opaque_solid(stroke) ||
            !std::all_of(points.begin(), points.end(), raster::inside_exact_range) ||
            art_.points.size() + points.size() + 1 > max_line_art_points) {
            fail();
            return;
        }
        // A line that goes on from the end of the last run, in its colour, extends it (a
        // drawing of line instructions from the pen); else the points start a run.
        if (!continues_last_run(points[0], stroke)) {
            start_run(points[0], stroke);
        }
        // Runs share their end points: a full run's last point starts the next.
        for (const Point& p : points.subspan(1)) {
            if (art_.runs.back().count == line_art_run + 1) {
                start_run(art_.points.back(), stroke);
            }
            art_.points.push_back(p);
            ++art_.runs.back().count;
        }
        open_run_ = true;
        if (closure == raster::PolylineClosure::Closed && points.size() >= 2) {
            start_run(points.back(), stroke);
            art_.points.push_back(points[0]);
            ++art_.runs.back().count;
            open_run_ = false; // its end is the first point, not the pen
        }
    }

    void area(std::span<const Point>, const AreaStyle&) { fail(); }
    void box(Point, Point, const raster::Paint&) { fail(); }
    void conic(const DeviceConic&, ConicPart, const AreaStyle&, const raster::Stroke&, Filled) {
        fail();
    }
    void dot(Point, Color) { fail(); }
    void marker(Point, MarkerType, Color) { fail(); }
    void text(Point, std::string_view, int, TextDirection, Color) { fail(); }
    void flood(Point, const raster::Paint&) { fail(); }
    void boundary(Point, Color, const raster::Paint&) { fail(); }

private:
    bool continues_last_run(Point first, const raster::Stroke& stroke) const {
        if (art_.runs.empty() || !open_run_) {
            return false;
        }
        const LineArt::Run& last = art_.runs.back();
        const Point end = art_.points.back();
        return last.argb == stroke.color.argb && last.algorithm == stroke.algorithm &&
               end.x == first.x && end.y == first.y;
    }
    void start_run(Point first, const raster::Stroke& stroke) {
        LineArt::Run run;
        run.first = static_cast<std::uint32_t>(art_.points.size());
        run.count = 1;
        run.argb = stroke.color.argb;
        run.algorithm = stroke.algorithm;
        art_.points.push_back(first);
        art_.runs.push_back(run);
    }
    void fail() { ok_ = false; }

    LineArt& art_;
    bool ok_ = true;
    bool open_run_ = false; // the last run ends where a following line would start
};

} // namespace

bool record_line_art(const SegmentView& segment, const Transform2D& to_device, Color background,
                     const clip::ClipRect& visible, LineArt& art) {
    art.clear();
    LineArtRecorder recorder(art);
    SegmentWalker walker(segment, to_device, background, visible, recorder);
    for (std::size_t i = 0; i < segment.instructions.size() && recorder.ok(); i += 64) {
        walker.walk(i, i + 64);
    }
    if (!recorder.ok()) {
        art.clear();
        return false;
    }
    for (LineArt::Run& run : art.runs) {
        const Point* p = art.points.data() + run.first;
        double x0 = p[0].x, x1 = p[0].x, y0 = p[0].y, y1 = p[0].y;
        for (std::uint32_t i = 1; i < run.count; ++i) {
            x0 = std::min(x0, p[i].x);
            x1 = std::max(x1, p[i].x);
            y0 = std::min(y0, p[i].y);
            y1 = std::max(y1, p[i].y);
        }
        // A Bresenham or DDA walk stays inside the box of its end pixels.
        run.box = {pixel_of(x0), pixel_of(y0), pixel_of(x1), pixel_of(y1)};
    }
    return true;
}

void draw_line_art(const LineArt& art, raster::Canvas& canvas) {
    const raster::DeviceBox clip = canvas.clip();
    if (clip.empty()) {
        return;
    }
    const Point* points = art.points.data();
    for (const LineArt::Run& run : art.runs) {
        const raster::DeviceBox& b = run.box;
        if (b.x1 < clip.x0 || b.x0 > clip.x1 || b.y1 < clip.y0 || b.y0 > clip.y1) {
            continue;
        }
        raster::stroke_shape(canvas, std::span<const Point>(points + run.first, run.count),
                             raster::PolylineClosure::Open,
                             raster::Stroke{Color{run.argb}, 0xFFFF, 1, run.algorithm});
    }
}

void prefetch_line_art(const LineArt& art) {
    constexpr std::size_t line = 64; // bytes
    const auto prefetch = [](const void* data, std::size_t bytes) {
        const auto* first = static_cast<const unsigned char*>(data);
        for (std::size_t offset = 0; offset < bytes; offset += line) {
            __builtin_prefetch(first + offset);
        }
    };
    prefetch(art.runs.data(), art.runs.size() * sizeof(LineArt::Run));
    prefetch(art.points.data(), art.points.size() * sizeof(Point));
}

DeviceBounds bounds_of(const LineArt& art, const DeviceSpace& space) {
    if (art.runs.empty()) {
        return DeviceBounds{};
    }
    raster::DeviceBox all = art.runs.front().box;
    for (const LineArt::Run& run : art.runs) {
        all = {std::min(all.x0, run.box.x0), std::min(all.y0, run.box.y0),
               std::max(all.x1, run.box.x1), std::max(all.y1, run.box.y1)};
    }
    // BoundsSink pads a thin stroke's points by one pixel (the boxes are pixel_of values,
    // within ±2^30, so padding them cannot overflow).
    const raster::DeviceBox& clip = space.clip_pixels;
    const DeviceBounds b{static_cast<int>(std::max<long long>(all.x0 - 1LL, clip.x0)),
                         static_cast<int>(std::max<long long>(all.y0 - 1LL, clip.y0)),
                         static_cast<int>(std::min<long long>(all.x1 + 1LL, clip.x1)),
                         static_cast<int>(std::min<long long>(all.y1 + 1LL, clip.y1))};
    return b.empty() ? DeviceBounds{} : b;
}

} // namespace df::pipeline
