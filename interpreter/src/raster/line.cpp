// Lines on a Canvas: device-space segments turned into integer walks, clipped by step range
// (never by walking the invisible part), and the pixel loops for thin and wide, solid and
// patterned, opaque and translucent lines and polylines.
#include "raster/line.hpp"

#include "clip/cohen_sutherland.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace df::raster {

namespace {

__extension__ using Wide = __int128;

constexpr std::int64_t small_value = std::int64_t{1} << 30;

// The fixed-point walk is exact below 2^20 steps (frames are at most 16384 pixels wide).
constexpr std::int64_t opaque_walk_limit = std::int64_t{1} << 20;

// The first step k with offset(k) >= o, for 1 <= o <= rise: 2·k·rise + bias >= 2·steps·o.
std::int64_t first_step_reaching(const LineWalk& w, std::int64_t o) {
    if (w.steps < small_value && o < small_value) {
        const std::int64_t numerator = 2 * w.steps * o - w.bias; // > 0 as bias <= steps
        const std::int64_t denominator = 2 * w.rise;
        return (numerator + denominator - 1) / denominator;
    }
    const Wide numerator = Wide{2} * w.steps * o - w.bias;
    const Wide denominator = Wide{2} * w.rise;
    return static_cast<std::int64_t>((numerator + denominator - 1) / denominator);
}

// The last step k with offset(k) <= o, for 0 <= o < rise: 2·k·rise + bias < 2·steps·(o + 1).
std::int64_t last_step_within(const LineWalk& w, std::int64_t o) {
    if (w.steps < small_value && o < small_value) {
        return (2 * w.steps * (o + 1) - 1 - w.bias) / (2 * w.rise); // numerator >= 0
    }
    const Wide numerator = Wide{2} * w.steps * (o + 1) - 1 - w.bias;
    return static_cast<std::int64_t>(numerator / (Wide{2} * w.rise));
}

} // namespace

StepRange steps_inside(const LineWalk& w, const WideBox& box) {
    const bool x_major = w.major_axis == Axis::X;
    const std::int64_t major_lo = x_major ? box.x0 : box.y0;
    const std::int64_t major_hi = x_major ? box.x1 : box.y1;
    const std::int64_t minor_lo = x_major ? box.y0 : box.x0;
    const std::int64_t minor_hi = x_major ? box.y1 : box.x1;
    StepRange range{0, w.steps};
    if (w.major_sign > 0) {
        range.first = std::max(range.first, major_lo - w.major_start);
        range.last = std::min(range.last, major_hi - w.major_start);
    } else {
        range.first = std::max(range.first, w.major_start - major_hi);
        range.last = std::min(range.last, w.major_start - major_lo);
    }
    // The offsets (0 … rise) that put the minor coordinate inside the box.
    const std::int64_t offset_lo =
        w.minor_sign > 0 ? minor_lo - w.minor_start : w.minor_start - minor_hi;
    const std::int64_t offset_hi =
        w.minor_sign > 0 ? minor_hi - w.minor_start : w.minor_start - minor_lo;
    if (range.empty() || offset_hi < 0 || offset_lo > w.rise || offset_lo > offset_hi) {
        return {0, -1};
    }
    if (offset_lo > 0) {
        range.first = std::max(range.first, first_step_reaching(w, offset_lo));
    }
    if (offset_hi < w.rise) {
        range.last = std::min(range.last, last_step_within(w, offset_hi));
    }
    return range;
}

