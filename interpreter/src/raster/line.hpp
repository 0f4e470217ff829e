// Lines: integer Bresenham and DDA walkers (pure, over a plot callable), the Canvas entry
// points that stroke lines and polylines with a colour, a 16-bit style mask and a width, and
// the fast path of opaque solid 1-pixel lines (a fixed-point walk on the raw frame memory).
// Bresenham (seeds 001, 002): one pixel per major-axis step, the minor offset carried in an
// integer decision variable. DDA (seeds 000, 001, 003): steps = max(|dx|, |dy|), the minor
// coordinate advanced by dminor/steps per step; here that fraction is kept exactly (numerator
// over 2·steps), so it never drifts. Both cover the same pixels from a to b as from b to a.
#pragma once

#include "raster/canvas.hpp"

#include <df/attributes.hpp>
#include <df/color.hpp>
#include <df/geometry.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

namespace df::raster {

enum class Axis : std::uint8_t { X, Y };

// A line between integer end points a and b, walked from a to b one major-axis step at a time:
// step k (0 … steps) is the pixel
//     major = major_start + major_sign·k,   minor = minor_start + minor_sign·offset(k),
//     offset(k) = floor((2·k·rise + bias) / (2·steps)),
// that is k·rise/steps rounded to the nearest integer, a tie (exactly half-way) rounded away
// from a when bias = steps and towards a when bias = steps - 1. The major axis is x when
// |dx| >= |dy|. The algorithms differ only in the tie rule, which depends on the line and not
// on the direction it is walked in, so a→b and b→a cover the same pixels:
//   Bresenham: a tie goes to the pixel nearer the end point with the larger major coordinate
//              (the seed walks from the left (lower) end point with "p >= 0: step").
//   DDA:       the minor coordinate y + k·dy/steps is rounded half up, floor(v + 1/2): a tie
//              goes to the larger minor coordinate.
// Exact for |coordinates| <= 2^40 (offset uses 128-bit products).
struct LineWalk {
    std::int64_t major_start = 0;
    std::int64_t minor_start = 0;
    std::int64_t steps = 0; // |major delta|; the line has steps + 1 pixels
    std::int64_t rise = 0;  // |minor delta| <= steps
    int major_sign = 1;
    int minor_sign = 1;
    Axis major_axis = Axis::X;
    std::int64_t bias = 0;

    constexpr std::int64_t offset(std::int64_t k) const;
    constexpr std::int64_t x(std::int64_t k) const {
        return major_axis == Axis::X ? major_start + major_sign * k
                                     : minor_start + minor_sign * offset(k);
    }
    constexpr std::int64_t y(std::int64_t k) const {
        return major_axis == Axis::X ? minor_start + minor_sign * offset(k)
                                     : major_start + major_sign * k;
    }
};

constexpr LineWalk line_walk(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                             LineAlgorithm algorithm) {
    const std::int64_t dx = x1 - x0;
    const std::int64_t dy = y1 - y0;
    const std::int64_t adx = dx < 0 ? -dx : dx;
    const std::int64_t ady = dy < 0 ? -dy : dy;
    const int sx = dx < 0 ? -1 : 1;
    const int sy = dy < 0 ? -1 : 1;
    // Selects rather than two branches: the orientation of a random line is unpredictable.
    const bool x_major = adx >= ady;
    LineWalk w;
    w.major_start = x_major ? x0 : y0;
    w.minor_start = x_major ? y0 : x0;
    w.steps = x_major ? adx : ady;
    w.rise = x_major ? ady : adx;
    w.major_sign = x_major ? sx : sy;
    w.minor_sign = x_major ? sy : sx;
    w.major_axis = x_major ? Axis::X : Axis::Y;
    const bool ties_away_from_a =
        algorithm == LineAlgorithm::Bresenham ? w.major_sign > 0 : w.minor_sign > 0;
    w.bias = ties_away_from_a ? w.steps : w.steps - 1;
    return w;
}

// The state of a walk at step k: the minor offset, and the decision variable
// (2·k·rise + bias) mod (2·steps) - 2·steps, which reaches 0 when the next minor step is due.
// O(1) for any k (128-bit arithmetic where 64 bits could overflow).
struct WalkStart {
    std::int64_t offset = 0;
    std::int64_t decision = 0;
};

constexpr WalkStart walk_start(const LineWalk& w, std::int64_t k) {
    if (w.steps == 0) {
        return {0, 0};
    }
    const std::int64_t two_steps = 2 * w.steps;
    if (k == 0) {
        return {0, w.bias - two_steps};
    }
    constexpr std::int64_t small = std::int64_t{1} << 30;
    if (k < small && w.rise < small) {
        const std::int64_t numerator = 2 * k * w.rise + w.bias;
        return {numerator / two_steps, numerator % two_steps - two_steps};
    }
    __extension__ using Wide = __int128;
    const Wide numerator = Wide{2} * k * w.rise + w.bias;
    return {static_cast<std::int64_t>(numerator / two_steps),
            static_cast<std::int64_t>(numerator % two_steps) - two_steps};
}

constexpr std::int64_t LineWalk::offset(std::int64_t k) const {
    return walk_start(*this, k).offset;
}

// Steps first … last (inclusive) of a walk.
struct StepRange {
    std::int64_t first = 0;
    std::int64_t last = -1;

