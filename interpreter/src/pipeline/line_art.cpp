// LineArt: recording a segment's opaque solid 1-pixel strokes in runs of prepared walks, and
// drawing them again.
#include "pipeline/line_art.hpp"

#include "pipeline/device_space.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <span>
#include <string_view>
#include <variant>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace df::pipeline {

namespace {

// Whether both coordinates lie strictly inside ±2^30 (false for NaN): what a prepared vertex
// holds.
bool inside_prepared_range(Point p) {
    constexpr double limit = raster::prepared_coordinate_limit;
    return std::fabs(p.x) < limit && std::fabs(p.y) < limit;
}

// floor(v) for |v| < 2^30 (pixel_of there), without std::floor's library call.
std::int32_t floor_to_int32(double v) {
    const auto truncated = static_cast<std::int32_t>(v);
    return static_cast<double>(truncated) > v ? truncated - 1 : truncated;
}

// The pixels of the device points to_device.apply(world point j) of values (x0 y0 x1 y1 …) in
// x[j] and y[j]; false when one lies beyond ±2^30. Both coordinates at once (SSE2): the same
// products and sums in the same order as Transform2D::apply, so the same doubles as the walk's.
bool mapped_pixels(std::span<const double> values, const Transform2D& to_device, std::int32_t* x,
                   std::int32_t* y) {
    const std::size_t count = values.size() / 2;
#if defined(__SSE2__)
    const __m128d along_x = _mm_set_pd(to_device.d(), to_device.a());
    const __m128d along_y = _mm_set_pd(to_device.e(), to_device.b());
    const __m128d offset = _mm_set_pd(to_device.f(), to_device.c());
    const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFF));
    const __m128d limit = _mm_set1_pd(raster::prepared_coordinate_limit);
    for (std::size_t j = 0; j < count; ++j) {
        const __m128d world = _mm_loadu_pd(values.data() + 2 * j);
        const __m128d p = _mm_add_pd(_mm_add_pd(_mm_mul_pd(along_x, _mm_unpacklo_pd(world, world)),
                                                _mm_mul_pd(along_y, _mm_unpackhi_pd(world, world))),
                                     offset);
        if (_mm_movemask_pd(_mm_cmplt_pd(_mm_and_pd(p, magnitude), limit)) != 3) {
            return false;
        }
        // floor: the truncation, less one where it lies above the value.
        const __m128i truncated = _mm_cvttpd_epi32(p);
        const __m128i above =
            _mm_castpd_si128(_mm_cmpgt_pd(_mm_cvtepi32_pd(truncated), p)); // 64-bit masks
        const __m128i pixel =
            _mm_add_epi32(truncated, _mm_shuffle_epi32(above, _MM_SHUFFLE(3, 1, 2, 0)));
        x[j] = _mm_cvtsi128_si32(pixel);
        y[j] = _mm_cvtsi128_si32(_mm_shuffle_epi32(pixel, _MM_SHUFFLE(1, 1, 1, 1)));
    }
#else
    for (std::size_t j = 0; j < count; ++j) {
        const Point p = to_device.apply({values[2 * j], values[2 * j + 1]});
        if (!inside_prepared_range(p)) {
            return false;
        }
        x[j] = floor_to_int32(p.x);
        y[j] = floor_to_int32(p.y);
    }
#endif
    return true;
}