namespace {

// ---------------------------------------------------------------------------------------------
// From device-space doubles to an integer walk.

enum class SegmentKind : std::uint8_t { NotFinite, Outside, Walk };

struct SegmentPlan {
    SegmentKind kind = SegmentKind::NotFinite;
    LineWalk walk;
    // Pattern steps from the segment's first pixel to walk step 0 (0 unless the far end was cut).
    std::int64_t start_index = 0;
    // Pattern steps from the segment's first pixel to its last: the walk's steps when exact;
    // for an astronomically long segment 16 + (steps mod 16), which is all the phase needs.
    std::int64_t length = 0;
};

bool finite(Point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

bool within_exact_limit(Point p) {
    return std::fabs(p.x) <= exact_coordinate_limit && std::fabs(p.y) <= exact_coordinate_limit;
}

// floor(v) for |v| <= 2^40 + 1; cheaper than std::floor, which may be a library call.
std::int64_t floor_to_int64(double v) {
    const auto truncated = static_cast<std::int64_t>(v);
    return static_cast<double>(truncated) > v ? truncated - 1 : truncated;
}

// A whole non-negative step count given as a double, reduced to 16 + (count mod 16).
std::int64_t reduced_steps(double count) {
    if (!std::isfinite(count)) {
        return 16;
    }
    return 16 + static_cast<std::int64_t>(std::fmod(count, 16.0));
}

SegmentPlan plan_segment(Point a, Point b, LineAlgorithm algorithm) {
    SegmentPlan plan;
    if (!finite(a) || !finite(b)) {
        return plan;
    }
    if (within_exact_limit(a) && within_exact_limit(b)) {
        plan.kind = SegmentKind::Walk;
        plan.walk = line_walk(floor_to_int64(a.x), floor_to_int64(a.y), floor_to_int64(b.x),
                              floor_to_int64(b.y), algorithm);
        plan.length = plan.walk.steps;
        return plan;
    }
    // Far end points: cut the segment to the box ±2^40, which holds every clip box with a wide
    // margin, and walk what is left. The pattern position is carried over in double.
    const double ax = std::floor(a.x);
    const double ay = std::floor(a.y);
    plan.length =
        reduced_steps(std::max(std::fabs(std::floor(b.x) - ax), std::fabs(std::floor(b.y) - ay)));
    constexpr double limit = exact_coordinate_limit;
    const auto cut = clip::cohen_sutherland({a, b}, clip::Rect{-limit, -limit, limit, limit});
    if (!cut) {
        plan.kind = SegmentKind::Outside;
        return plan;
    }
    plan.kind = SegmentKind::Walk;
    plan.walk = line_walk(floor_to_int64(cut->a.x), floor_to_int64(cut->a.y),
                          floor_to_int64(cut->b.x), floor_to_int64(cut->b.y), algorithm);
    const double skipped = plan.walk.major_axis == Axis::X ? std::fabs(std::floor(cut->a.x) - ax)
                                                           : std::fabs(std::floor(cut->a.y) - ay);
    plan.start_index = reduced_steps(skipped);
    return plan;
}

// ---------------------------------------------------------------------------------------------
// Thin (1-pixel) walks straight on the canvas memory.

std::ptrdiff_t row_stride(const Canvas& canvas) {
    return canvas.height() >= 2 ? canvas.row(0) - canvas.row(1) : 0;
}

constexpr std::uint16_t rotate_left(std::uint16_t bits, int count) {
    count &= 15;
    return static_cast<std::uint16_t>((bits << count) | (bits >> ((16 - count) & 15)));
}

// Walks the visible steps `range` of w (every pixel inside the clip box), calling
// pixel(std::uint32_t&) on each: the Bresenham loop with the minor step made branch-free,
// since the step pattern of a random line is unpredictable.
template <class Pixel>
void walk_pixels(const Canvas& canvas, const LineWalk& w, StepRange range, Pixel&& pixel) {
    const WalkStart start = walk_start(w, range.first);
    const std::int64_t major = w.major_start + w.major_sign * range.first;
    const std::int64_t minor = w.minor_start + w.minor_sign * start.offset;
    const bool x_major = w.major_axis == Axis::X;
    const std::int64_t x = x_major ? major : minor;
    const std::int64_t y = x_major ? minor : major;
    assert(canvas.clip().contains(static_cast<int>(x), static_cast<int>(y)));
    const std::ptrdiff_t stride = row_stride(canvas);
    std::uint32_t* const top = canvas.row(canvas.height() - 1);
    // Device y grows upwards, memory rows downwards.
    std::ptrdiff_t index = (canvas.height() - 1 - y) * stride + x;
    const std::ptrdiff_t major_delta = x_major ? w.major_sign : -w.major_sign * stride;
    const std::ptrdiff_t minor_delta = x_major ? -w.minor_sign * stride : w.minor_sign;
    std::int64_t count = range.last - range.first + 1;
    if (w.rise == 0) {
        for (; count > 0; --count, index += major_delta) {
            pixel(top[index]);
        }
        return;
    }
    const std::int64_t two_rise = 2 * w.rise;
    const std::int64_t two_steps = 2 * w.steps;
    std::int64_t decision = start.decision;
    for (; count > 0; --count) {
        pixel(top[index]);
        decision += two_rise;
        const std::int64_t step = ~(decision >> 63); // all ones when decision >= 0
        index += major_delta + (minor_delta & step);
        decision -= two_steps & step;
    }
}

// Steps range.first … range.last of w (every pixel inside the clip box; steps < 2^20) in one
// opaque colour: the fixed-point walk of opaque_walk_memory, started at range.first directly.
// After k steps its accumulator is k·F + A (mod 2^64 in the 64-bit walk) and the minor offset,
// the carries so far, is the part above the fraction, exact for every k (see
// opaque_walk_memory), so one product (64 x 64 -> 128-bit in the 64-bit walk) gives the state
// at any step. A clipped line costs its visible pixels, with no division for the start and no
// decision variable.
void opaque_walk_steps(const Canvas& canvas, const LineWalk& w, StepRange range,
                       std::uint32_t value) {
    assert(!range.empty() && w.steps < (std::int64_t{1} << 20));
    const bool x_major = w.major_axis == Axis::X;
    const std::ptrdiff_t stride = row_stride(canvas);
    std::uint32_t* const bottom = canvas.row(0);
    if (w.rise == 0 && x_major) {
        const std::int64_t x0 = w.major_start + w.major_sign * range.first;
        const std::int64_t x1 = w.major_start + w.major_sign * range.last;
        fill_pixels(bottom - w.minor_start * stride + std::min(x0, x1),
                    static_cast<int>(range.last - range.first) + 1, value);
        return;
    }
    const auto steps = static_cast<std::uint64_t>(w.steps);
    const std::uint64_t toward = std::uint64_t{0} - (w.bias != w.steps); // the tie towards a
    // Memory deltas of a major and a minor step (device y up, memory rows down).
    const std::ptrdiff_t x_sign = x_major ? w.major_sign : w.minor_sign;
    const std::ptrdiff_t y_sign = x_major ? w.minor_sign : w.major_sign;
    const std::ptrdiff_t major_delta = x_major ? x_sign : -y_sign * stride;
    const std::ptrdiff_t minor_delta = x_major ? -y_sign * stride : x_sign;
    if (steps < fine_walk_limit) {
        // The 44-bit walk of opaque_walk_memory; its state at step k, k·F + A < 2^58, is one
        // 64-bit product away.
        const ShortStepReciprocal reciprocal = fine_reciprocal(steps);
        const std::uint64_t step = static_cast<std::uint64_t>(w.rise) * reciprocal.unit;
        const std::uint64_t start =
            (std::uint64_t{1} << (fine_fraction_bits - 1)) - (reciprocal.half_over_steps & toward);
        const auto pixel_at = [&](std::int64_t k, std::int64_t offset) {
            const std::int64_t major = w.major_start + w.major_sign * k;
            const std::int64_t minor = w.minor_start + w.minor_sign * offset;
            const std::int64_t x = x_major ? major : minor;
            const std::int64_t y = x_major ? minor : major;
            return (x - y * stride) * static_cast<std::int64_t>(sizeof(std::uint32_t));
        };
        const std::uint64_t first = start + static_cast<std::uint64_t>(range.first) * step;
        const std::uint64_t last = start + static_cast<std::uint64_t>(range.last) * step;
        const auto last_offset = static_cast<std::int64_t>(last >> fine_fraction_bits);
        assert(canvas.clip().contains(
            static_cast<int>(x_major ? w.major_start + w.major_sign * range.last
                                     : w.minor_start + w.minor_sign * last_offset),
            static_cast<int>(x_major ? w.minor_start + w.minor_sign * last_offset
                                     : w.major_start + w.major_sign * range.last)));
        const auto base = reinterpret_cast<std::uintptr_t>(bottom);
        // The major position of step range.first at minor offset 0, maybe outside the buffer.
        const std::uintptr_t q = base + static_cast<std::uintptr_t>(pixel_at(range.first, 0));
        std::uint32_t* const end = reinterpret_cast<std::uint32_t*>(
            base + static_cast<std::uintptr_t>(pixel_at(range.last, last_offset)));
        fine_walk_pixels(q, major_delta, minor_delta, first, step,
                         static_cast<std::uint64_t>(range.last - range.first + 1), end, value);
        return;
    }
    const StepReciprocal reciprocal = step_reciprocal(steps);
    const std::uint64_t diagonal = std::uint64_t{0} - (w.rise == w.steps);
    const std::uint64_t step = (static_cast<std::uint64_t>(w.rise) * reciprocal.unit) | diagonal;
    const std::uint64_t start =
        ((std::uint64_t{1} << 63) - (reciprocal.half_over_steps & toward)) | diagonal;
    __extension__ using Unsigned128 = unsigned __int128;
    const auto state = [&](std::int64_t k) {
        return Unsigned128{static_cast<std::uint64_t>(k)} * step + start;
    };
    const auto address = [&](std::int64_t k, Unsigned128 at) {
        const auto offset = static_cast<std::int64_t>(at >> 64);
        const std::int64_t major = w.major_start + w.major_sign * k;
        const std::int64_t minor = w.minor_start + w.minor_sign * offset;
        const std::int64_t x = x_major ? major : minor;
        const std::int64_t y = x_major ? minor : major;
        assert(canvas.clip().contains(static_cast<int>(x), static_cast<int>(y)));
        return bottom - y * stride + x;
    };
    const Unsigned128 first = state(range.first);
    // The position walks as an integer: after the last pair it is one or two steps past the end.
    auto position = reinterpret_cast<std::uintptr_t>(address(range.first, first));
    std::uint32_t* const end = address(range.last, state(range.last));
    const auto major_bytes = static_cast<std::uintptr_t>(major_delta) * sizeof(std::uint32_t);
    const auto minor_bytes = static_cast<std::uintptr_t>(minor_delta) * sizeof(std::uint32_t);
    auto acc = static_cast<std::uint64_t>(first);
    const auto advance = [&] {
        const std::uint64_t next = acc + step;
        const std::uintptr_t carry = next < acc;
        acc = next;
        position += major_bytes + (minor_bytes & (std::uintptr_t{0} - carry));
    };
    // As opaque_walk_memory: pairs, then the last pixel, which an even count has just written.
    for (auto pairs = static_cast<std::uint64_t>(range.last - range.first + 1) / 2; pairs > 0;
         --pairs) {
        *reinterpret_cast<std::uint32_t*>(position) = value;
        advance();
        *reinterpret_cast<std::uint32_t*>(position) = value;
        advance();
    }
    *end = value;
}

// A horizontal span of a thin line, where a plain loop the compiler can vectorise beats the walk.
void fill_row(Canvas& canvas, int y, int x0, int x1, std::uint32_t value) {
    std::uint32_t* p = canvas.row(y);
    std::fill(p + x0, p + x1 + 1, value);
}

void draw_thin(Canvas& canvas, const LineWalk& w, StepRange range, Color color,
               std::uint16_t pattern) {
    const std::uint32_t value = color.argb;
    if (pattern == 0xFFFF) {
        if (color.opaque()) {
            if (w.rise == 0 && w.major_axis == Axis::X) {
                const auto x0 = static_cast<int>(w.major_start + w.major_sign * range.first);
                const auto x1 = static_cast<int>(w.major_start + w.major_sign * range.last);
                fill_row(canvas, static_cast<int>(w.minor_start), std::min(x0, x1),
                         std::max(x0, x1), value);
                return;
            }
            walk_pixels(canvas, w, range, [value](std::uint32_t& p) { p = value; });
        } else {
            walk_pixels(canvas, w, range, [value](std::uint32_t& p) { p = blend_over(p, value); });
        }
        return;
    }
    std::uint16_t bits = pattern;
    if (color.opaque()) {
        walk_pixels(canvas, w, range, [value, &bits](std::uint32_t& p) {
            if (bits & 0x8000u) {
                p = value;
            }
            bits = rotate_left(bits, 1);
        });
    } else {
        walk_pixels(canvas, w, range, [value, &bits](std::uint32_t& p) {
            if (bits & 0x8000u) {
                p = blend_over(p, value);
            }
            bits = rotate_left(bits, 1);
        });
    }
}

// The visible steps `range` (possibly empty) of an opaque solid 1-pixel walk.
void draw_opaque_steps(Canvas& canvas, const LineWalk& w, StepRange range, Color color) {
    if (range.empty()) {
        return;
    }
    if (w.steps < opaque_walk_limit) {
        opaque_walk_steps(canvas, w, range, color.argb);
    } else {
        draw_thin(canvas, w, range, color, 0xFFFF);
    }
}

// ---------------------------------------------------------------------------------------------
// Where stroked pixels go: straight to the canvas, or into a coverage mask that is blended
// once at the end. Runs handed to a writer are already inside its box.

class CanvasWriter {
public:
    CanvasWriter(Canvas& canvas, Color color) : canvas_(canvas), color_(color) {}

    const DeviceBox& box() const { return canvas_.clip(); }

    void thin(const LineWalk& w, StepRange range, std::uint16_t pattern) {
        draw_thin(canvas_, w, range, color_, pattern);
    }
    void row_run(int y, int x0, int x1) {
        std::uint32_t* p = canvas_.row(y);
        const std::uint32_t value = color_.argb;
        if (color_.opaque()) {
            std::fill(p + x0, p + x1 + 1, value);
        } else {
            for (int x = x0; x <= x1; ++x) {
                p[x] = blend_over(p[x], value);
            }
        }
    }
    void column_run(int x, int y0, int y1) {
        const std::ptrdiff_t stride = row_stride(canvas_);
        std::uint32_t* p = canvas_.row(y1) + x; // the topmost pixel has the lowest address
        const std::uint32_t value = color_.argb;
        const bool opaque = color_.opaque();
        for (int n = y1 - y0 + 1; n > 0; --n, p += stride) {
            *p = opaque ? value : blend_over(*p, value);
        }
    }

private:
    Canvas& canvas_;
    Color color_;
};

class MaskWriter {
public:
    // An empty box (however far its corners are apart) is an empty mask.
    explicit MaskWriter(DeviceBox box)
        : box_(box.empty() ? DeviceBox{} : box), columns_(box_.x1 - box_.x0 + 1),
          cells_(static_cast<std::size_t>(columns_) *
                     static_cast<std::size_t>(box_.y1 - box_.y0 + 1),
                 0) {}

    const DeviceBox& box() const { return box_; }

    void thin(const LineWalk& w, StepRange range, std::uint16_t pattern) {
        std::uint16_t bits = pattern;
        walk_line(w, range, [&](std::int64_t x, std::int64_t y, std::int64_t) {
            if (bits & 0x8000u) {
                cell(static_cast<int>(x), static_cast<int>(y)) = 1;
            }
            bits = rotate_left(bits, 1);
        });
    }
    void row_run(int y, int x0, int x1) {
        std::fill(&cell(x0, y), &cell(x1, y) + 1, std::uint8_t{1});
    }
    void column_run(int x, int y0, int y1) {
        for (int y = y0; y <= y1; ++y) {
            cell(x, y) = 1;
        }
    }

    void blend_into(Canvas& canvas, Color color) const {
        if (box_.empty()) {
            return;
        }
        for (int y = box_.y0; y <= box_.y1; ++y) {
            const std::uint8_t* covered = &cells_[index(box_.x0, y)];
            std::uint32_t* p = canvas.row(y);
            for (int x = box_.x0; x <= box_.x1; ++x, ++covered) {
                if (*covered) {
                    p[x] = blend_over(p[x], color.argb);
                }
            }
        }
    }

private:
    std::size_t index(int x, int y) const {
        assert(box_.contains(x, y));
        return static_cast<std::size_t>(y - box_.y0) * static_cast<std::size_t>(columns_) +
               static_cast<std::size_t>(x - box_.x0);
    }
    std::uint8_t& cell(int x, int y) { return cells_[index(x, y)]; }

    DeviceBox box_;
    int columns_;
    std::vector<std::uint8_t> cells_;
};

// ---------------------------------------------------------------------------------------------
// Stroking.

constexpr int max_width = 1 << 20;

struct Shape {
    std::uint16_t mask = 0xFFFF;
    int width = 1;
    int below = 0; // run pixels on the -minor side of the centre: (width - 1) / 2
    int above = 0; // and on the +minor side: width / 2
    LineAlgorithm algorithm = LineAlgorithm::Bresenham;

    explicit Shape(const Stroke& stroke)
        : mask(stroke.mask), width(std::clamp(stroke.width, 1, max_width)), below((width - 1) / 2),
          above(width / 2), algorithm(stroke.algorithm) {}

    bool bit(std::int64_t index) const { return (mask >> (15 - (index & 15))) & 1u; }
};

// Draws walk steps `steps` of w (before clipping) whose walk step 0 has pattern index
// `first_index`.
template <class Writer>
void draw_walk(Writer& writer, const LineWalk& w, StepRange steps, std::int64_t first_index,
               const Shape& shape) {
    const DeviceBox& box = writer.box();
    const bool x_major = w.major_axis == Axis::X;
    WideBox target{box.x0, box.y0, box.x1, box.y1};
    // A step is visible when any pixel of its run is; the run spans centre-below … centre+above.
    if (x_major) {
        target.y0 -= shape.above;
        target.y1 += shape.below;
    } else {
        target.x0 -= shape.above;
        target.x1 += shape.below;
    }
    StepRange visible = steps_inside(w, target);
    visible.first = std::max(visible.first, steps.first);
    visible.last = std::min(visible.last, steps.last);
    if (visible.empty()) {
        return;
    }
    std::uint16_t bits =
        rotate_left(shape.mask, static_cast<int>((first_index + visible.first) & 15));
    if (shape.width == 1) {
        writer.thin(w, visible, bits);
        return;
    }
    walk_line(w, visible, [&](std::int64_t x, std::int64_t y, std::int64_t) {
        const bool on = bits & 0x8000u;
        bits = rotate_left(bits, 1);
        if (!on) {
            return;
        }
        if (x_major) {
            writer.column_run(static_cast<int>(x),
                              static_cast<int>(std::max<std::int64_t>(y - shape.below, box.y0)),
                              static_cast<int>(std::min<std::int64_t>(y + shape.above, box.y1)));
        } else {
            writer.row_run(static_cast<int>(y),
                           static_cast<int>(std::max<std::int64_t>(x - shape.below, box.x0)),
                           static_cast<int>(std::min<std::int64_t>(x + shape.above, box.x1)));
        }
    });
}

std::int64_t integer_sqrt(std::int64_t v) {
    auto s = static_cast<std::int64_t>(std::sqrt(static_cast<double>(v)));
    while (s * s > v) {
        --s;
    }
    while ((s + 1) * (s + 1) <= v) {
        ++s;
    }
    return s;
}

std::int64_t floor_div2(std::int64_t v) {
    return v >= 0 ? v / 2 : -((1 - v) / 2);
}

// The round join at vertex pixel (vx, vy): the pixels (vx + i, vy + j), i and j in
// -below … above, whose centres lie within width/2 of the centre of that W×W square. In
// doubled units the centre offset of pixel i is 2i - d, d = above - below (0 or 1).
template <class Writer>
void draw_join(Writer& writer, std::int64_t vx, std::int64_t vy, const Shape& shape) {
    const DeviceBox& box = writer.box();
    const std::int64_t d = shape.above - shape.below;
    const std::int64_t w2 = std::int64_t{shape.width} * shape.width;
    const std::int64_t row_lo = std::max<std::int64_t>(vy - shape.below, box.y0);
    const std::int64_t row_hi = std::min<std::int64_t>(vy + shape.above, box.y1);
    for (std::int64_t y = row_lo; y <= row_hi; ++y) {
        const std::int64_t dj = 2 * (y - vy) - d;
        const std::int64_t s = integer_sqrt(w2 - dj * dj); // |2i - d| <= s
        const std::int64_t x0 = std::max<std::int64_t>(vx - floor_div2(s - d), box.x0);
        const std::int64_t x1 = std::min<std::int64_t>(vx + floor_div2(d + s), box.x1);
        if (x0 <= x1) {
            writer.row_run(static_cast<int>(y), static_cast<int>(x0), static_cast<int>(x1));
        }
    }
}

// The pixel a vertex names, when it has one within the exact range.
bool vertex_pixel(Point p, std::int64_t& x, std::int64_t& y) {
    if (!finite(p) || !within_exact_limit(p)) {
        return false;
    }
    x = floor_to_int64(p.x);
    y = floor_to_int64(p.y);
    return true;
}

// Strokes the segments of a polyline of at least two points through a writer; `index` is the
// pattern index of the next pixel, updated (mod 16).
template <class Writer>
void stroke_segments(Writer& writer, std::span<const Point> points, PolylineClosure closure,
                     const Shape& shape, std::int64_t& index) {
    const std::size_t count = points.size();
    const std::size_t segments = closure == PolylineClosure::Closed ? count : count - 1;
    const std::int64_t start_index = index;
    bool first_finite = false;
    bool previous_finite = false; // so the previous segment drew the vertex this one starts at
    for (std::size_t i = 0; i < segments; ++i) {
        const Point a = points[i];
        const Point b = points[(i + 1) % count];
        const SegmentPlan plan = plan_segment(a, b, shape.algorithm);
        if (plan.kind == SegmentKind::NotFinite) {
            previous_finite = false;
            continue;
        }
        if (i == 0) {
            first_finite = true;
        }
        const bool last_segment = i + 1 == segments;
        const std::int64_t skip_first = previous_finite ? 1 : 0;
        const std::int64_t skip_last =
            closure == PolylineClosure::Closed && last_segment && first_finite ? 1 : 0;
        const std::int64_t base = index - skip_first; // pattern index of the segment's step 0
        if (plan.kind == SegmentKind::Walk) {
            draw_walk(writer, plan.walk, {skip_first, plan.walk.steps - skip_last},
                      base + plan.start_index, shape);
        }
        const std::int64_t first = skip_first;
        const std::int64_t last = plan.length - skip_last;
        index = (base + std::max(last, first - 1) + 1) & 15;
        previous_finite = true;

        // The join at b, when b is an interior vertex between two drawable segments.
        const bool interior = closure == PolylineClosure::Closed || !last_segment;
        std::int64_t vx = 0;
        std::int64_t vy = 0;
        if (shape.width >= 2 && interior && finite(points[(i + 2) % count]) &&
            vertex_pixel(b, vx, vy)) {
            const std::int64_t vertex_index = closure == PolylineClosure::Closed && last_segment
                                                  ? start_index
                                                  : base + plan.length;
            if (shape.bit(vertex_index)) {
                draw_join(writer, vx, vy, shape);
            }
        }
    }
}

// The pixels a polyline's strokes can touch, within the clip box.
DeviceBox stroke_bounds(std::span<const Point> points, PolylineClosure closure, const Shape& shape,
                        const DeviceBox& clip) {
    const std::size_t count = points.size();
    const std::size_t segments = closure == PolylineClosure::Closed ? count : count - 1;
    std::int64_t x0 = clip.x1 + 1;
    std::int64_t y0 = clip.y1 + 1;
    std::int64_t x1 = clip.x0 - 1;
    std::int64_t y1 = clip.y0 - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const SegmentPlan plan = plan_segment(points[i], points[(i + 1) % count], shape.algorithm);
        if (plan.kind != SegmentKind::Walk) {
            continue;
        }
        const LineWalk& w = plan.walk;
        const std::int64_t ends[2][2] = {{w.x(0), w.y(0)}, {w.x(w.steps), w.y(w.steps)}};
        for (const auto& end : ends) {
            x0 = std::min(x0, end[0] - shape.above);
            x1 = std::max(x1, end[0] + shape.above);
            y0 = std::min(y0, end[1] - shape.above);
            y1 = std::max(y1, end[1] + shape.above);
        }
    }
    const auto clamp = [](std::int64_t v, int lo, int hi) {
        return static_cast<int>(std::clamp<std::int64_t>(v, lo, hi));
    };
    if (x0 > x1 || y0 > y1) {
        return {};
    }
    return intersect(
        clip, DeviceBox{clamp(x0, clip.x0 - 1, clip.x1 + 1), clamp(y0, clip.y0 - 1, clip.y1 + 1),
                        clamp(x1, clip.x0 - 1, clip.x1 + 1), clamp(y1, clip.y0 - 1, clip.y1 + 1)});
}

std::int64_t normalized_phase(int phase) {
    return phase & 15;
}

bool inside(const DeviceBox& box, std::int64_t x, std::int64_t y) {
    return x >= box.x0 && x <= box.x1 && y >= box.y0 && y <= box.y1;
}

// The solid 1-pixel line, with a short path for the common case: end points in the exact
// range, and (then no step range is needed) both inside the clip box. Returns the pattern
// steps the line spans (see SegmentPlan::length), or -1 when it is not finite.
std::int64_t solid_thin_line(Canvas& canvas, Point a, Point b, Color color,
                             LineAlgorithm algorithm) {
    const DeviceBox& clip = canvas.clip();
    const WideBox box{clip.x0, clip.y0, clip.x1, clip.y1};
    // Also false for NaN and infinities.
    if (within_exact_limit(a) && within_exact_limit(b)) {
        const std::int64_t x0 = floor_to_int64(a.x);
        const std::int64_t y0 = floor_to_int64(a.y);
        const std::int64_t x1 = floor_to_int64(b.x);
        const std::int64_t y1 = floor_to_int64(b.y);
        const LineWalk w = line_walk(x0, y0, x1, y1, algorithm);
        // A line lies within the bounding box of its end points.
        StepRange range{0, w.steps};
        if (!inside(clip, x0, y0) || !inside(clip, x1, y1)) {
            range = steps_inside(w, box);
        }
        if (color.opaque()) {
            draw_opaque_steps(canvas, w, range, color);
        } else if (!range.empty()) {
            draw_thin(canvas, w, range, color, 0xFFFF);
        }
        return w.steps;
    }
    const SegmentPlan plan = plan_segment(a, b, algorithm);
    if (plan.kind == SegmentKind::NotFinite) {
        return -1;
    }
    if (plan.kind == SegmentKind::Walk) {
        const StepRange range = steps_inside(plan.walk, box);
        if (!range.empty()) {
            draw_thin(canvas, plan.walk, range, color, 0xFFFF);
        }
    }
    return plan.length;
}

// ---------------------------------------------------------------------------------------------
// The fast path for opaque, solid, 1-pixel polylines: each point converted to its pixel once,
// and a segment whose two end pixels lie in the clip box walked straight on the memory with no
// step range. Drawing a pixel twice in one opaque colour changes nothing, so such a segment is
// walked whole even where stroke_segments leaves out a shared vertex; every other segment takes
// stroke_segments' own steps, and the pattern index is carried on by its rules.

struct VertexPixel {
    std::int64_t x = 0;
    std::int64_t y = 0;
    bool exact = false;  // finite and within exact_coordinate_limit
    bool inside = false; // and in the clip box
};

// The pixels that points name, classified against a clip box.
class VertexClassifier {
public:
    explicit VertexClassifier(const DeviceBox& clip)
        : clip_(clip), x0_(clip.x0), y0_(clip.y0), x_end_(clip.x1 + 1.0), y_end_(clip.y1 + 1.0) {}