    constexpr bool empty() const { return first > last; }
    friend constexpr bool operator==(const StepRange&, const StepRange&) = default;
};

// An inclusive integer box, wide enough for unclipped lines.
struct WideBox {
    std::int64_t x0 = 0;
    std::int64_t y0 = 0;
    std::int64_t x1 = -1;
    std::int64_t y1 = -1;
};

// The steps of w whose pixels lie in box: an interval, since both coordinates are monotone in
// k. O(1): the first and last steps are found by inverting offset(), not by walking.
StepRange steps_inside(const LineWalk& w, const WideBox& box);

// Walks steps range.first … range.last of w, calling plot(x, y, k) with int64 coordinates.
// The loop is the seeds' Bresenham loop; the decision variable of the first step is computed
// in O(1), so a clipped walk starts where the visible part starts.
template <class Plot>
constexpr void walk_line(const LineWalk& w, StepRange range, Plot&& plot) {
    if (range.empty()) {
        return;
    }
    assert(range.first >= 0 && range.last <= w.steps);
    const WalkStart start = walk_start(w, range.first);
    std::int64_t major = w.major_start + w.major_sign * range.first;
    std::int64_t minor = w.minor_start + w.minor_sign * start.offset;
    const std::int64_t two_rise = 2 * w.rise;
    const std::int64_t two_steps = 2 * w.steps;
    std::int64_t decision = start.decision;
    for (std::int64_t k = range.first;; ++k) {
        if (w.major_axis == Axis::X) {
            plot(major, minor, k);
        } else {
            plot(minor, major, k);
        }
        if (k == range.last) {
            break;
        }
        major += w.major_sign;
        decision += two_rise;
        if (decision >= 0) {
            minor += w.minor_sign;
            decision -= two_steps;
        }
    }
}

// Bresenham's line from (x0, y0) to (x1, y1), both end points included, calling plot(x, y) in
// order from (x0, y0).
template <class Plot>
constexpr void bresenham_line(int x0, int y0, int x1, int y1, Plot&& plot) {
    const LineWalk w = line_walk(x0, y0, x1, y1, LineAlgorithm::Bresenham);
    walk_line(w, {0, w.steps}, [&](std::int64_t x, std::int64_t y, std::int64_t) {
        plot(static_cast<int>(x), static_cast<int>(y));
    });
}

// The DDA line from (x0, y0) to (x1, y1), both end points included, calling plot(x, y) in order
// from (x0, y0): pixel k is (x0 + k·dx/steps, y0 + k·dy/steps) rounded half up.
template <class Plot>
constexpr void dda_line(int x0, int y0, int x1, int y1, Plot&& plot) {
    const LineWalk w = line_walk(x0, y0, x1, y1, LineAlgorithm::Dda);
    walk_line(w, {0, w.steps}, [&](std::int64_t x, std::int64_t y, std::int64_t) {
        plot(static_cast<int>(x), static_cast<int>(y));
    });
}

// Canvas entry points. Points are device-space doubles; a point names pixel (floor x, floor y)
// and the line's pixels are those of the walk between the two named pixels, whatever the clip
// box: clipping keeps exactly the pixels of the unclipped line that fall inside the box, with
// the same pattern phases. Exact while |coordinates| <= 2^40 (exact_coordinate_limit); end
// points farther out are first clipped in double to the box ±2^40 (then the pixels and the
// phase are those of the clipped segment, an approximation). A segment with a NaN or infinite
// coordinate draws nothing and uses no pattern steps. Nothing is ever written outside the
// canvas's clip box.

inline constexpr double exact_coordinate_limit = 1099511627776.0; // 2^40

enum class PolylineClosure : std::uint8_t { Open, Closed };

// How a line is stroked. mask: BGI's 16-bit line style, bit 15 first, one bit per pixel step
// (a step of a wide line is its whole run). width >= 1 (smaller counts as 1; more than 2^20 as
// 2^20): each step is a run of `width` pixels across the major axis (a vertical run for an
// x-major line), from centre - (width-1)/2 to centre + width/2, so an even width puts the extra
// pixel on the +y (x-major) or +x (y-major) side. Ends are butt ends (the end point's run);
// polyline corners get a round join: the pixels whose centres lie within width/2 of the centre
// of the end point's W×W square, drawn when the corner pixel's style bit is set.
struct Stroke {
    Color color = colors::white;
    std::uint16_t mask = 0xFFFF;
    int width = 1;
    LineAlgorithm algorithm = LineAlgorithm::Bresenham;
};

// The strokes the fast paths of this file take: solid, 1 pixel wide, opaque.
constexpr bool thin_opaque_solid(const Stroke& stroke) {
    return stroke.mask == 0xFFFF && stroke.width <= 1 && stroke.color.opaque();
}

// Whether both coordinates lie strictly inside the lines' exact range (false for NaN): what a
// recording of device points (bands, line art) keeps exact.
inline bool inside_exact_range(Point p) {
    return std::fabs(p.x) < exact_coordinate_limit && std::fabs(p.y) < exact_coordinate_limit;
}

// A 1-pixel solid line from a to b (both end points included). Opaque colours are written,
// translucent ones blended (source over); no pixel of one line is visited twice.
void draw_line(Canvas& canvas, Point a, Point b, Color color,
               LineAlgorithm algorithm = LineAlgorithm::Bresenham);

// A stroked line from a to b. phase (taken mod 16) is the pattern index of a's pixel: step k
// uses bit 15 - (phase + k) mod 16 of the mask. On return phase is the index after b's pixel,
// (phase + steps + 1) mod 16, so the pattern runs on into the next line.
void stroke_line(Canvas& canvas, Point a, Point b, const Stroke& stroke, int& phase);

// A stroked polyline through points (Closed adds the segment from the last point back to the
// first). Each vertex pixel is drawn once: segments after the first leave out their first pixel
// and a closed polyline's last segment its last one too, and the pattern runs on continuously:
// the first pixel has index phase, and on return phase is the index after the last pixel drawn.
// Interior vertices (every vertex when closed) get the round join when width >= 2. A
// translucent polyline of two or more segments is first rasterized into a coverage mask over
// its bounding box (clipped), then every covered pixel is blended exactly once, joins and
// self-crossings included. One point draws that point's pixel (its run when wide).
void stroke_polyline(Canvas& canvas, std::span<const Point> points, PolylineClosure closure,
                     const Stroke& stroke, int& phase);

// stroke_polyline from phase 0, the final phase not wanted (a polyline, rectangle or curve
// instruction): the same pixels. An opaque solid 1-pixel stroke then needs no per-segment
// pattern bookkeeping, so a segment beyond one side of the clip box costs a test of the codes
// of its end points.
void stroke_shape(Canvas& canvas, std::span<const Point> points, PolylineClosure closure,
                  const Stroke& stroke);

// stroke_polyline by its general path alone: every segment planned as a clipped step range and
// written through the pattern and width machinery. The same pixels and phase; stroke_polyline
// takes shorter paths for solid 1-pixel strokes (one line; opaque polylines, whose segments
// inside the clip box are walked straight on the memory), and the differential tests hold
// them to this one.
void stroke_polyline_reference(Canvas& canvas, std::span<const Point> points,
                               PolylineClosure closure, const Stroke& stroke, int& phase);

// ---------------------------------------------------------------------------------------------
// The fast path of solid 1-pixel opaque lines.

// The 64-bit step of a walk of `steps` major steps (2^14 or more): unit = ceil(2^64 / steps)
// (mod 2^64), and floor(2^63 / steps), the start's correction for the tie rule.
struct StepReciprocal {
    std::uint64_t unit = 0;
    std::uint64_t half_over_steps = 0;
};

constexpr StepReciprocal step_reciprocal(std::uint64_t steps) {
    return {~std::uint64_t{0} / steps + 1, (std::uint64_t{1} << 63) / steps};
}

// Shorter walks look their 44-bit step up below this many steps (the two 64-bit divisions are
// most of a short line's set-up latency) and divide above it.
inline constexpr std::size_t step_reciprocal_table_size = 256;

// The 44-bit step of a walk of fewer than 2^14 steps (every line inside a frame):
// unit = ceil(2^44 / steps) and floor(2^43 / steps). With F = rise·unit and
// A = 2^43 (or 2^43 - floor(2^43 / steps)) the value floor((k·F + A) / 2^44) is the minor
// offset of step k: A is rounded up by less than one unit of 2^-44 and k·F by less than
// k·rise units, so the error is below (1 + steps·rise) / 2^44 < 2^28 / 2^44 = 2^-16, less
// than 1 / (2·steps) > 2^-15, the distance of any true value from the next integer (the
// argument of opaque_walk_memory). The offset (< 2^14) sits above the fraction in the same
// register, and k·F + A < 2^58 never overflows. Looked up below 256 steps, divided above.
inline constexpr int fine_fraction_bits = 44;
inline constexpr std::uint64_t fine_walk_limit = std::uint64_t{1} << 14; // steps below this

struct ShortStepReciprocal {
    std::uint64_t unit = 0;
    std::uint64_t half_over_steps = 0;
};

constexpr ShortStepReciprocal fine_step_reciprocal(std::uint64_t steps) {
    return {((std::uint64_t{1} << fine_fraction_bits) + steps - 1) / steps,
            (std::uint64_t{1} << (fine_fraction_bits - 1)) / steps};
}

inline constexpr auto short_step_reciprocals = [] {
    std::array<ShortStepReciprocal, step_reciprocal_table_size> table{};
    for (std::uint64_t steps = 1; steps < table.size(); ++steps) {
        table[steps] = fine_step_reciprocal(steps);
    }
    return table;
}();

// The 44-bit reciprocals of a walk of 1 … fine_walk_limit - 1 steps: looked up below
// step_reciprocal_table_size steps (the divisions head a short line's latency), divided above.
inline ShortStepReciprocal fine_reciprocal(std::uint64_t steps) {
    return steps < step_reciprocal_table_size ? short_step_reciprocals[steps]
                                              : fine_step_reciprocal(steps);
}

// The pixel loop of the 44-bit walk: `pixels` steps from the one whose state (k·F + A) is
// `state`, q being the address (as an integer) of that step's major position at minor offset
// 0, which may lie outside the buffer; then `end`, the last step's pixel, which an even count
// has just written (no branch on the parity). q walks as an integer: after the last pair it
// is one or two steps past the end.
[[gnu::always_inline]] inline void fine_walk_pixels(std::uintptr_t q, std::ptrdiff_t major_delta,
                                                    std::ptrdiff_t minor_delta, std::uint64_t state,
                                                    std::uint64_t step, std::uint64_t pixels,
                                                    std::uint32_t* end, std::uint32_t value) {
    const auto major_bytes = static_cast<std::uintptr_t>(major_delta) * sizeof(std::uint32_t);
    const auto minor_bytes = static_cast<std::uintptr_t>(minor_delta) * sizeof(std::uint32_t);
    const auto offset = [&] {
        const auto minor = static_cast<std::uintptr_t>(state >> fine_fraction_bits);
        state += step;
        return minor * minor_bytes;
    };
    for (auto pairs = pixels / 2; pairs > 0; --pairs) {
        *reinterpret_cast<std::uint32_t*>(q + offset()) = value;
        *reinterpret_cast<std::uint32_t*>(q + major_bytes + offset()) = value;
        q += 2 * major_bytes;
    }
    *end = value;
}

// The walk of stroke_line from the pixel at p (memory; rows `stride` pixels apart, downwards)
// over (dx, dy) device pixels (y up) in one opaque colour, every step, with line_walk's tie
// rule. Every pixel of the walk must lie in the buffer, and max(|dx|, |dy|) < 2^20.
//
// The minor offset of step k, floor((2·k·rise + bias) / (2·steps)), is kept as a 64-bit binary
// fraction: acc = (k·F + A) mod 2^64 with F and A the fraction's step and start rounded up, and
// the carry out of acc + F is the minor step. The rounding error after k steps is below
// (k·rise + 1) / 2^64 < 1 / (2·steps), less than the distance of any true value
// (a multiple of 1 / (2·steps)) from the next integer, so every floor is exact. The carry
// keeps the loop-carried chain at one addition a pixel, where the decision variable's
// compare-and-correct needs four. A diagonal (rise = steps) takes F = A = 2^64 - 1: acc falls
// by one a step from 2^64 - 1, so every one of its fewer than 2^20 steps carries. A line of
// fewer than 2^14 steps (any line inside a frame) keeps a 44-bit fraction instead, below the
// offset in one register (fine_step_reciprocal): 6 instructions a pixel instead of 8.
// The pair loops walk their position as an integer: after the last pair it is one or two
// steps past the end, where a pointer could lie outside the buffer.
//
// The orientation of a random line is unpredictable, so the set-up selects by masks (sign
// masks, and x_major all ones when |dx| >= |dy|) instead of by branches: a mispredicted
// branch costs more than the whole set-up.
// Returns the walk's steps, max(|dx|, |dy|).
[[gnu::always_inline]] inline std::int64_t
opaque_walk_memory(std::uint32_t* p, std::ptrdiff_t stride, std::int64_t dx, std::int64_t dy,
                   LineAlgorithm algorithm, std::uint32_t value) {
    if (dy == 0) {
        const std::int64_t steps = dx < 0 ? -dx : dx;
        fill_pixels(dx < 0 ? p + dx : p, static_cast<int>(steps) + 1, value);
        return steps;
    }
    const std::int64_t x_negative = dx >> 63;
    const std::int64_t y_negative = dy >> 63;
    const std::int64_t adx = (dx ^ x_negative) - x_negative;
    const std::int64_t ady = (dy ^ y_negative) - y_negative;
    // All ones when |dx| >= |dy|. The pairs that depend on it are swapped by masks: g++ makes
    // a branch of std::max and std::min, or of selects of two values on one condition, and
    // that branch is unpredictable.
    const std::int64_t x_major = (ady - adx - 1) >> 63;
    const std::int64_t length_swap = (adx ^ ady) & x_major;
    const std::int64_t steps = ady ^ length_swap;
    const std::int64_t rise = adx ^ length_swap;
    const std::ptrdiff_t x_delta = x_negative | 1;
    const std::ptrdiff_t y_delta = y_negative != 0 ? stride : -stride; // dy < 0: one row down
    const std::ptrdiff_t swap = (x_delta ^ y_delta) & x_major;
    const std::ptrdiff_t major_delta = y_delta ^ swap;
    const std::ptrdiff_t minor_delta = x_delta ^ swap;
    assert(steps < (std::int64_t{1} << 20));
    // Bresenham breaks a tie away from the start when it has the smaller major coordinate
    // (bias = steps), DDA when it has the smaller minor coordinate; else bias = steps - 1.
    // `toward` is all ones when the tie goes towards the start: the sign mask of the major
    // (Bresenham) or minor (DDA) delta. The major delta is never 0 here (dy != 0); a minor
    // delta of 0 (dx = 0, y-major) has rise 0, where the tie rule changes nothing.
    const std::int64_t sign_swap = (x_negative ^ y_negative) & x_major;
    const auto toward = static_cast<std::uint64_t>(
        (algorithm == LineAlgorithm::Bresenham ? y_negative : x_negative) ^ sign_swap);
    const auto unsigned_steps = static_cast<std::uint64_t>(steps);
    std::uint32_t* const end = p + dx - dy * stride;
    if (unsigned_steps < fine_walk_limit) {
        // The fraction in 44 bits (exact, see fine_step_reciprocal) below the minor offset
        // itself, which the carries build up in the upper bits: no carry to test, and a
        // diagonal (a step of 2^44 + e) needs no case of its own.
        const ShortStepReciprocal reciprocal = fine_reciprocal(unsigned_steps);
        const std::uint64_t step = static_cast<std::uint64_t>(rise) * reciprocal.unit;
        const std::uint64_t state =
            (std::uint64_t{1} << (fine_fraction_bits - 1)) - (reciprocal.half_over_steps & toward);
        fine_walk_pixels(reinterpret_cast<std::uintptr_t>(p), major_delta, minor_delta, state, step,
                         unsigned_steps + 1, end, value);
        return steps;
    }
    const StepReciprocal reciprocal = step_reciprocal(unsigned_steps);
    const std::uint64_t diagonal = std::uint64_t{0} - (rise == steps);
    const std::uint64_t step = (static_cast<std::uint64_t>(rise) * reciprocal.unit) | diagonal;
    // bias / (2·steps) = 1/2, or 1/2 - 1/(2·steps) rounded up.
    std::uint64_t acc =
        ((std::uint64_t{1} << 63) - (reciprocal.half_over_steps & toward)) | diagonal;
    const auto major_bytes = static_cast<std::uintptr_t>(major_delta) * sizeof(std::uint32_t);
    const auto minor_bytes = static_cast<std::uintptr_t>(minor_delta) * sizeof(std::uint32_t);
    const auto at = [](std::uintptr_t position) {
        return reinterpret_cast<std::uint32_t*>(position);
    };
    std::uintptr_t position = reinterpret_cast<std::uintptr_t>(p);
    const auto advance = [&] {
        const std::uint64_t next = acc + step;
        const std::uintptr_t carry = next < acc;
        acc = next;
        position += major_bytes + (minor_bytes & (std::uintptr_t{0} - carry));
    };
    // Pixels in pairs, then the end pixel (offset(steps) = rise), which an even count has just
    // written: no branch on the parity.
    for (auto pairs = static_cast<std::uint64_t>(steps + 1) / 2; pairs > 0; --pairs) {
        *at(position) = value;
        advance();
        *at(position) = value;
        advance();
    }
    *end = value;
    return steps;
}

// ---------------------------------------------------------------------------------------------
// Prepared polylines: opaque solid 1-pixel lines between integer pixels whose walks are set up
// once (line art keeps them between frames) and drawn into any clip box.

// How a prepared line is drawn: the 44-bit walk, a row fill (dy = 0), or, for 2^14 steps or
// more (never inside a frame), the general clipped walk.
enum class PreparedForm : std::uint32_t { Fine, Horizontal, Long };

// A vertex of a prepared polyline: its pixel, and the set-up of the walk of the line to the
// next vertex (if any) that opaque_walk_memory would compute from the two pixels:
//     walk = steps | rise << 14 | x_major << 28 | x_negative << 29 | y_negative << 30
//            | toward << 31
// (steps and rise only in the Fine and Horizontal forms; toward: the tie goes towards the
// vertex). 16 bytes, as the device point it replaces.
struct PreparedVertex {
    std::int32_t x = 0;
    std::int32_t y = 0;
    std::uint32_t walk = 0;
    PreparedForm form = PreparedForm::Fine;
};

// Vertex pixels lie in (-2^30, 2^30) (pixel_of's range), so that their differences fit in 32
// bits and a vertex address is one product away.
inline constexpr std::int32_t prepared_coordinate_limit = std::int32_t{1} << 30;

inline constexpr int prepared_rise_shift = 14;
inline constexpr std::uint32_t prepared_length_mask = (std::uint32_t{1} << 14) - 1;

// Sets up a's walk and form for the line from a's pixel to b's (both within
// prepared_coordinate_limit: the differences fit in 32 bits). In 32-bit arithmetic and
// selects: a recording prepares lines of unpredictable orientations.
constexpr void prepare_line(PreparedVertex& a, const PreparedVertex& b, LineAlgorithm algorithm) {
    const std::uint32_t dx = static_cast<std::uint32_t>(b.x) - static_cast<std::uint32_t>(a.x);
    const std::uint32_t dy = static_cast<std::uint32_t>(b.y) - static_cast<std::uint32_t>(a.y);
    const std::uint32_t x_negative = dx >> 31;
    const std::uint32_t y_negative = dy >> 31;
    const std::uint32_t adx = (dx ^ (0u - x_negative)) + x_negative;
    const std::uint32_t ady = (dy ^ (0u - y_negative)) + y_negative;
    const std::uint32_t x_major = ady <= adx;
    const std::uint32_t steps = x_major != 0 ? adx : ady;
    const std::uint32_t rise = x_major != 0 ? ady : adx;
    // As opaque_walk_memory: the tie goes towards a when the major (Bresenham) or minor (DDA)
    // delta is negative.
    const std::uint32_t major_negative = x_major != 0 ? x_negative : y_negative;
    const std::uint32_t minor_negative = x_negative ^ y_negative ^ major_negative;
    const std::uint32_t toward =
        algorithm == LineAlgorithm::Bresenham ? major_negative : minor_negative;
    const std::uint32_t flags = x_major << 28 | x_negative << 29 | y_negative << 30 | toward << 31;
    const bool fine = steps < fine_walk_limit;
    a.walk = fine ? (steps | rise << prepared_rise_shift | flags) : flags;
    a.form = !fine ? PreparedForm::Long : dy == 0 ? PreparedForm::Horizontal : PreparedForm::Fine;
}

// prepare_line for the lines between consecutive pixels, (x[i], y[i]) to (x[i + 1], y[i + 1])
// for i < count - 1: their walks in walk[i] and forms in form[i], the same values. Four lines
// at a time with SSE2 (a recording's set-up: ~45 instructions a line one by one).
void prepare_lines(const std::int32_t* x, const std::int32_t* y, std::size_t count,
                   LineAlgorithm algorithm, std::uint32_t* walk, PreparedForm* form);

// Where a prepared polyline lies against the clip box: Inside when every vertex is in it (the
// caller knows it from a box; no vertex is then classified), else Across.
enum class Containment : std::uint8_t { Inside, Across };

// The pixels of stroke_shape(canvas, points, Open, Stroke{Color{argb}, 0xFFFF, 1, algorithm})
// for points naming the vertices' pixels (one vertex: its pixel), the vertices prepared by
// prepare_line with `algorithm`. Lines inside the clip box go straight to the pixel loop; a
// line beyond one side costs a test of its vertices' codes; a cut line computes its first and
// last visible steps from the prepared set-up.
void stroke_prepared(Canvas& canvas, std::span<const PreparedVertex> vertices, std::uint32_t argb,
                     LineAlgorithm algorithm, Containment containment);

// stroke_prepared for many polylines on one canvas (the runs of a segment's line art): the
// canvas's memory and the memory steps of the eight walk directions found once.
class PreparedCanvas {
public:
    explicit PreparedCanvas(Canvas& canvas);