// The Sink of a recording walk: strokes become runs, anything else ends the recording. Also
// fed by record_line_art's direct path (add).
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
        add(points.size(), stroke, closure, points.empty() ? Point{} : points[0],
            [points](std::size_t start, std::size_t n, std::int32_t* x, std::int32_t* y) {
                for (std::size_t j = 0; j < n; ++j) {
                    const Point p = points[start + j];
                    if (!inside_prepared_range(p)) {
                        return false;
                    }
                    x[j] = floor_to_int32(p.x);
                    y[j] = floor_to_int32(p.y);
                }
                return true;
            });
    }

    // A polyline of `count` points in `stroke` from `first`: pixels(start, n, x, y) puts the
    // pixels of points start … start + n - 1 in x[0 … n - 1] and y[0 … n - 1], false when one
    // lies beyond ±2^30 (or is NaN).
    template <class Pixels>
    void add(std::size_t count, const raster::Stroke& stroke, raster::PolylineClosure closure,
             Point first_point, Pixels&& pixels) {
        if (!ok_ || count == 0) {
            return;
        }
        std::vector<raster::PreparedVertex>& points = art_.points;
        if (!raster::thin_opaque_solid(stroke) || points.size() + count + 1 > max_line_art_points) {
            fail();
            return;
        }
        argb_ = stroke.color.argb;
        algorithm_ = stroke.algorithm;
        raster::PreparedVertex first;
        if (!vertex(first_point, first)) {
            return;
        }
        // A line that goes on from the end of the last run, in its colour, extends it (a
        // drawing of line instructions from the pen); else the points start a run.
        if (!continues_last_run(first)) {
            start_run(first);
        }
        const LineAlgorithm algorithm = algorithm_;
        // In pieces of up to `piece` lines: their pixels, their set-ups four at a time
        // (raster::prepare_lines), then the vertices, written in place (with room for the
        // copies that start runs) with the run's count in a local: push_back would reload the
        // vector's ends after every store.
        constexpr std::size_t piece = 64;
        std::array<std::int32_t, piece + 1> xs;
        std::array<std::int32_t, piece + 1> ys;
        std::array<std::uint32_t, piece> walks;
        std::array<raster::PreparedForm, piece> forms;
        const std::size_t size = points.size();
        points.resize(size + count + count / line_art_run + 1);
        raster::PreparedVertex* const data = points.data();
        raster::PreparedVertex* last = data + size - 1; // the run's last vertex
        LineArt::Run* run = &art_.runs.back();
        std::uint32_t run_count = run->count;
        for (std::size_t start = 1; start < count; start += piece) {
            const std::size_t n = std::min(piece, count - start);
            xs[0] = last->x;
            ys[0] = last->y;
            if (!pixels(start, n, xs.data() + 1, ys.data() + 1)) {
                fail();
                return; // the recording is dropped
            }
            raster::prepare_lines(xs.data(), ys.data(), n + 1, algorithm, walks.data(),
                                  forms.data());
            for (std::size_t j = 0; j < n; ++j) {
                // Runs share their end points: a full run's last point starts the next.
                if (run_count == line_art_run + 1) {
                    run->count = run_count;
                    const raster::PreparedVertex copy{last->x, last->y};
                    *++last = copy;
                    LineArt::Run next;
                    next.first = static_cast<std::uint32_t>(last - data);
                    next.argb = argb_;
                    next.algorithm = algorithm;
                    art_.runs.push_back(next);
                    run = &art_.runs.back();
                    run_count = 1;
                }
                last->walk = walks[j];
                last->form = forms[j];
                assert(last + 1 < data + points.size());
                *++last = raster::PreparedVertex{xs[j + 1], ys[j + 1]};
                ++run_count;
            }
        }
        run->count = run_count;
        points.resize(static_cast<std::size_t>(last + 1 - data));
        open_run_ = true;
        if (closure == raster::PolylineClosure::Closed && count >= 2) {
            start_run(points.back());
            raster::prepare_line(points.back(), first, algorithm);
            points.push_back(first);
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
    bool continues_last_run(const raster::PreparedVertex& first) const {
        if (art_.runs.empty() || !open_run_) {
            return false;
        }
        const LineArt::Run& last = art_.runs.back();
        const raster::PreparedVertex& end = art_.points.back();
        return last.argb == argb_ && last.algorithm == algorithm_ && end.x == first.x &&
               end.y == first.y;
    }
    void start_run(raster::PreparedVertex first) {
        LineArt::Run run;
        run.first = static_cast<std::uint32_t>(art_.points.size());
        run.count = 1;
        run.argb = argb_;
        run.algorithm = algorithm_;
        first.walk = 0;
        first.form = raster::PreparedForm::Fine;
        art_.points.push_back(first);
        art_.runs.push_back(run);
    }
    // The vertex of a device point; false (the recording failed) beyond ±2^30 or NaN.
    bool vertex(Point p, raster::PreparedVertex& v) {
        if (!inside_prepared_range(p)) {
            fail();
            return false;
        }
        v.x = floor_to_int32(p.x);
        v.y = floor_to_int32(p.y);
        return true;
    }
    void fail() { ok_ = false; }

    LineArt& art_;
    bool ok_ = true;
    bool open_run_ = false; // the last run ends where a following line would start
    std::uint32_t argb_ = 0;
    LineAlgorithm algorithm_ = LineAlgorithm::Bresenham;
};

// The segment recorded without the walk when it holds only colours (and pick ids) and
// polylines: each point mapped by to_device.apply as the walk's device_points maps it, in the
// stroke the walk would give it from the default state. False when it holds anything else
// (nothing recorded yet then).
bool record_polylines(const SegmentView& segment, const Transform2D& to_device,
                      LineArtRecorder& recorder) {
    for (const Instruction& instruction : segment.instructions) {
        if (!std::holds_alternative<op::SetColor>(instruction) &&
            !std::holds_alternative<op::Polyline>(instruction) &&
            !std::holds_alternative<op::SetPickId>(instruction)) {
            return false;
        }
    }
    const AttributeState initial{};
    raster::Stroke stroke{initial.color, line_style_mask(initial.line_style, initial.line_pattern),
                          static_cast<int>(initial.line_width), initial.line_algorithm};
    for (const Instruction& instruction : segment.instructions) {
        if (const auto* color = std::get_if<op::SetColor>(&instruction)) {
            stroke.color = color->color;
        } else if (const auto* polyline = std::get_if<op::Polyline>(&instruction)) {
            const std::span<const double> values = segment[polyline->points];
            if (values.size() < 2) {
                continue;
            }
            recorder.add(values.size() / 2, stroke, raster::PolylineClosure::Open,
                         to_device.apply({values[0], values[1]}),
                         [values, &to_device](std::size_t start, std::size_t n, std::int32_t* x,
                                              std::int32_t* y) {
                             return mapped_pixels(values.subspan(2 * start, 2 * n), to_device, x,
                                                  y);
                         });
        }
    }
    return true;
}

} // namespace