    VertexPixel operator()(Point p) const {
        VertexPixel v;
        if (p.x >= x0_ && p.x < x_end_ && p.y >= y0_ && p.y < y_end_) {
            // Inside a clip box of non-negative pixels floor is truncation.
            v.x = static_cast<std::int64_t>(p.x);
            v.y = static_cast<std::int64_t>(p.y);
            v.exact = true;
            v.inside = true;
            return v;
        }
        v.exact = within_exact_limit(p); // false for NaN and infinities
        if (v.exact) {
            v.x = floor_to_int64(p.x);
            v.y = floor_to_int64(p.y);
            v.inside = inside(clip_, v.x, v.y);
        }
        return v;
    }

private:
    DeviceBox clip_;
    double x0_;
    double y0_;
    double x_end_;
    double y_end_;
};

void stroke_thin_opaque(Canvas& canvas, std::span<const Point> points, PolylineClosure closure,
                        const Stroke& stroke, std::int64_t& index) {
    const DeviceBox& clip = canvas.clip();
    if (clip.empty()) {
        // Nothing to draw; the pattern index still runs on.
        const Shape shape(stroke);
        MaskWriter nothing(DeviceBox{});
        stroke_segments(nothing, points, closure, shape, index);
        return;
    }
    const std::uint32_t value = stroke.color.argb;
    const std::ptrdiff_t stride = row_stride(canvas);
    std::uint32_t* const top = canvas.row(canvas.height() - 1);
    const int height = canvas.height();
    const WideBox box{clip.x0, clip.y0, clip.x1, clip.y1};
    const Shape shape(stroke);
    CanvasWriter writer(canvas, stroke.color);

    const std::size_t count = points.size();
    const bool closed = closure == PolylineClosure::Closed;
    const std::size_t segments = closed ? count : count - 1;
    bool first_finite = false;
    bool previous_finite = false;
    const VertexClassifier vertex_of(clip);
    const VertexPixel first = vertex_of(points[0]);
    VertexPixel a = first;
    for (std::size_t i = 0; i < segments; ++i) {
        const VertexPixel b = i + 1 < count ? vertex_of(points[i + 1]) : first;
        const bool last_segment = i + 1 == segments;
        std::int64_t length = 0;
        std::int64_t skip_first = previous_finite ? 1 : 0;
        std::int64_t skip_last = 0;
        if (a.exact && b.exact) {
            if (i == 0) {
                first_finite = true;
            }
            skip_last = closed && last_segment && first_finite ? 1 : 0;
            const std::int64_t adx = b.x > a.x ? b.x - a.x : a.x - b.x;
            const std::int64_t ady = b.y > a.y ? b.y - a.y : a.y - b.y;
            length = std::max(adx, ady);
            if (a.inside && b.inside) {
                opaque_walk_memory(top + (height - 1 - a.y) * stride + a.x, stride, b.x - a.x,
                                   b.y - a.y, stroke.algorithm, value);
            } else if (std::max(a.x, b.x) >= clip.x0 && std::min(a.x, b.x) <= clip.x1 &&
                       std::max(a.y, b.y) >= clip.y0 && std::min(a.y, b.y) <= clip.y1) {
                const LineWalk w = line_walk(a.x, a.y, b.x, b.y, stroke.algorithm);
                StepRange range = steps_inside(w, box);
                range.first = std::max(range.first, skip_first);
                range.last = std::min(range.last, w.steps - skip_last);
                if (!range.empty()) {
                    draw_thin(canvas, w, range, stroke.color, 0xFFFF);
                }
            }
        } else {
            const SegmentPlan plan =
                plan_segment(points[i], points[(i + 1) % count], stroke.algorithm);
            if (plan.kind == SegmentKind::NotFinite) {
                previous_finite = false;
                a = b;
                continue;
            }
            if (i == 0) {
                first_finite = true;
            }
            skip_last = closed && last_segment && first_finite ? 1 : 0;
            const std::int64_t base = index - skip_first;
            if (plan.kind == SegmentKind::Walk) {
                draw_walk(writer, plan.walk, {skip_first, plan.walk.steps - skip_last},
                          base + plan.start_index, shape);
            }
            length = plan.length;
        }
        // stroke_segments' rule for the index after the segment's last pixel.
        const std::int64_t base = index - skip_first;
        index = (base + std::max(length - skip_last, skip_first - 1) + 1) & 15;
        previous_finite = true;
        a = b;
    }
}

// Whether every point names a pixel inside the clip box [x0, x_end) x [y0, y_end) (false for
// NaN): one pass of comparisons with no early exit, a point's x and y compared at once.
bool all_inside(std::span<const Point> points, double x0, double y0, double x_end, double y_end) {
#if defined(__SSE2__)
    // g++ does not vectorise the plain loop below: it is 17 instructions a point, this one 7.
    const __m128d low = _mm_set_pd(y0, x0);
    const __m128d high = _mm_set_pd(y_end, x_end);
    __m128d inside = _mm_cmpeq_pd(low, low);
    for (const Point& p : points) {
        const __m128d v = _mm_set_pd(p.y, p.x);
        inside = _mm_and_pd(inside, _mm_and_pd(_mm_cmple_pd(low, v), _mm_cmplt_pd(v, high)));
    }
    return _mm_movemask_pd(inside) == 3;
#else
    bool inside = true;
    for (const Point& p : points) {
        inside &= (p.x >= x0) & (p.x < x_end) & (p.y >= y0) & (p.y < y_end);
    }
    return inside;
#endif
}

// Cohen-Sutherland region codes against the clip box [x0, x_end) x [y0, y_end): bit 0 left
// of it, 1 below, 2 right, 3 above, and 16 or 32 (or both) when a coordinate is beyond the exact
// range or NaN. A point beyond the range keeps its side bits: they only ever reject a segment
// wholly beyond that side, which draws nothing however far out its ends are. Branch-free, since
// where the points of a polyline lie around a band or a damaged rectangle is unpredictable.
class RegionCoder {
public:
#if defined(__SSE2__)
    RegionCoder(double x0, double y0, double x_end, double y_end)
        : low_(_mm_set_pd(y0, x0)), high_(_mm_set_pd(y_end, x_end)),
          limit_(_mm_set1_pd(exact_coordinate_limit)), sign_(_mm_set1_pd(-0.0)) {}