    const DeviceBox& clip() const { return canvas_.clip(); }

    // stroke_prepared(canvas, vertices, argb, algorithm, containment).
    void stroke(std::span<const PreparedVertex> vertices, std::uint32_t argb,
                LineAlgorithm algorithm, Containment containment);

private:
    struct Deltas {
        std::ptrdiff_t major = 0; // pixels in memory
        std::ptrdiff_t minor = 0;
    };

    // The address of pixel (x, y) as an integer (wrapping, as the walks' positions).
    std::uintptr_t address(std::int32_t x, std::int32_t y) const {
        return reinterpret_cast<std::uintptr_t>(bottom_) +
               (static_cast<std::uintptr_t>(x) -
                static_cast<std::uintptr_t>(y) * static_cast<std::uintptr_t>(stride_)) *
                   sizeof(std::uint32_t);
    }
    void walk(const PreparedVertex& a, const PreparedVertex& b, LineAlgorithm algorithm,
              std::uint32_t value);
    void cut(const PreparedVertex& a, const PreparedVertex& b, LineAlgorithm algorithm,
             std::uint32_t value);

    Canvas& canvas_;
    std::uint32_t* bottom_; // device row 0
    std::ptrdiff_t stride_;
    std::array<Deltas, 8> deltas_{};
    // Indexed by the delta's sign bit (1: negative).
    std::array<std::int64_t, 2> near_x_{};
    std::array<std::int64_t, 2> far_x_{};
    std::array<std::int64_t, 2> near_y_{};
    std::array<std::int64_t, 2> far_y_{};
};

// Solid 1-pixel lines in opaque colours on one canvas, for a caller that draws many: a line
// whose end points both name pixels in the clip box is walked straight on the memory, with no
// clipping set-up; any other goes to stroke_line. The pixels and the phase are stroke_line's
// (the phase left in 0 … 15).
class OpaqueLines {
public:
    explicit OpaqueLines(Canvas& canvas)
        : canvas_(canvas), clip_(canvas.clip()), x_end_(clip_.x1 + 1.0), y_end_(clip_.y1 + 1.0),
          stride_(canvas.height() >= 2 ? canvas.row(0) - canvas.row(1) : 0),
          bottom_(canvas.height() >= 1 ? canvas.row(0) : nullptr) {}