bool record_line_art(const SegmentView& segment, const Transform2D& to_device, Color background,
                     const clip::ClipRect& visible, LineArt& art) {
    art.clear();
    LineArtRecorder recorder(art);
    if (!record_polylines(segment, to_device, recorder)) {
        SegmentWalker walker(segment, to_device, background, visible, recorder);
        for (std::size_t i = 0; i < segment.instructions.size() && recorder.ok(); i += 64) {
            walker.walk(i, i + 64);
        }
    }
    if (!recorder.ok()) {
        art.clear();
        return false;
    }
    for (LineArt::Run& run : art.runs) {
        const raster::PreparedVertex* p = art.points.data() + run.first;
        raster::DeviceBox box{p[0].x, p[0].y, p[0].x, p[0].y};
        for (std::uint32_t i = 1; i < run.count; ++i) {
            box.x0 = std::min(box.x0, p[i].x);
            box.x1 = std::max(box.x1, p[i].x);
            box.y0 = std::min(box.y0, p[i].y);
            box.y1 = std::max(box.y1, p[i].y);
        }
        // A Bresenham or DDA walk stays inside the box of its end pixels.
        run.box = box;
    }
    return true;
}

void draw_line_art(const LineArt& art, raster::Canvas& canvas) {
    const raster::DeviceBox clip = canvas.clip();
    if (clip.empty()) {
        return;
    }
    const raster::PreparedVertex* points = art.points.data();
    raster::PreparedCanvas prepared(canvas);
    for (const LineArt::Run& run : art.runs) {
        const raster::DeviceBox& b = run.box;
        if (b.x1 < clip.x0 || b.x0 > clip.x1 || b.y1 < clip.y0 || b.y0 > clip.y1) {
            continue;
        }
        const bool inside =
            b.x0 >= clip.x0 && b.x1 <= clip.x1 && b.y0 >= clip.y0 && b.y1 <= clip.y1;
        prepared.stroke(std::span<const raster::PreparedVertex>(points + run.first, run.count),
                        run.argb, run.algorithm,
                        inside ? raster::Containment::Inside : raster::Containment::Across);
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
    prefetch(art.points.data(), art.points.size() * sizeof(raster::PreparedVertex));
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