    unsigned operator()(Point p) const {
        const __m128d v = _mm_set_pd(p.y, p.x);
        const int before = _mm_movemask_pd(_mm_cmplt_pd(v, low_));
        const int after = _mm_movemask_pd(_mm_cmple_pd(high_, v));
        const int far = _mm_movemask_pd(_mm_cmpnle_pd(_mm_andnot_pd(sign_, v), limit_));
        return static_cast<unsigned>(before | after << 2 | far << 4);
    }

private:
    __m128d low_;
    __m128d high_;
    __m128d limit_;
    __m128d sign_;
#else
    RegionCoder(double x0, double y0, double x_end, double y_end)
        : x0_(x0), y0_(y0), x_end_(x_end), y_end_(y_end) {}

    unsigned operator()(Point p) const {
        return static_cast<unsigned>(p.x < x0_) | static_cast<unsigned>(p.y < y0_) << 1 |
               static_cast<unsigned>(p.x >= x_end_) << 2 |
               static_cast<unsigned>(p.y >= y_end_) << 3 |
               static_cast<unsigned>(!(std::fabs(p.x) <= exact_coordinate_limit)) << 4 |
               static_cast<unsigned>(!(std::fabs(p.y) <= exact_coordinate_limit)) << 5;
    }

private:
    double x0_;
    double y0_;
    double x_end_;
    double y_end_;
#endif
};

// An opaque solid 1-pixel polyline whose points all name pixels inside the clip box (of
// non-negative pixels, so floor is truncation): each point converted once, each segment
// walked straight on the memory from the end of the one before.
// The segment from pixel (x, y), at p, to pixel (to_x, to_y); leaves p, x and y at its end.
[[gnu::always_inline]] inline void walk_to(std::uint32_t*& p, std::int64_t& x, std::int64_t& y,
                                           std::int64_t to_x, std::int64_t to_y,
                                           std::ptrdiff_t stride, LineAlgorithm algorithm,
                                           std::uint32_t value) {
    const std::int64_t dx = to_x - x;
    const std::int64_t dy = to_y - y;
    opaque_walk_memory(p, stride, dx, dy, algorithm, value);
    p += dx - dy * stride;
    x = to_x;
    y = to_y;
}

void stroke_inside(std::uint32_t* bottom, std::ptrdiff_t stride, std::span<const Point> points,
                   PolylineClosure closure, LineAlgorithm algorithm, std::uint32_t value) {
    auto x = static_cast<std::int64_t>(points[0].x);
    auto y = static_cast<std::int64_t>(points[0].y);
    const std::int64_t first_x = x;
    const std::int64_t first_y = y;
    std::uint32_t* p = bottom - y * stride + x;
    for (const Point& b : points.subspan(1)) {
        walk_to(p, x, y, static_cast<std::int64_t>(b.x), static_cast<std::int64_t>(b.y), stride,
                algorithm, value);
    }
    if (closure == PolylineClosure::Closed) {
        walk_to(p, x, y, first_x, first_y, stride, algorithm, value);
    }
}

// The visible steps of the opaque solid 1-pixel line from pixel (ax, ay) to pixel (bx, by)
// (|coordinates| <= 2^40 + 1, fewer than fine_walk_limit steps) inside box, walked by the
// 44-bit walk of opaque_walk_memory from its first visible step. Its state at step k is
// A + k·F, whose part above the fraction is the exact minor offset for every k of the line
// (fine_step_reciprocal), so the first step whose offset reaches o is ceil((o·2^44 - A) / F)
// and the last whose offset stays within o is floor(((o + 1)·2^44 - A - 1) / F): two divisions
// and no branch on the line's orientation or on which sides cut it (selects by sign masks, as
// in opaque_walk_memory), where line_walk, steps_inside and opaque_walk_steps branch on both
// and compute the walk's state twice. Returns false, drawing nothing, for a longer line.
bool clipped_fine_walk(std::uint32_t* bottom, std::ptrdiff_t stride, const DeviceBox& box,
                       std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                       LineAlgorithm algorithm, std::uint32_t value) {
    const std::int64_t dx = bx - ax;
    const std::int64_t dy = by - ay;
    const std::int64_t x_negative = dx >> 63;
    const std::int64_t y_negative = dy >> 63;
    const std::int64_t adx = (dx ^ x_negative) - x_negative;
    const std::int64_t ady = (dy ^ y_negative) - y_negative;
    const std::int64_t x_major = (ady - adx - 1) >> 63; // all ones when |dx| >= |dy|
    const std::int64_t length_swap = (adx ^ ady) & x_major;
    const std::int64_t steps = ady ^ length_swap;
    const std::int64_t rise = adx ^ length_swap;
    if (static_cast<std::uint64_t>(steps) >= fine_walk_limit) {
        return false;
    }
    // v·(-1) when the mask is all ones, v when it is 0.
    const auto signed_by = [](std::int64_t v, std::int64_t negative) {
        return (v ^ negative) - negative;
    };
    // The distances along x (in steps of sign dx) from a to the box's two sides: walking
    // towards smaller coordinates the high side comes first. Likewise along y.
    const auto nearer = [](std::int64_t lo, std::int64_t hi, std::int64_t negative) {
        return lo ^ ((lo ^ hi) & negative);
    };
    const std::int64_t x_first = signed_by(nearer(box.x0, box.x1, x_negative) - ax, x_negative);
    const std::int64_t x_last = signed_by(nearer(box.x1, box.x0, x_negative) - ax, x_negative);
    const std::int64_t y_first = signed_by(nearer(box.y0, box.y1, y_negative) - ay, y_negative);
    const std::int64_t y_last = signed_by(nearer(box.y1, box.y0, y_negative) - ay, y_negative);
    // Along the major axis they bound the steps, along the minor axis the offsets: swapped by
    // masks when x is the major axis.
    const auto pick = [x_major](std::int64_t if_y_major, std::int64_t if_x_major) {
        return if_y_major ^ ((if_y_major ^ if_x_major) & x_major);
    };
    const std::int64_t first_major = pick(y_first, x_first);
    const std::int64_t last_major = pick(y_last, x_last);
    const std::int64_t offset_lo = pick(x_first, y_first);
    const std::int64_t offset_hi = pick(x_last, y_last);
    if (offset_lo > rise || offset_hi < 0) {
        return true; // the line's box misses the clip box across its minor axis
    }
    // The tie goes towards a when a has the larger major (Bresenham) or minor (DDA) coordinate.
    const std::int64_t sign_swap = (x_negative ^ y_negative) & x_major;
    const auto toward = static_cast<std::uint64_t>(
        (algorithm == LineAlgorithm::Bresenham ? y_negative : x_negative) ^ sign_swap);
    const ShortStepReciprocal reciprocal = fine_reciprocal(static_cast<std::uint64_t>(steps));
    const auto step = static_cast<std::int64_t>(static_cast<std::uint64_t>(rise) * reciprocal.unit);
    const auto start = static_cast<std::int64_t>((std::uint64_t{1} << (fine_fraction_bits - 1)) -
                                                 (reciprocal.half_over_steps & toward));
    // A horizontal or vertical line (step 0) has offset 0 all along, inside the box here: any
    // positive divisor then leaves the bounds below (at most 0) and above (at least 1) alone.
    const std::int64_t divisor = step + (step == 0);
    // offset_lo <= 0 gives a numerator of at most -A: a quotient of at most 0 (truncation).
    const std::int64_t reach = std::max<std::int64_t>(offset_lo, 0) << fine_fraction_bits;
    const std::int64_t first_minor = (reach - start + divisor - 1) / divisor;
    const std::int64_t within = (std::min(offset_hi, rise) + 1) << fine_fraction_bits;
    const std::int64_t last_minor = (within - start - 1) / divisor;
    const std::int64_t first = std::max({first_major, first_minor, std::int64_t{0}});
    const std::int64_t last = std::min({last_major, last_minor, steps});
    if (first > last) {
        return true;
    }
    const std::ptrdiff_t x_delta = x_negative | 1;
    const std::ptrdiff_t y_delta = y_negative != 0 ? stride : -stride; // dy < 0: one row down
    const std::ptrdiff_t swap = (x_delta ^ y_delta) & x_major;
    const std::ptrdiff_t major_delta = y_delta ^ swap;
    const std::ptrdiff_t minor_delta = x_delta ^ swap;
    // Addresses as integers (wrapping): the line's start may lie far outside the buffer.
    const auto bytes = [](std::int64_t pixels) {
        return static_cast<std::uintptr_t>(pixels) * sizeof(std::uint32_t);
    };
    const std::uintptr_t origin = reinterpret_cast<std::uintptr_t>(bottom) + bytes(ax) -
                                  bytes(ay) * static_cast<std::uintptr_t>(stride);
    const std::uintptr_t q = origin + bytes(first) * static_cast<std::uintptr_t>(major_delta);
    const auto last_offset = static_cast<std::int64_t>(
        static_cast<std::uint64_t>(start + last * step) >> fine_fraction_bits);
    auto* const end = reinterpret_cast<std::uint32_t*>(
        origin + bytes(last) * static_cast<std::uintptr_t>(major_delta) +
        bytes(last_offset) * static_cast<std::uintptr_t>(minor_delta));
    assert(box.contains(static_cast<int>(ax + signed_by(pick(last_offset, last), x_negative)),
                        static_cast<int>(ay + signed_by(pick(last, last_offset), y_negative))));
    fine_walk_pixels(q, major_delta, minor_delta, static_cast<std::uint64_t>(start + first * step),
                     static_cast<std::uint64_t>(step), static_cast<std::uint64_t>(last - first + 1),
                     end, value);
    return true;
}

// stroke_shape's opaque solid 1-pixel polyline: each segment drawn whole (a shared vertex
// drawn twice in one opaque colour changes nothing, so the pixels are stroke_segments'), with
// no pattern index. A vertex's code (RegionCoder): 0 inside the clip box, else the sides it
// lies beyond, 16 or more when it is far or not finite. A segment whose ends share a side is
// invisible; one with both ends inside is walked straight on the memory; any other is clipped
// to its visible steps.
void stroke_thin_opaque_shape(Canvas& canvas, std::span<const Point> points,
                              PolylineClosure closure, const Stroke& stroke) {
    const DeviceBox& clip = canvas.clip();
    if (clip.empty()) {
        return;
    }
    const double x0 = clip.x0;
    const double y0 = clip.y0;
    const double x_end = clip.x1 + 1.0;
    const double y_end = clip.y1 + 1.0;
    const RegionCoder code_of(x0, y0, x_end, y_end);
    const std::uint32_t value = stroke.color.argb;
    const std::ptrdiff_t stride = row_stride(canvas);
    std::uint32_t* const bottom = canvas.row(0);
    Point a = points[0];
    unsigned code_a = code_of(a);
    // Most polylines of a full frame lie inside it; few of those that meet a band or a damaged
    // rectangle lie inside that, and the first point tells most of them apart.
    if (code_a == 0 && all_inside(points.subspan(1), x0, y0, x_end, y_end)) {
        stroke_inside(bottom, stride, points, closure, stroke.algorithm, value);
        return;
    }
    const WideBox box{clip.x0, clip.y0, clip.x1, clip.y1};
    const std::size_t count = points.size();
    const std::size_t segments = closure == PolylineClosure::Closed ? count : count - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const Point b = points[i + 1 < count ? i + 1 : 0];
        const unsigned code_b = code_of(b);
        if ((code_a | code_b) == 0) {
            // Inside a clip box of non-negative pixels floor is truncation.
            const auto ax = static_cast<std::int64_t>(a.x);
            const auto ay = static_cast<std::int64_t>(a.y);
            opaque_walk_memory(bottom - ay * stride + ax, stride,
                               static_cast<std::int64_t>(b.x) - ax,
                               static_cast<std::int64_t>(b.y) - ay, stroke.algorithm, value);
        } else if ((code_a | code_b) < 16) {
            // Exact end points, one or both outside: the visible steps, walked as above.
            if ((code_a & code_b) == 0) {
                const std::int64_t ax = floor_to_int64(a.x);
                const std::int64_t ay = floor_to_int64(a.y);
                const std::int64_t bx = floor_to_int64(b.x);
                const std::int64_t by = floor_to_int64(b.y);
                if (!clipped_fine_walk(bottom, stride, clip, ax, ay, bx, by, stroke.algorithm,
                                       value)) {
                    const LineWalk w = line_walk(ax, ay, bx, by, stroke.algorithm);
                    draw_opaque_steps(canvas, w, steps_inside(w, box), stroke.color);
                }
            }
        } else if ((code_a & code_b & 15u) == 0) {
            const SegmentPlan plan = plan_segment(a, b, stroke.algorithm);
            if (plan.kind == SegmentKind::Walk) {
                const StepRange range = steps_inside(plan.walk, box);
                if (!range.empty()) {
                    draw_thin(canvas, plan.walk, range, stroke.color, 0xFFFF);
                }
            }
        }
        a = b;
        code_a = code_b;
    }
}