    void line(Point a, Point b, std::uint32_t argb, LineAlgorithm algorithm, int& phase) {
        // False for NaN; inside a clip box of non-negative pixels, floor is truncation.
        if (a.x >= clip_.x0 && a.x < x_end_ && a.y >= clip_.y0 && a.y < y_end_ && b.x >= clip_.x0 &&
            b.x < x_end_ && b.y >= clip_.y0 && b.y < y_end_) {
            const auto x0 = static_cast<std::int64_t>(a.x);
            const auto y0 = static_cast<std::int64_t>(a.y);
            const std::int64_t dx = static_cast<std::int64_t>(b.x) - x0;
            const std::int64_t dy = static_cast<std::int64_t>(b.y) - y0;
            const std::int64_t steps =
                opaque_walk_memory(bottom_ - y0 * stride_ + x0, stride_, dx, dy, algorithm, argb);
            phase = static_cast<int>(((phase & 15) + steps + 1) & 15);
            return;
        }
        // Wholly beyond one side of the clip box (as in a band of the frame): nothing to draw,
        // only the phase to run on.
        const bool beyond = (a.y < clip_.y0 && b.y < clip_.y0) ||
                            (a.y >= y_end_ && b.y >= y_end_) ||
                            (a.x < clip_.x0 && b.x < clip_.x0) || (a.x >= x_end_ && b.x >= x_end_);
        if (beyond && std::fabs(a.x) < exact_coordinate_limit &&
            std::fabs(a.y) < exact_coordinate_limit && std::fabs(b.x) < exact_coordinate_limit &&
            std::fabs(b.y) < exact_coordinate_limit) {
            const std::int64_t dx = floor_to_int(b.x) - floor_to_int(a.x);
            const std::int64_t dy = floor_to_int(b.y) - floor_to_int(a.y);
            const std::int64_t steps = std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
            phase = static_cast<int>(((phase & 15) + steps + 1) & 15);
            return;
        }
        line_outside(a, b, argb, algorithm, phase);
    }

private:
    // floor(v) for |v| < 2^40.
    static std::int64_t floor_to_int(double v) {
        const auto truncated = static_cast<std::int64_t>(v);
        return static_cast<double>(truncated) > v ? truncated - 1 : truncated;
    }
    void line_outside(Point a, Point b, std::uint32_t argb, LineAlgorithm algorithm, int& phase);

    Canvas& canvas_;
    DeviceBox clip_;
    double x_end_;
    double y_end_;
    std::ptrdiff_t stride_;
    std::uint32_t* bottom_; // device row 0
};

} // namespace df::raster