// ---------------------------------------------------------------------------------------------
// Prepared polylines (line art).

// Cohen-Sutherland codes of vertex pixels against the clip box: 0 inside, else the sides it
// lies beyond (bits: left, below, right, above in some order). Branch-free, as RegionCoder.
class VertexCoder {
public:
#if defined(__SSE2__)
    explicit VertexCoder(const DeviceBox& clip)
        : low_(_mm_set_epi32(0, 0, clip.y0, clip.x0)),
          high_(_mm_set_epi32(0, 0, clip.y1, clip.x1)) {}

    unsigned operator()(const PreparedVertex& v) const {
        const __m128i p = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&v));
        const __m128i before = _mm_cmpgt_epi32(low_, p);
        const __m128i after = _mm_cmpgt_epi32(p, high_);
        return static_cast<unsigned>(
            _mm_movemask_ps(_mm_castsi128_ps(_mm_unpacklo_epi64(before, after))));
    }

private:
    __m128i low_;
    __m128i high_;
#else
    explicit VertexCoder(const DeviceBox& clip) : clip_(clip) {}

    unsigned operator()(const PreparedVertex& v) const {
        return static_cast<unsigned>(v.x < clip_.x0) | static_cast<unsigned>(v.y < clip_.y0) << 1 |
               static_cast<unsigned>(v.x > clip_.x1) << 2 |
               static_cast<unsigned>(v.y > clip_.y1) << 3;
    }

private:
    DeviceBox clip_;
#endif
};

// A line of 2^14 steps or more: the general clipped walk, as stroke_thin_opaque_shape draws it
// (clipped_fine_walk refuses it).
void stroke_long_prepared(Canvas& canvas, const PreparedVertex& a, const PreparedVertex& b,
                          LineAlgorithm algorithm, std::uint32_t value) {
    const LineWalk w = line_walk(a.x, a.y, b.x, b.y, algorithm);
    const DeviceBox& clip = canvas.clip();
    const StepRange range = steps_inside(w, WideBox{clip.x0, clip.y0, clip.x1, clip.y1});
    // draw_opaque_steps written out: a third caller would take it out of
    // stroke_thin_opaque_shape, whose code W6 then runs slower (+5 k instructions a frame).
    if (range.empty()) {
        return;
    }
    if (w.steps < opaque_walk_limit) {
        opaque_walk_steps(canvas, w, range, value);
    } else {
        draw_thin(canvas, w, range, Color{value}, 0xFFFF);
    }
}

} // namespace

void OpaqueLines::line_outside(Point a, Point b, std::uint32_t argb, LineAlgorithm algorithm,
                               int& phase) {
    phase = static_cast<int>(normalized_phase(phase));
    stroke_line(canvas_, a, b, Stroke{Color{argb}, 0xFFFF, 1, algorithm}, phase);
}

void draw_line(Canvas& canvas, Point a, Point b, Color color, LineAlgorithm algorithm) {
    solid_thin_line(canvas, a, b, color, algorithm);
}

void stroke_line(Canvas& canvas, Point a, Point b, const Stroke& stroke, int& phase) {
    if (stroke.mask == 0xFFFF && stroke.width <= 1) {
        const std::int64_t length = solid_thin_line(canvas, a, b, stroke.color, stroke.algorithm);
        if (length >= 0) {
            phase = static_cast<int>((normalized_phase(phase) + length + 1) & 15);
        }
        return;
    }
    const SegmentPlan plan = plan_segment(a, b, stroke.algorithm);
    if (plan.kind == SegmentKind::NotFinite) {
        return;
    }
    const std::int64_t index = normalized_phase(phase);
    if (plan.kind == SegmentKind::Walk) {
        const Shape shape(stroke);
        CanvasWriter writer(canvas, stroke.color);
        // Steps of one line never overlap, so even a translucent wide line blends each pixel once.
        draw_walk(writer, plan.walk, {0, plan.walk.steps}, index + plan.start_index, shape);
    }
    phase = static_cast<int>((index + plan.length + 1) & 15);
}

void stroke_polyline(Canvas& canvas, std::span<const Point> points, PolylineClosure closure,
                     const Stroke& stroke, int& phase) {
    if (points.empty()) {
        return;
    }
    if (points.size() == 1) {
        stroke_line(canvas, points[0], points[0], stroke, phase);
        return;
    }
    const bool thin_solid = stroke.mask == 0xFFFF && stroke.width <= 1;
    if (thin_solid && points.size() == 2 && closure == PolylineClosure::Open) {
        phase = static_cast<int>(normalized_phase(phase)); // as the reference leaves it
        stroke_line(canvas, points[0], points[1], stroke, phase);
        return;
    }
    if (thin_solid && stroke.color.opaque()) {
        std::int64_t index = normalized_phase(phase);
        stroke_thin_opaque(canvas, points, closure, stroke, index);
        phase = static_cast<int>(index);
        return;
    }
    stroke_polyline_reference(canvas, points, closure, stroke, phase);
}

void stroke_shape(Canvas& canvas, std::span<const Point> points, PolylineClosure closure,
                  const Stroke& stroke) {
    if (points.size() >= 2 && thin_opaque_solid(stroke)) {
        stroke_thin_opaque_shape(canvas, points, closure, stroke);
        return;
    }
    int phase = 0;
    stroke_polyline(canvas, points, closure, stroke, phase);
}

void prepare_lines(const std::int32_t* x, const std::int32_t* y, std::size_t count,
                   LineAlgorithm algorithm, std::uint32_t* walk, PreparedForm* form) {
    const std::size_t lines = count > 0 ? count - 1 : 0;
    std::size_t i = 0;
#if defined(__SSE2__)
    // prepare_line's arithmetic in four lanes; its selects as masks (adx and ady are below 2^31,
    // so the signed compares order them).
    const auto load = [](const std::int32_t* p) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    };
    const __m128i ones = _mm_set1_epi32(-1);
    const __m128i one = _mm_set1_epi32(1);
    const __m128i two = _mm_set1_epi32(2);
    const __m128i limit = _mm_set1_epi32(static_cast<std::int32_t>(fine_walk_limit));
    const __m128i minor_toward = algorithm == LineAlgorithm::Bresenham ? _mm_setzero_si128() : ones;
    for (; i + 4 <= lines; i += 4) {
        const __m128i dx = _mm_sub_epi32(load(x + i + 1), load(x + i));
        const __m128i dy = _mm_sub_epi32(load(y + i + 1), load(y + i));
        const __m128i x_negative = _mm_srli_epi32(dx, 31);
        const __m128i y_negative = _mm_srli_epi32(dy, 31);
        const __m128i x_mask = _mm_srai_epi32(dx, 31);
        const __m128i y_mask = _mm_srai_epi32(dy, 31);
        const __m128i adx = _mm_sub_epi32(_mm_xor_si128(dx, x_mask), x_mask);
        const __m128i ady = _mm_sub_epi32(_mm_xor_si128(dy, y_mask), y_mask);
        const __m128i x_major_mask = _mm_xor_si128(_mm_cmpgt_epi32(ady, adx), ones);
        const __m128i swap = _mm_and_si128(_mm_xor_si128(adx, ady), x_major_mask);
        const __m128i steps = _mm_xor_si128(ady, swap);
        const __m128i rise = _mm_xor_si128(adx, swap);
        const __m128i x_major = _mm_srli_epi32(x_major_mask, 31);
        const __m128i signs = _mm_xor_si128(x_negative, y_negative);
        const __m128i major_negative = _mm_xor_si128(y_negative, _mm_and_si128(signs, x_major));
        const __m128i toward = _mm_xor_si128(major_negative, _mm_and_si128(signs, minor_toward));
        const __m128i flags =
            _mm_or_si128(_mm_or_si128(_mm_slli_epi32(x_major, 28), _mm_slli_epi32(x_negative, 29)),
                         _mm_or_si128(_mm_slli_epi32(y_negative, 30), _mm_slli_epi32(toward, 31)));
        const __m128i fine = _mm_cmpgt_epi32(limit, steps);
        const __m128i lengths = _mm_or_si128(steps, _mm_slli_epi32(rise, prepared_rise_shift));
        const __m128i walks = _mm_or_si128(flags, _mm_and_si128(lengths, fine));
        // Fine 0, Horizontal 1, Long 2.
        const __m128i horizontal =
            _mm_and_si128(_mm_and_si128(_mm_cmpeq_epi32(dy, _mm_setzero_si128()), fine), one);
        const __m128i forms = _mm_or_si128(horizontal, _mm_andnot_si128(fine, two));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(walk + i), walks);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(form + i), forms);
    }
#endif
    for (; i < lines; ++i) {
        PreparedVertex a{x[i], y[i]};
        prepare_line(a, PreparedVertex{x[i + 1], y[i + 1]}, algorithm);
        walk[i] = a.walk;
        form[i] = a.form;
    }
}

PreparedCanvas::PreparedCanvas(Canvas& canvas)
    : canvas_(canvas), bottom_(canvas.height() >= 1 ? canvas.row(0) : nullptr),
      stride_(row_stride(canvas)) {
    // The box's sides in coordinates negated along a negative delta: the near side first.
    const DeviceBox& clip = canvas.clip();
    near_x_ = {clip.x0, -std::int64_t{clip.x1}};
    far_x_ = {clip.x1, -std::int64_t{clip.x0}};
    near_y_ = {clip.y0, -std::int64_t{clip.y1}};
    far_y_ = {clip.y1, -std::int64_t{clip.y0}};
    // Direction d: bit 0 x major, bit 1 dx < 0, bit 2 dy < 0 (the walk's bits 28-30).
    for (std::size_t d = 0; d < deltas_.size(); ++d) {
        const std::ptrdiff_t x_delta = (d & 2) != 0 ? -1 : 1;
        const std::ptrdiff_t y_delta = (d & 4) != 0 ? stride_ : -stride_; // memory rows go down
        const bool x_major = (d & 1) != 0;
        deltas_[d] = {x_major ? x_delta : y_delta, x_major ? y_delta : x_delta};
    }
}

// opaque_walk_memory without its set-up: a row fill for dy = 0, else the 44-bit walk.
[[gnu::always_inline]] inline void PreparedCanvas::walk(const PreparedVertex& a,
                                                        const PreparedVertex& b,
                                                        LineAlgorithm algorithm,
                                                        std::uint32_t value) {
    const std::uint32_t walk = a.walk;
    const std::uint64_t steps = walk & prepared_length_mask;
    if (a.form != PreparedForm::Fine) {
        if (a.form == PreparedForm::Horizontal) {
            fill_pixels(reinterpret_cast<std::uint32_t*>(address(std::min(a.x, b.x), a.y)),
                        static_cast<int>(steps) + 1, value);
        } else {
            stroke_long_prepared(canvas_, a, b, algorithm, value);
        }
        return;
    }
    const std::uint64_t rise = (walk >> prepared_rise_shift) & prepared_length_mask;
    const Deltas& deltas = deltas_[(walk >> 28) & 7];
    const auto toward =
        static_cast<std::uint64_t>(std::int64_t{static_cast<std::int32_t>(walk) >> 31});
    const ShortStepReciprocal reciprocal = fine_reciprocal(steps);
    const std::uint64_t state =
        (std::uint64_t{1} << (fine_fraction_bits - 1)) - (reciprocal.half_over_steps & toward);
    fine_walk_pixels(address(a.x, a.y), deltas.major, deltas.minor, state, rise * reciprocal.unit,
                     steps + 1, reinterpret_cast<std::uint32_t*>(address(b.x, b.y)), value);
}

// The visible steps of the line from a to b, cut by the clip box. In coordinates negated along
// the line's negative deltas (the walk goes up both axes) the box's sides come from two tables
// of the canvas; the first and last steps with minor offsets inside the box are those of the
// exact walk, offset(k) = floor((2·k·rise + bias) / (2·steps)), which the 44-bit walk gives for
// every k (first_step_reaching, last_step_within: 32-bit divisions, as 2·steps·(rise + 1) <
// 2^29), where clipped_fine_walk divides the 44-bit state in 64 bits.
void PreparedCanvas::cut(const PreparedVertex& a, const PreparedVertex& b, LineAlgorithm algorithm,
                         std::uint32_t value) {
    if (a.form == PreparedForm::Long) {
        stroke_long_prepared(canvas_, a, b, algorithm, value);
        return;
    }
    const std::uint32_t walk = a.walk;
    const auto steps = static_cast<std::int32_t>(walk & prepared_length_mask);
    const auto rise =
        static_cast<std::int32_t>((walk >> prepared_rise_shift) & prepared_length_mask);
    const std::uint32_t x_negative = (walk >> 29) & 1u;
    const std::uint32_t y_negative = (walk >> 30) & 1u;
    // Selects by masks, as clipped_fine_walk: g++ makes branches of these selects (and of
    // std::max of three), and the orientation of a cut line is unpredictable.
    const std::int64_t x_major_mask = -static_cast<std::int64_t>((walk >> 28) & 1u);
    const auto pick = [x_major_mask](std::int64_t if_y_major, std::int64_t if_x_major) {
        return if_y_major ^ ((if_y_major ^ if_x_major) & x_major_mask);
    };
    const auto larger = [](std::int64_t p, std::int64_t q) {
        return std::max(p, q);
    };
    const auto smaller = [](std::int64_t p, std::int64_t q) {
        return std::min(p, q);
    };
    const auto negated_if = [](std::int64_t v, std::uint32_t negative) {
        const std::int64_t mask = -static_cast<std::int64_t>(negative);
        return (v ^ mask) - mask;
    };
    const std::int64_t x = negated_if(a.x, x_negative);
    const std::int64_t y = negated_if(a.y, y_negative);
    const std::int64_t x_first = near_x_[x_negative] - x;
    const std::int64_t x_last = far_x_[x_negative] - x;
    const std::int64_t y_first = near_y_[y_negative] - y;
    const std::int64_t y_last = far_y_[y_negative] - y;
    const std::int64_t offset_lo = pick(x_first, y_first);
    const std::int64_t offset_hi = pick(x_last, y_last);
    if (offset_lo > rise || offset_hi < 0) {
        return; // the line's box misses the clip box across its minor axis
    }
    const std::int64_t first_major = pick(y_first, x_first);
    const std::int64_t last_major = pick(y_last, x_last);
    const std::int32_t toward = static_cast<std::int32_t>(walk) >> 31; // all ones: bias steps - 1
    const std::int32_t bias = steps + toward;
    // A horizontal or vertical line (rise 0) has offset 0 all along, inside the box here.
    const std::int32_t divisor = 2 * rise + (rise == 0);
    const auto lo = static_cast<std::int32_t>(larger(offset_lo, 0));
    const auto hi = static_cast<std::int32_t>(smaller(offset_hi, rise));
    // lo = 0 gives at most 0 (truncation of a numerator below the divisor).
    const std::int32_t first_minor = (2 * steps * lo - bias + divisor - 1) / divisor;
    const std::int32_t within = (2 * steps * (hi + 1) - 1 - bias) / divisor;
    // rise 0: no bound (steps); else within.
    const std::int32_t last_minor =
        within ^ ((within ^ steps) & -static_cast<std::int32_t>(rise == 0));
    const std::int64_t first = larger(larger(first_major, first_minor), 0);
    const std::int64_t last = smaller(smaller(last_major, last_minor), steps);
    if (first > last) {
        return;
    }
    const ShortStepReciprocal reciprocal = fine_reciprocal(static_cast<std::uint64_t>(steps));
    const std::uint64_t step = static_cast<std::uint64_t>(rise) * reciprocal.unit;
    const std::uint64_t start =
        (std::uint64_t{1} << (fine_fraction_bits - 1)) -
        (reciprocal.half_over_steps & static_cast<std::uint64_t>(std::int64_t{toward}));
    const Deltas& deltas = deltas_[(walk >> 28) & 7];
    const auto bytes = [](std::int64_t pixels, std::ptrdiff_t delta) {
        return static_cast<std::uintptr_t>(pixels) * static_cast<std::uintptr_t>(delta) *
               sizeof(std::uint32_t);
    };
    const std::uintptr_t origin = address(a.x, a.y);
    const auto last_offset = static_cast<std::int64_t>(
        (start + static_cast<std::uint64_t>(last) * step) >> fine_fraction_bits);
    auto* const end = reinterpret_cast<std::uint32_t*>(origin + bytes(last, deltas.major) +
                                                       bytes(last_offset, deltas.minor));
    assert(canvas_.clip().contains(
        static_cast<int>(a.x + (x_negative != 0 ? -1 : 1) * pick(last_offset, last)),
        static_cast<int>(a.y + (y_negative != 0 ? -1 : 1) * pick(last, last_offset))));
    fine_walk_pixels(origin + bytes(first, deltas.major), deltas.major, deltas.minor,
                     start + static_cast<std::uint64_t>(first) * step, step,
                     static_cast<std::uint64_t>(last - first + 1), end, value);
}

void PreparedCanvas::stroke(std::span<const PreparedVertex> vertices, std::uint32_t argb,
                            LineAlgorithm algorithm, Containment containment) {
    const DeviceBox& clip = canvas_.clip();
    if (clip.empty() || vertices.empty()) {
        return;
    }
    if (vertices.size() == 1) {
        canvas_.plot(vertices[0].x, vertices[0].y, Color{argb});
        return;
    }
    const PreparedVertex* v = vertices.data();
    const std::size_t lines = vertices.size() - 1;
    if (containment == Containment::Inside) {
        for (std::size_t i = 0; i < lines; ++i) {
            assert(clip.contains(v[i].x, v[i].y) && clip.contains(v[i + 1].x, v[i + 1].y));
            walk(v[i], v[i + 1], algorithm, argb);
        }
        return;
    }
    const VertexCoder code_of(clip);
    unsigned code_a = code_of(v[0]);
    for (std::size_t i = 0; i < lines; ++i) {
        const unsigned code_b = code_of(v[i + 1]);
        if ((code_a | code_b) == 0) {
            walk(v[i], v[i + 1], algorithm, argb);
        } else if ((code_a & code_b) == 0) {
            cut(v[i], v[i + 1], algorithm, argb);
        }
        code_a = code_b;
    }
}

void stroke_prepared(Canvas& canvas, std::span<const PreparedVertex> vertices, std::uint32_t argb,
                     LineAlgorithm algorithm, Containment containment) {
    PreparedCanvas(canvas).stroke(vertices, argb, algorithm, containment);
}

void stroke_polyline_reference(Canvas& canvas, std::span<const Point> points,
                               PolylineClosure closure, const Stroke& stroke, int& phase) {
    if (points.empty()) {
        return;
    }
    if (points.size() == 1) {
        stroke_line(canvas, points[0], points[0], stroke, phase);
        return;
    }
    const Shape shape(stroke);
    std::int64_t index = normalized_phase(phase);
    const std::size_t segments =
        closure == PolylineClosure::Closed ? points.size() : points.size() - 1;
    if (stroke.color.opaque() || segments == 1) {
        CanvasWriter writer(canvas, stroke.color);
        stroke_segments(writer, points, closure, shape, index);
    } else {
        // An empty bounds box still runs the pattern on.
        MaskWriter mask(stroke_bounds(points, closure, shape, canvas.clip()));
        stroke_segments(mask, points, closure, shape, index);
        mask.blend_into(canvas, stroke.color);
    }
    phase = static_cast<int>(index);
}

} // namespace df::raster
