// Conics: closed-form rows of the midpoint circle and ellipse, arc ranges and end points, and the
// Canvas entry points (outlines, fills, thick rings, arcs, pie slices, sectors).
//
// Small conics are walked with the seeds' algorithms (conic.hpp); large ones (radius above
// walk_radius_limit) only compute the rows the clip box can see, each in O(1) from the closed
// forms below, which give the same pixels (proved in docs/algorithms/conics.md, tested in
// conic_test.cpp). Arcs and wedges select pixels by angle with bisection along each row, where
// the angle is monotonic.
#include "raster/conic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace df::raster {

namespace {

using detail::int128;
using i64 = std::int64_t;

// floor(sqrt(v)) for 0 <= v < 2^63.
i64 floor_sqrt(i64 v) {
    if (v <= 0) {
        return 0;
    }
    i64 s = static_cast<i64>(std::sqrt(static_cast<double>(v)));
    while (s > 0 && s * s > v) {
        --s;
    }
    while ((s + 1) * (s + 1) <= v) {
        ++s;
    }
    return s;
}

// Smallest s >= 0 with s * s >= v.
i64 ceil_sqrt(i64 v) {
    const i64 s = floor_sqrt(v);
    return s * s < v ? s + 1 : s;
}

// floor(sqrt(v)) for 0 <= v < 2^126.
i64 floor_sqrt(int128 v) {
    if (v <= 0) {
        return 0;
    }
    i64 s = static_cast<i64>(std::sqrt(static_cast<long double>(v)));
    if (s > 0) {
        // One Newton step, in case long double is no wider than double (valgrind).
        s = static_cast<i64>((s + v / s) / 2);
    }
    while (s > 0 && int128{s} * s > v) {
        --s;
    }
    while (int128{s + 1} * (s + 1) <= v) {
        ++s;
    }
    return s;
}

i64 ceil_sqrt(int128 v) {
    const i64 s = floor_sqrt(v);
    return int128{s} * s < v ? s + 1 : s;
}

// floor(a / b) and ceil(a / b) for b > 0.
template <class T>
T floor_div(T a, T b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}
template <class T>
T ceil_div(T a, T b) {
    return -floor_div<T>(-a, b);
}

int saturate(i64 v) {
    return static_cast<int>(
        std::clamp<i64>(v, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

int clamp_radius(int r) {
    return std::min(r, max_conic_radius);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Angles

ArcRange ArcRange::from_degrees(double start_degrees, double end_degrees) {
    ArcRange range;
    if (!std::isfinite(start_degrees) || !std::isfinite(end_degrees)) {
        return range;
    }
    double start = std::fmod(start_degrees, 360.0);
    if (start < 0.0) {
        start += 360.0;
    }
    if (start >= 360.0) {
        start = 0.0;
    }
    range.start = start;
    double sweep = end_degrees - start_degrees;
    if (!std::isfinite(sweep)) {
        sweep = sweep > 0.0 ? 360.0 : 0.0;
    }
    if (sweep >= 360.0) {
        range.full = true;
        range.end = start + 360.0;
        return range;
    }
    if (sweep < 0.0) {
        sweep = std::fmod(sweep, 360.0);
        if (sweep < 0.0) {
            sweep += 360.0;
        }
        if (sweep >= 360.0) {
            sweep = 0.0;
        }
    }
    range.end = start + sweep;
    if (range.end - 360.0 >= range.start) {
        // A sweep a rounding short of 360: the two plain intervals would share a pixel.
        range.full = true;
    }
    return range;
}

double polar_angle(std::int64_t dx, std::int64_t dy) {
    double t =
        std::atan2(static_cast<double>(dy), static_cast<double>(dx)) * (180.0 / std::numbers::pi);
    if (t < 0.0) {
        t += 360.0;
    }
    return t >= 360.0 ? 0.0 : t;
}

double elliptic_angle(std::int64_t dx, std::int64_t dy, std::int64_t rx, std::int64_t ry) {
    if (rx == ry || rx == 0 || ry == 0) {
        return polar_angle(dx, dy);
    }
    double t = std::atan2(static_cast<double>(dy) * static_cast<double>(rx),
                          static_cast<double>(dx) * static_cast<double>(ry)) *
               (180.0 / std::numbers::pi);
    if (t < 0.0) {
        t += 360.0;
    }
    return t >= 360.0 ? 0.0 : t;
}

// ---------------------------------------------------------------------------------------------
// Closed forms

QuadrantRun circle_quadrant_run(std::int64_t radius, std::int64_t y) {
    assert(radius >= 0 && radius <= max_conic_radius && y >= 0 && y <= radius);
    // Y(x) = round(sqrt(r^2 - x^2)) is the y with y^2 - y < r^2 - x^2 <= y^2 + y.
    const i64 d = radius * radius - y * y;
    i64 round_root = floor_sqrt(d);
    if (d > round_root * round_root + round_root) {
        ++round_root;
    }
    QuadrantRun run{y, std::numeric_limits<i64>::max(), std::numeric_limits<i64>::min()};
    // The second octant's pixel of this row: (Y(y), y) when y <= Y(y).
    if (y <= round_root) {
        run.left = run.right = round_root;
    }
    // First-octant pixels of this row: Y(x) == y, i.e. d - y <= x^2 < d + y, and x <= y.
    const i64 lo = ceil_sqrt(std::max<i64>(0, d - y));
    const i64 hi = std::min(ceil_sqrt(d + y) - 1, y);
    if (lo <= hi) {
        run.left = std::min(run.left, lo);
        run.right = std::max(run.right, hi);
    }
    assert(run.left <= run.right);
    return run;
}

EllipseQuadrant::EllipseQuadrant(std::int64_t rx, std::int64_t ry) : rx_(rx), ry_(ry) {
    assert(rx >= 0 && ry >= 0 && rx <= max_conic_radius && ry <= max_conic_radius);
    if (rx == 0 || ry == 0) {
        return;
    }
    // Region 1 continues from a point while 2 ry^2 x < 2 rx^2 y. Along the rounded curve that
    // predicate is true and then false, so bisection finds the last point it holds at.
    const int128 rx2 = int128{rx} * rx;
    const int128 ry2 = int128{ry} * ry;
    auto continues = [&](i64 x) {
        return ry2 * x < rx2 * region1_height(x);
    };
    i64 lo = 0;
    i64 hi = rx - 1;
    while (lo < hi) {
        const i64 mid = lo + (hi - lo + 1) / 2;
        if (continues(mid)) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    // The seed's last region-1 step, from (lo, y) with p = 4 f(lo + 1, y - 1/2). This one step
    // may leave the rounded curve (where it is steeper than 1), so it is taken as the seed does.
    const i64 y = region1_height(lo);
    const int128 x2 = 2 * int128{lo} + 2;
    const int128 y2 = 2 * int128{y} - 1;
    const int128 p = ry2 * x2 * x2 + rx2 * y2 * y2 - 4 * rx2 * ry2;
    end_x_ = lo + 1;
    end_y_ = p < 0 ? y : y - 1;
    before_end_y_ = y;
    // Region 2 moves x one column at most per row, towards region2_target(y). Below the row where
    // the curve's slope is 1 the target itself moves one column at most per row, so from there
    // on region 2 either waits for the target (ahead) or chases it (behind) in closed form. The
    // rows between are walked (at most one in practice, see the tests).
    const i64 slope_one_row = floor_sqrt(ry2 * ry2 / (rx2 + ry2));
    follow_y_ = end_y_;
    follow_x_ = end_x_;
    while (follow_y_ > slope_one_row && follow_y_ > 0) {
        --follow_y_;
        if (follow_x_ < region2_target(follow_y_)) {
            ++follow_x_;
        }
    }
    follow_ahead_ = follow_x_ >= region2_target(follow_y_);
}

// The y region 1 takes in column x (0 <= x < rx): the curve's height h rounded with ties down,
// i.e. the smallest y >= 0 with f(x, y + 1/2) >= 0.
std::int64_t EllipseQuadrant::region1_height(std::int64_t x) const {
    const int128 rx2 = int128{rx_} * rx_;
    const int128 g = ceil_div<int128>(4 * int128{ry_} * ry_ * (rx2 - int128{x} * x), rx2);
    const i64 c = ceil_sqrt(g); // 2y + 1 >= c
    return c / 2;
}

// The x region 2 aims at in row y: the largest x with f(x - 1/2, y) <= 0 (ties outwards).
std::int64_t EllipseQuadrant::region2_target(std::int64_t y) const {
    const int128 ry2 = int128{ry_} * ry_;
    const int128 h = 4 * int128{rx_} * rx_ * (ry2 - int128{y} * y);
    return (floor_sqrt(h / ry2) + 1) / 2;
}

// Smallest x whose column height is at most y: f(x, y + 1/2) >= 0.
std::int64_t EllipseQuadrant::region1_left(std::int64_t y) const {
    const int128 rx2 = int128{rx_} * rx_;
    const int128 ry2 = int128{ry_} * ry_;
    const int128 b = 4 * rx2 * ry2 - rx2 * (2 * int128{y} + 1) * (2 * int128{y} + 1);
    if (b <= 0) {
        return 0;
    }
    return ceil_sqrt(ceil_div<int128>(b, 4 * ry2));
}

// Largest x whose column height is at least y: f(x, y - 1/2) < 0; -1 if none.
std::int64_t EllipseQuadrant::region1_right(std::int64_t y) const {
    const int128 rx2 = int128{rx_} * rx_;
    const int128 ry2 = int128{ry_} * ry_;
    const int128 a = 4 * rx2 * ry2 - rx2 * (2 * int128{y} - 1) * (2 * int128{y} - 1);
    if (a <= 0) {
        return -1;
    }
    return floor_sqrt((a - 1) / (4 * ry2));
}

QuadrantRun EllipseQuadrant::run(std::int64_t y) const {
    assert(y >= 0 && y <= ry_);
    if (rx_ == 0) {
        return {y, 0, 0};
    }
    if (ry_ == 0) {
        return {0, 0, rx_};
    }
    if (y > end_y_) {
        return {y, region1_left(y), std::min(region1_right(y), end_x_ - 1)};
    }
    if (y == end_y_) {
        const i64 left = before_end_y_ == end_y_ ? region1_left(y) : end_x_;
        return {y, left, y == 0 ? rx_ : end_x_};
    }
    i64 x = 0;
    if (y >= follow_y_) {
        x = end_x_;
        for (i64 row = end_y_ - 1; row >= y; --row) {
            if (x < region2_target(row)) {
                ++x;
            }
        }
    } else if (follow_ahead_) {
        x = std::max(follow_x_, region2_target(y));
    } else {
        x = std::min(follow_x_ + (follow_y_ - y), region2_target(y));
    }
    return {y, x, x};
}

QuadrantRun RadiusLine::row(std::int64_t y) const {
    const i64 adx = dx < 0 ? -dx : dx;
    const i64 ady = dy < 0 ? -dy : dy;
    const i64 n = std::max(adx, ady);
    const QuadrantRun none{y, 0, -1};
    if (y != 0 && (dy == 0 || (y > 0) != (dy > 0))) {
        return none;
    }
    if (n == 0) {
        return y == 0 ? QuadrantRun{0, 0, 0} : none;
    }
    const i64 k = y < 0 ? -y : y;
    if (ady >= adx) {
        if (k > n) {
            return none;
        }
        // i * m / n rounded half down: ceil((2 i m - n) / 2n).
        const i64 x = ceil_div<i64>(2 * k * adx - n, 2 * n);
        return dx < 0 ? QuadrantRun{y, -x, -x} : QuadrantRun{y, x, x};
    }
    if (k > ady) {
        return none;
    }
    i64 first = 0;
    i64 last = n;
    if (ady != 0) {
        // Steps i whose rounded minor offset is k: 2nk - n < 2 i m <= 2nk + n.
        first = std::max<i64>(0, floor_div<i64>(2 * n * k - n, 2 * ady) + 1);
        last = std::min(n, floor_div<i64>(2 * n * k + n, 2 * ady));
    }
    if (first > last) {
        return none;
    }
    return dx < 0 ? QuadrantRun{y, -last, -first} : QuadrantRun{y, first, last};
}

// ---------------------------------------------------------------------------------------------
// Shapes: what the entry points need of a circle or an ellipse.

namespace {

// cot(degrees): with it, where a boundary ray crosses a row (infinite when parallel to it).
double cotangent(double degrees) {
    const double t = degrees * (std::numbers::pi / 180.0);
    return std::cos(t) / std::sin(t);
}

// An arc range with the cotangents of its boundary rays.
struct AngleRange {
    ArcRange range;
    double cot_start;
    double cot_end;
    explicit AngleRange(const ArcRange& r)
        : range(r), cot_start(cotangent(r.start)), cot_end(cotangent(r.end)) {}
};

struct CircleRows {
    i64 radius;
    QuadrantRun run(i64 y) const { return circle_quadrant_run(radius, y); }
};

struct CircleConic {
    i64 radius;
    i64 top() const { return radius; }
    bool walkable() const { return radius <= walk_radius_limit; }
    template <class Emit>
    void walk_runs(Emit& emit) const {
        circle_quadrant_runs(static_cast<int>(radius), emit);
    }
    CircleRows rows() const { return {radius}; }
    double angle(i64 x, i64 y) const { return polar_angle(x, y); }
    // The x where the ray with this cotangent crosses row y (x / y = cot t).
    double crossing_x(i64 y, double cot) const { return static_cast<double>(y) * cot; }
    bool degenerate() const { return radius == 0; }
    i64 radius_x() const { return radius; }
    i64 radius_y() const { return radius; }
};

struct EllipseConic {
    i64 rx;
    i64 ry;
    i64 top() const { return ry; }
    bool walkable() const { return rx <= walk_radius_limit && ry <= walk_radius_limit; }
    template <class Emit>
    void walk_runs(Emit& emit) const {
        ellipse_quadrant_runs(static_cast<int>(rx), static_cast<int>(ry), emit);
    }
    EllipseQuadrant rows() const { return {rx, ry}; }
    double angle(i64 x, i64 y) const { return elliptic_angle(x, y, rx, ry); }
    // The x where the ray with this cotangent crosses row y: x ry / (y rx) = cot t.
    double crossing_x(i64 y, double cot) const {
        return degenerate() ? static_cast<double>(y) * cot
                            : static_cast<double>(y) * static_cast<double>(rx) * cot /
                                  static_cast<double>(ry);
    }
    bool degenerate() const { return rx == 0 || ry == 0; }
    i64 radius_x() const { return rx; }
    i64 radius_y() const { return ry; }
};

// Calls row(y) for every quadrant row y in [0, top] such that row cy + y or cy - y is in the
// clip box.
template <class Row>
void for_each_visible_quadrant_row(i64 top, const DeviceBox& clip, i64 cy, Row&& row) {
    const i64 lo = std::max<i64>(clip.y0 - cy, -top);
    const i64 hi = std::min<i64>(clip.y1 - cy, top);
    if (lo > hi) {
        return;
    }
    i64 first = 0;
    i64 last = 0;
    if (lo >= 0) {
        first = lo;
        last = hi;
    } else if (hi <= 0) {
        first = -hi;
        last = -lo;
    } else {
        last = std::max(hi, -lo);
    }
    for (i64 y = first; y <= last; ++y) {
        row(y);
    }
}

// Calls row(QuadrantRun) for every quadrant row the clip box may see: all rows when the conic
// is small enough to walk (the spans drop what is outside), else only the visible ones, computed
// directly.
template <class Conic, class Row>
void for_each_run(const Conic& conic, const DeviceBox& clip, i64 cy, Row&& row) {
    const i64 top = conic.top();
    if (clip.empty() || cy + top < clip.y0 || cy - top > clip.y1) {
        return;
    }
    if (conic.walkable()) {
        conic.walk_runs(row);
        return;
    }
    const auto rows = conic.rows();
    for_each_visible_quadrant_row(top, clip, cy, [&](i64 y) { row(rows.run(y)); });
}

// Device rows cy + y and cy - y (once when y is 0).
template <class Fn>
void for_both_rows(i64 y, Fn&& fn) {
    fn(y);
    if (y != 0) {
        fn(-y);
    }
}

template <class Fill>
void span64(Canvas& canvas, i64 y, i64 x0, i64 x1, const Fill& fill) {
    const DeviceBox& clip = canvas.clip();
    if (y < clip.y0 || y > clip.y1) {
        return;
    }
    x0 = std::max<i64>(x0, clip.x0);
    x1 = std::min<i64>(x1, clip.x1);
    if (x0 > x1) {
        return;
    }
    canvas.span(static_cast<int>(y), static_cast<int>(x0), static_cast<int>(x1), fill);
}

bool box_inside(const DeviceBox& clip, i64 x0, i64 y0, i64 x1, i64 y1) {
    return x0 >= clip.x0 && x1 <= clip.x1 && y0 >= clip.y0 && y1 <= clip.y1;
}

bool box_misses(const DeviceBox& clip, i64 x0, i64 y0, i64 x1, i64 y1) {
    return clip.empty() || x1 < clip.x0 || x0 > clip.x1 || y1 < clip.y0 || y0 > clip.y1;
}

// Whether the clip box misses the bounding box of the conic.
template <class Conic>
bool misses(const DeviceBox& clip, i64 cx, i64 cy, const Conic& conic) {
    return box_misses(clip, cx - conic.radius_x(), cy - conic.radius_y(), cx + conic.radius_x(),
                      cy + conic.radius_y());
}

// The outline pieces of a quadrant run in one device row: [-right, -left] and [left, right],
// merged when the run touches the vertical axis.
template <class Fn>
void for_each_outline_piece(const QuadrantRun& run, Fn&& fn) {
    if (run.left == 0) {
        fn(-run.right, run.right);
    } else {
        fn(-run.right, -run.left);
        fn(run.left, run.right);
    }
}

// ---------------------------------------------------------------------------------------------
// Outlines and fills

// The seed's step from x - 1 to x (x already incremented) without a branch on the decision
// parameter, whose sign has no pattern a predictor can learn along the octant. Returns all ones
// when y stepped down, else 0.
template <class T>
[[gnu::always_inline]] inline T midpoint_step(T x, T& y, T& p) {
    const T down = ~(p >> std::numeric_limits<T>::digits); // p >= 0
    y += down;
    p += 2 * x + 1 - ((2 * y) & down);
    return down;
}

// A small circle outline wholly inside the clip box in an opaque color: row pointers instead
// of per-pixel row arithmetic and checks.
void opaque_circle_outline_inside(Canvas& canvas, int cx, int cy, int r, std::uint32_t value) {
    std::uint32_t* const centre = canvas.row(cy) + cx;
    if (r == 0) {
        *centre = value;
        return;
    }
    // Device row cy + k is k rows up, i.e. -k * stride in memory. The seed's loop with the
    // row offsets of x and y kept incrementally; the axis and diagonal points outside the loop.
    const std::ptrdiff_t stride = canvas.row(cy) - canvas.row(cy + 1);
    std::ptrdiff_t x = 0;
    std::ptrdiff_t y = r;
    std::ptrdiff_t p = 1 - y;
    std::ptrdiff_t xs = 0;
    std::ptrdiff_t ys = y * stride;
    centre[-ys] = value;
    centre[ys] = value;
    centre[y] = value;
    centre[-y] = value;
    for (;;) {
        ++x;
        xs += stride;
        if (p < 0) {
            p += 2 * x + 1;
        } else {
            --y;
            ys -= stride;
            p += 2 * (x - y) + 1;
        }
        if (x >= y) {
            break;
        }
        centre[-ys + x] = value;
        centre[-ys - x] = value;
        centre[ys + x] = value;
        centre[ys - x] = value;
        centre[-xs + y] = value;
        centre[-xs - y] = value;
        centre[xs + y] = value;
        centre[xs - y] = value;
    }
    if (x == y) {
        centre[-ys + x] = value;
        centre[-ys - x] = value;
        centre[ys + x] = value;
        centre[ys - x] = value;
    }
}

// The first x >= 0 whose octant height Y(x) = round(sqrt(r² - x²)) is at most t (the midpoint
// circle's octant is exactly the points (x, Y(x)) with x <= Y(x): docs/algorithms/conics.md):
// Y(x) <= t exactly when r² - x² <= t² + t. None (the largest i64) when t < 0.
i64 first_x_at_or_below(i64 radius, i64 t) {
    if (t < 0) {
        return std::numeric_limits<i64>::max();
    }
    return t >= radius ? 0 : ceil_sqrt(radius * radius - t * t - t);
}

// The four row families of a circle's octant walk at (x, y): the cap rows cy + y and cy - y
// (pixels cx ± x) and the side rows cy + x and cy - x (pixels cx ± y).
enum CircleFamily : unsigned { cap_above = 1, cap_below = 2, side_above = 4, side_below = 8 };

// The octant walk's state and the memory offsets, from the bottom row's first pixel, of pixel cx
// in each family's row (integers: a pointer is formed only in a visible row and column).
struct CircleWalk {
    i64 x;
    i64 y;
    i64 p;
    std::array<i64, 4> offsets; // cap_above, cap_below, side_above, side_below
};

enum class ColumnCheck : std::uint8_t { No, Yes };

struct CircleStores {
    std::uint32_t* bottom;
    i64 stride;
    std::uint32_t value;
    i64 centre_x;
    i64 x_first;
    std::uint64_t columns_wide; // clip.x1 - clip.x0
};

// The walk from its state up to x = end (or the diagonal), storing pixels cx - d and cx + d of
// the rows in `rows` (a duplicate store where d is 0: opaque, the same picture).
template <unsigned rows, ColumnCheck columns>
void walk_circle_rows(CircleWalk& walk, i64 end, const CircleStores& to) {
    i64 x = walk.x;
    i64 y = walk.y;
    i64 p = walk.p;
    i64 ca = walk.offsets[0];
    i64 cb = walk.offsets[1];
    i64 sa = walk.offsets[2];
    i64 sb = walk.offsets[3];
    std::uint32_t* const bottom = to.bottom;
    const i64 stride = to.stride;
    const std::uint32_t value = to.value;
    const auto pair = [&](i64 offset, i64 d) __attribute__((always_inline)) {
        if (columns == ColumnCheck::No ||
            static_cast<std::uint64_t>(to.centre_x - d - to.x_first) <= to.columns_wide) {
            bottom[offset - d] = value;
        }
        if (columns == ColumnCheck::No ||
            static_cast<std::uint64_t>(to.centre_x + d - to.x_first) <= to.columns_wide) {
            bottom[offset + d] = value;
        }
    };
    while (x < end && x <= y) {
        if constexpr ((rows & cap_above) != 0) {
            pair(ca, x);
        }
        if constexpr ((rows & cap_below) != 0) {
            pair(cb, x);
        }
        if constexpr ((rows & side_above) != 0) {
            pair(sa, y);
        }
        if constexpr ((rows & side_below) != 0) {
            pair(sb, y);
        }
        ++x;
        const i64 down = midpoint_step(x, y, p);
        ca += stride & down;
        cb -= stride & down;
        sa -= stride;
        sb += stride;
    }
    walk = {x, y, p, {ca, cb, sa, sb}};
}

template <ColumnCheck columns, std::size_t... rows>
constexpr auto circle_rows_walkers(std::index_sequence<rows...>) {
    return std::array{&walk_circle_rows<static_cast<unsigned>(rows), columns>...};
}

// A small circle outline crossing the clip box's edge (a band of the frame, mostly, which only
// cuts rows) in an opaque color, straight to memory, without a test a pixel. Each row family
// meets the clip rows [cy + lo, cy + hi] over one interval of the walk's x (Y does not increase
// with x): the side rows cy ± x over lo <= ±x <= hi, the cap rows cy ± y over the x with
// lo <= ±Y(x) <= hi, found with first_x_at_or_below. The walk runs from the first of these x to
// the last (its state there computed directly: y = Y(x), p = (x + 1)² + y² - y - r²), in pieces
// between their ends, each storing the families visible all along it (a gap where none is, is
// jumped over the same way). Columns are tested only when the circle leaves the clip columns.
// The seed's decision is taken without a branch (its sign has no pattern a predictor learns).
// W4o through df::render (bands of 96 rows: ~2 such calls a circle): 4,143 -> 3,018
// instructions a circle in the rasterizer (the plain walk tested each of its four rows a step),
// 50 -> 18 simulated mispredicted branches.
template <ColumnCheck columns>
void opaque_circle_outline_clipped(Canvas& canvas, int cx, int cy, int r, std::uint32_t value) {
    assert(r > 0);
    const DeviceBox& clip = canvas.clip();
    const i64 radius = r;
    const i64 lo = std::max(i64{clip.y0} - cy, -radius);
    const i64 hi = std::min(i64{clip.y1} - cy, radius);
    if (lo > hi) {
        return;
    }
    constexpr i64 none = std::numeric_limits<i64>::max();
    // [begin, end) in x of each family, in CircleFamily order.
    const std::array<std::pair<i64, i64>, 4> spans{{
        {first_x_at_or_below(radius, hi), first_x_at_or_below(radius, lo - 1)},
        {first_x_at_or_below(radius, -lo), first_x_at_or_below(radius, -hi - 1)},
        {hi < 0 ? none : std::max<i64>(lo, 0), hi + 1},
        {lo > 0 ? none : std::max<i64>(-hi, 0), -lo + 1},
    }};
    const i64 stride = canvas.height() >= 2 ? canvas.row(0) - canvas.row(1) : 0;
    const i64 centre_x = cx;
    const CircleStores to{canvas.row(0), stride,
                          value,         centre_x,
                          clip.x0,       static_cast<std::uint64_t>(i64{clip.x1} - clip.x0)};
    static constexpr auto walkers = circle_rows_walkers<columns>(std::make_index_sequence<16>{});
    CircleWalk walk{0, radius, 1 - radius, {}};
    const auto place = [&](i64 x, i64 y) {
        walk.offsets[0] = centre_x - (cy + y) * stride;
        walk.offsets[1] = centre_x - (cy - y) * stride;
        walk.offsets[2] = centre_x - (cy + x) * stride;
        walk.offsets[3] = centre_x - (cy - x) * stride;
    };
    place(0, radius);
    while (walk.x <= walk.y) {
        // The families visible from walk.x on, and the next x where that changes.
        unsigned rows = 0;
        i64 next = none;
        for (unsigned family = 0; family < 4; ++family) {
            const auto [begin, end] = spans[family];
            if (begin >= end) {
                continue; // never visible
            }
            if (begin <= walk.x && walk.x < end) {
                rows |= 1u << family;
                next = std::min(next, end);
            } else if (begin > walk.x) {
                next = std::min(next, begin);
            }
        }
        if (rows != 0) {
            walkers[rows](walk, next, to);
            continue;
        }
        if (next == none) {
            return;
        }
        // Nothing visible before x = next: the walk's state there, computed directly.
        const i64 x = next;
        const i64 d = radius * radius - x * x;
        if (d < 0) {
            return;
        }
        i64 y = floor_sqrt(d);
        if (d > y * y + y) {
            ++y;
        }
        walk.x = x;
        walk.y = y;
        walk.p = (x + 1) * (x + 1) + y * y - y - radius * radius;
        place(x, y);
    }
}

// A small ellipse outline wholly inside the clip box in an opaque color (4-way symmetry, each
// pixel once). Captures by value: captured references would be reloaded after every store.
void opaque_ellipse_outline_inside(Canvas& canvas, int cx, int cy, int rx, int ry,
                                   std::uint32_t value) {
    std::uint32_t* const centre = canvas.row(cy) + cx;
    const std::ptrdiff_t stride = ry > 0 ? canvas.row(cy) - canvas.row(cy + 1) : 0;
    walk_ellipse_quadrant(rx, ry, [centre, stride, value](int x, int y) {
        const std::ptrdiff_t ys = y * stride;
        centre[-ys + x] = value;
        if (x != 0) {
            centre[-ys - x] = value;
        }
        if (y != 0) {
            centre[ys + x] = value;
            if (x != 0) {
                centre[ys - x] = value;
            }
        }
    });
}

// A small conic (walkable) meeting the clip box, filled: its rows straight to the canvas spans
// (whose loop the compiler vectorises), in int, from the top row down, i.e. in memory order
// (about 10 % faster than the walk's order on W4f). Only the rows inside the clip box are
// visited, so a band of the frame that a disc crosses costs the walk and its own rows.
template <class Conic>
void fill_inside(Canvas& canvas, int cx, int cy, const Conic& conic, const Paint& fill,
                 std::optional<Color> outline) {
    std::array<std::int32_t, walk_radius_limit + 1> lefts;
    std::array<std::int32_t, walk_radius_limit + 1> rights;
    auto collect = [&lefts, &rights](const QuadrantRun& run) {
        lefts[static_cast<std::size_t>(run.y)] = static_cast<std::int32_t>(run.left);
        rights[static_cast<std::size_t>(run.y)] = static_cast<std::int32_t>(run.right);
    };
    conic.walk_runs(collect);
    const int top = static_cast<int>(conic.top());
    const DeviceBox& clip = canvas.clip();
    const int first = static_cast<int>(std::min<i64>(top, i64{clip.y1} - cy));
    const int last = static_cast<int>(std::max<i64>(-top, i64{clip.y0} - cy));
    if (!outline && !fill.patterned) {
        const Color color = fill.color;
        for (int dy = first; dy >= last; --dy) {
            const int right = rights[static_cast<std::size_t>(dy < 0 ? -dy : dy)];
            canvas.span(cy + dy, cx - right, cx + right, color);
        }
        return;
    }
    for (int dy = first; dy >= last; --dy) {
        const std::size_t row = static_cast<std::size_t>(dy < 0 ? -dy : dy);
        const int left = lefts[row];
        const int right = rights[row];
        const int y = cy + dy;
        if (!outline) {
            canvas.span(y, cx - right, cx + right, fill);
        } else if (left == 0) {
            canvas.span(y, cx - right, cx + right, *outline);
        } else {
            canvas.span(y, cx - right, cx - left, *outline);
            canvas.span(y, cx - left + 1, cx + left - 1, fill);
            canvas.span(y, cx + left, cx + right, *outline);
        }
    }
}

template <class Conic>
void outline_rows(Canvas& canvas, i64 cx, i64 cy, const Conic& conic, Color color) {
    for_each_run(conic, canvas.clip(), cy, [&](const QuadrantRun& run) {
        for_both_rows(run.y, [&](i64 dy) {
            for_each_outline_piece(
                run, [&](i64 a, i64 b) { span64(canvas, cy + dy, cx + a, cx + b, color); });
        });
    });
}

template <class Conic>
void fill_rows(Canvas& canvas, i64 cx, i64 cy, const Conic& conic, const Paint& fill,
               std::optional<Color> outline) {
    if (!outline) {
        for_each_run(conic, canvas.clip(), cy, [&](const QuadrantRun& run) {
            for_both_rows(run.y, [&](i64 dy) {
                span64(canvas, cy + dy, cx - run.right, cx + run.right, fill);
            });
        });
        return;
    }
    const Color color = *outline;
    for_each_run(conic, canvas.clip(), cy, [&](const QuadrantRun& run) {
        for_both_rows(run.y, [&](i64 dy) {
            for_each_outline_piece(
                run, [&](i64 a, i64 b) { span64(canvas, cy + dy, cx + a, cx + b, color); });
            if (run.left > 0) {
                span64(canvas, cy + dy, cx - run.left + 1, cx + run.left - 1, fill);
            }
        });
    });
}

// The ring fill(outer) minus fill(inner) row by row (rows computed directly).
template <class Rows, class Piece>
void ring_rows(const DeviceBox& clip, i64 cy, i64 outer_top, const Rows& outer,
               std::optional<std::pair<i64, Rows>> inner, Piece&& piece) {
    for_each_visible_quadrant_row(outer_top, clip, cy, [&](i64 y) {
        const i64 right = outer.run(y).right;
        if (inner && y <= inner->first) {
            const i64 hole = inner->second.run(y).right;
            if (hole < right) {
                piece(y, -right, -hole - 1);
                piece(y, hole + 1, right);
            }
        } else {
            piece(y, -right, right);
        }
    });
}

// The outer and inner radius of a thick outline of nominal radius r.
std::pair<i64, i64> ring_radii(i64 radius, int width) {
    const i64 w = std::clamp(width, 1, max_conic_radius);
    const i64 outer = std::min<i64>(radius + w / 2, max_conic_radius);
    return {outer, outer - w};
}

// ---------------------------------------------------------------------------------------------
// Angles along a row

// first x in [a, b] with pred(x) for pred false … true; b + 1 if none.
template <class Pred>
i64 first_true(i64 a, i64 b, Pred&& pred) {
    i64 lo = a;
    i64 hi = b + 1;
    while (lo < hi) {
        const i64 mid = lo + (hi - lo) / 2;
        if (pred(mid)) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    return lo;
}

// first_true, searching outwards from a guess in [a, b] (galloping, then bisection).
template <class Pred>
i64 first_true_near(i64 a, i64 b, i64 guess, Pred&& pred) {
    i64 step = 1;
    if (pred(guess)) {
        i64 known_true = guess;
        for (;;) {
            const i64 probe = known_true - step;
            if (probe < a) {
                return first_true(a, known_true - 1, pred);
            }
            if (!pred(probe)) {
                return first_true(probe + 1, known_true - 1, pred);
            }
            known_true = probe;
            step *= 2;
        }
    }
    i64 known_false = guess;
    for (;;) {
        const i64 probe = known_false + step;
        if (probe > b) {
            return first_true(known_false + 1, b, pred);
        }
        if (pred(probe)) {
            return first_true(known_false + 1, probe - 1, pred);
        }
        known_false = probe;
        step *= 2;
    }
}

// Whether every angle in [lo, hi] lies in the range, and whether none does (sufficient tests).
bool all_in_range(const ArcRange& range, double lo, double hi) {
    return range.full || (lo >= range.start && hi <= range.end) || hi <= range.end - 360.0;
}
bool none_in_range(const ArcRange& range, double lo, double hi) {
    return !range.full && (hi < range.start || lo > range.end) && lo > range.end - 360.0;
}

// for_each_in_range on a piece within one half of the row (x < 0 or x >= 0, centre excluded).
template <class Conic, class Emit>
void for_each_in_range_of_half(i64 dy, i64 a, i64 b, const AngleRange& angles, const Conic& conic,
                               Emit& emit) {
    const ArcRange& range = angles.range;
    // The angles the half can have: most pieces lie wholly inside or outside the range. Right of
    // the centre below the row y = 0 an angle a rounding below 360 may come out as 0.
    bool all = false;
    bool none = false;
    double lowest = 0.0; // bounds of the half's angles
    double highest = 360.0;
    if (dy == 0) {
        all = range.contains(a > 0 ? 0.0 : 180.0);
        none = !all;
    } else if (dy > 0) {
        lowest = a >= 0 ? 0.0 : 90.0;
        highest = lowest + 90.0;
        all = all_in_range(range, lowest, highest);
        none = none_in_range(range, lowest, highest);
    } else if (a < 0) {
        lowest = 180.0;
        highest = 270.0;
        all = all_in_range(range, lowest, highest);
        none = none_in_range(range, lowest, highest);
    } else {
        all = all_in_range(range, 270.0, 360.0) && range.contains(0.0);
        none = none_in_range(range, 270.0, 360.0) && !range.contains(0.0);
    }
    if (all) {
        emit(a, b);
        return;
    }
    if (none) {
        return;
    }
    auto angle = [&](i64 x, i64 y) {
        return conic.angle(x, y);
    };
    if (b - a < 4) {
        i64 run_start = a;
        bool inside = false;
        for (i64 x = a; x <= b; ++x) {
            const bool in = range.contains(angle(x, dy));
            if (in && !inside) {
                run_start = x;
            } else if (!in && inside) {
                emit(run_start, x - 1);
            }
            inside = in;
        }
        if (inside) {
            emit(run_start, b);
        }
        return;
    }
    const bool decreasing = dy >= 0;
    // Where the boundary ray crosses the row: a guess for the search, which stays exact.
    auto near = [&](double cot) {
        const double x = conic.crossing_x(dy, cot);
        return x >= static_cast<double>(a) && x <= static_cast<double>(b) ? static_cast<i64>(x)
               : x > 0.0                                                  ? b
                                                                          : a;
    };
    // The pixels with lo <= angle <= hi; a bound the half's angles meet anyway is not searched.
    auto interval = [&](double lo, double lo_cot, double hi, double hi_cot) {
        if (hi < lowest || lo > highest) {
            return;
        }
        auto at_least_lo = [&](i64 x) {
            return angle(x, dy) >= lo;
        };
        auto at_most_hi = [&](i64 x) {
            return angle(x, dy) <= hi;
        };
        i64 first = a;
        i64 last = b;
        if (decreasing) {
            if (hi < highest) {
                first = first_true_near(a, b, near(hi_cot), at_most_hi);
            }
            if (lo > lowest) {
                last =
                    first_true_near(a, b, near(lo_cot), [&](i64 x) { return !at_least_lo(x); }) - 1;
            }
        } else {
            if (lo > lowest) {
                first = first_true_near(a, b, near(lo_cot), at_least_lo);
            }
            if (hi < highest) {
                last =
                    first_true_near(a, b, near(hi_cot), [&](i64 x) { return !at_most_hi(x); }) - 1;
            }
        }
        if (first <= last) {
            emit(first, last);
        }
    };
    interval(range.start, angles.cot_start, range.end, angles.cot_end);
    interval(-1.0, 0.0, range.end - 360.0, angles.cot_end);
}

// Calls emit(a', b') for the sub-intervals of [a, b] (offsets in row dy) whose pixel-centre
// angle lies in the range; the centre pixel belongs to every non-empty range. Along a row the
// angle is monotonic (non-increasing for dy >= 0, non-decreasing below), so each of the range's
// two plain intervals [start, end] and [-inf, end - 360] meets the row in one interval, found by
// a search from where the boundary ray crosses the row.
template <class Conic, class Emit>
void for_each_in_range(i64 dy, i64 a, i64 b, const AngleRange& angles, const Conic& conic,
                       Emit&& emit) {
    if (a > b) {
        return;
    }
    if (angles.range.full) {
        emit(a, b);
        return;
    }
    if (dy == 0 && a <= 0 && b >= 0) {
        for_each_in_range_of_half(dy, a, -1, angles, conic, emit);
        emit(0, 0);
        for_each_in_range_of_half(dy, 1, b, angles, conic, emit);
        return;
    }
    if (a < 0 && b >= 0) {
        for_each_in_range_of_half(dy, a, -1, angles, conic, emit);
        for_each_in_range_of_half(dy, 0, b, angles, conic, emit);
        return;
    }
    for_each_in_range_of_half(dy, a, b, angles, conic, emit);
}

// ---------------------------------------------------------------------------------------------
// Arc end points

// One quadrant of the outline as a path sorted by angle: quadrant q holds the first quadrant's
// pixel (x, y) reflected to (sx x, sy y); q 0 and 2 go through rows upwards and each row from
// right to left, q 1 and 3 the other way round. In q 3 the pixel at angle 0 counts as 360.
template <class Rows, class Angle>
struct QuadrantPath {
    const Rows& rows;
    const Angle& angle;
    i64 top;
    int q;

    i64 row_y(i64 k) const { return q % 2 == 0 ? k : top - k; }
    i64 pixel_x(const QuadrantRun& run, i64 j) const {
        return q % 2 == 0 ? run.right - j : run.left + j;
    }
    std::pair<i64, i64> actual(i64 x, i64 y) const {
        return {q == 1 || q == 2 ? -x : x, q >= 2 ? -y : y};
    }
    double theta(i64 x, i64 y) const {
        const auto [ax, ay] = actual(x, y);
        const double t = angle(ax, ay);
        return q == 3 && t == 0.0 ? 360.0 : t;
    }
    // The first pixel along the path with angle >= t (the path's last pixel if none).
    std::pair<i64, i64> first_at_or_after(double t) const {
        i64 k = first_true(0, top, [&](i64 i) {
            const QuadrantRun run = rows.run(row_y(i));
            return theta(pixel_x(run, run.right - run.left), run.y) >= t;
        });
        k = std::min(k, top);
        const QuadrantRun run = rows.run(row_y(k));
        const i64 length = run.right - run.left + 1;
        i64 j =
            first_true(0, length - 1, [&](i64 i) { return theta(pixel_x(run, i), run.y) >= t; });
        j = std::min(j, length - 1);
        return actual(pixel_x(run, j), run.y);
    }
    // The last pixel along the path with angle <= t (the path's first pixel if none).
    std::pair<i64, i64> last_at_or_before(double t) const {
        i64 k = first_true(0, top,
                           [&](i64 i) {
                               const QuadrantRun run = rows.run(row_y(i));
                               return !(theta(pixel_x(run, 0), run.y) <= t);
                           }) -
                1;
        k = std::max<i64>(k, 0);
        const QuadrantRun run = rows.run(row_y(k));
        const i64 length = run.right - run.left + 1;
        i64 j = first_true(0, length - 1,
                           [&](i64 i) { return !(theta(pixel_x(run, i), run.y) <= t); }) -
                1;
        j = std::max<i64>(j, 0);
        return actual(pixel_x(run, j), run.y);
    }
};

int quadrant_of(double t) {
    return t < 90.0 ? 0 : t < 180.0 ? 1 : t < 270.0 ? 2 : 3;
}

struct EndPoints {
    std::pair<i64, i64> start;
    std::pair<i64, i64> end;
};

// The end pixels (offsets) of an arc of a conic.
template <class Conic>
EndPoints arc_end_points(const Conic& conic, const ArcRange& range) {
    const double end = range.end >= 360.0 ? range.end - 360.0 : range.end;
    if (conic.degenerate()) {
        // A line or a point: BGI's parametric point, rounded, lies on it.
        auto point = [&](double degrees) {
            const double t = degrees * (std::numbers::pi / 180.0);
            return std::pair<i64, i64>{
                static_cast<i64>(std::round(static_cast<double>(conic.radius_x()) * std::cos(t))),
                static_cast<i64>(std::round(static_cast<double>(conic.radius_y()) * std::sin(t)))};
        };
        return {point(range.start), point(end)};
    }
    const auto rows = conic.rows();
    auto angle = [&](i64 x, i64 y) {
        return conic.angle(x, y);
    };
    using Path = QuadrantPath<decltype(rows), decltype(angle)>;
    const Path start_path{rows, angle, conic.top(), quadrant_of(range.start)};
    const Path end_path{rows, angle, conic.top(), quadrant_of(end)};
    return {start_path.first_at_or_after(range.start), end_path.last_at_or_before(end)};
}

ArcCoords to_arc_coords(int cx, int cy, const EndPoints& points) {
    return {cx,
            cy,
            saturate(cx + points.start.first),
            saturate(cy + points.start.second),
            saturate(cx + points.end.first),
            saturate(cy + points.end.second)};
}

// ---------------------------------------------------------------------------------------------
// Arcs, thick outlines, wedges

template <class Conic>
void arc_rows(Canvas& canvas, i64 cx, i64 cy, const Conic& conic, const ArcRange& range,
              Color color) {
    const DeviceBox& clip = canvas.clip();
    const AngleRange angles(range);
    for_each_run(conic, clip, cy, [&](const QuadrantRun& run) {
        for_both_rows(run.y, [&](i64 dy) {
            if (cy + dy < clip.y0 || cy + dy > clip.y1) {
                return;
            }
            for_each_outline_piece(run, [&](i64 a, i64 b) {
                for_each_in_range(dy, std::max(a, clip.x0 - cx), std::min(b, clip.x1 - cx), angles,
                                  conic, [&](i64 first, i64 last) {
                                      span64(canvas, cy + dy, cx + first, cx + last, color);
                                  });
            });
        });
    });
}

// Pieces of the ring of a thick outline, through piece(dy, a, b) for each device row offset.
template <class Conic, class Piece>
void thick_ring(const DeviceBox& clip, i64 cy, const Conic& outer, std::optional<Conic> inner,
                Piece&& piece) {
    const auto outer_rows = outer.rows();
    using Rows = decltype(outer.rows());
    std::optional<std::pair<i64, Rows>> hole;
    if (inner) {
        hole.emplace(inner->top(), inner->rows());
    }
    ring_rows(clip, cy, outer.top(), outer_rows, hole,
              [&](i64 y, i64 a, i64 b) { for_both_rows(y, [&](i64 dy) { piece(dy, a, b); }); });
}

// Small fixed list of intervals of one row.
struct Intervals {
    std::array<std::pair<i64, i64>, 16> items{};
    int count = 0;

    void add(i64 a, i64 b) {
        if (a <= b) {
            assert(count < static_cast<int>(items.size()));
            items[static_cast<std::size_t>(count++)] = {a, b};
        }
    }
    // Sorts and merges overlapping or touching intervals.
    void normalise() {
        std::sort(items.begin(), items.begin() + count);
        int out = 0;
        for (int i = 0; i < count; ++i) {
            const auto item = items[static_cast<std::size_t>(i)];
            if (out > 0 && item.first <= items[static_cast<std::size_t>(out - 1)].second + 1) {
                auto& last = items[static_cast<std::size_t>(out - 1)];
                last.second = std::max(last.second, item.second);
            } else {
                items[static_cast<std::size_t>(out++)] = item;
            }
        }
        count = out;
    }
    template <class Fn>
    void for_each(Fn&& fn) const {
        for (int i = 0; i < count; ++i) {
            fn(items[static_cast<std::size_t>(i)].first, items[static_cast<std::size_t>(i)].second);
        }
    }
};

template <class Conic>
ArcCoords wedge(Canvas& canvas, int cx, int cy, const Conic& conic, const ArcRange& range,
                const Paint& fill, std::optional<Color> outline) {
    const EndPoints ends = arc_end_points(conic, range);
    const ArcCoords coords = to_arc_coords(cx, cy, ends);
    const DeviceBox& clip = canvas.clip();
    if (range.empty() || misses(clip, cx, cy, conic)) {
        return coords;
    }
    const AngleRange angles(range);
    const RadiusLine first_line{ends.start.first, ends.start.second};
    const RadiusLine last_line{ends.end.first, ends.end.second};
    const i64 visible_left = i64{clip.x0} - cx;
    const i64 visible_right = i64{clip.x1} - cx;
    for_each_run(conic, clip, cy, [&](const QuadrantRun& run) {
        for_both_rows(run.y, [&](i64 dy) {
            const i64 y = cy + dy;
            if (y < clip.y0 || y > clip.y1) {
                return;
            }
            Intervals filled;
            for_each_in_range(dy, std::max(-run.right, visible_left),
                              std::min(run.right, visible_right), angles, conic,
                              [&](i64 a, i64 b) { filled.add(a, b); });
            if (!outline) {
                filled.for_each([&](i64 a, i64 b) { span64(canvas, y, cx + a, cx + b, fill); });
                return;
            }
            Intervals edge;
            for_each_outline_piece(run, [&](i64 a, i64 b) {
                for_each_in_range(dy, std::max(a, visible_left), std::min(b, visible_right), angles,
                                  conic, [&](i64 first, i64 last) { edge.add(first, last); });
            });
            for (const RadiusLine& line : {first_line, last_line}) {
                const QuadrantRun piece = line.row(dy);
                edge.add(std::max(piece.left, visible_left), std::min(piece.right, visible_right));
            }
            edge.normalise();
            edge.for_each([&](i64 a, i64 b) { span64(canvas, y, cx + a, cx + b, *outline); });
            filled.normalise();
            filled.for_each([&](i64 a, i64 b) {
                // a … b minus the edge intervals.
                i64 from = a;
                edge.for_each([&](i64 e0, i64 e1) {
                    if (e1 < from || e0 > b) {
                        return;
                    }
                    if (e0 > from) {
                        span64(canvas, y, cx + from, cx + e0 - 1, fill);
                    }
                    from = std::max(from, e1 + 1);
                });
                if (from <= b) {
                    span64(canvas, y, cx + from, cx + b, fill);
                }
            });
        });
    });
    return coords;
}

template <class Conic>
ArcCoords arc(Canvas& canvas, int cx, int cy, const Conic& conic, const ArcRange& range,
              Color color, int width, const Conic& outer, std::optional<Conic> inner) {
    const ArcCoords coords = to_arc_coords(cx, cy, arc_end_points(conic, range));
    const DeviceBox& clip = canvas.clip();
    if (range.empty() || misses(clip, cx, cy, outer)) {
        return coords;
    }
    if (width <= 1) {
        arc_rows(canvas, cx, cy, conic, range, color);
        return coords;
    }
    const AngleRange angles(range);
    thick_ring(clip, cy, outer, inner, [&](i64 dy, i64 a, i64 b) {
        if (cy + dy < clip.y0 || cy + dy > clip.y1) {
            return;
        }
        for_each_in_range(
            dy, std::max<i64>(a, i64{clip.x0} - cx), std::min<i64>(b, i64{clip.x1} - cx), angles,
            conic,
            [&](i64 first, i64 last) { span64(canvas, cy + dy, cx + first, cx + last, color); });
    });
    return coords;
}

template <class Conic>
void thick_outline(Canvas& canvas, i64 cx, i64 cy, const Conic& outer, std::optional<Conic> inner,
                   Color color) {
    const DeviceBox& clip = canvas.clip();
    if (misses(clip, cx, cy, outer)) {
        return;
    }
    thick_ring(clip, cy, outer, inner,
               [&](i64 dy, i64 a, i64 b) { span64(canvas, cy + dy, cx + a, cx + b, color); });
}

std::optional<CircleConic> circle_hole(i64 inner) {
    return inner >= 0 ? std::optional<CircleConic>(CircleConic{inner}) : std::nullopt;
}

std::optional<EllipseConic> ellipse_hole(i64 rx, i64 ry) {
    // A degenerate hole would cut a slit through the ring.
    return rx >= 1 && ry >= 1 ? std::optional<EllipseConic>(EllipseConic{rx, ry}) : std::nullopt;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Entry points

ArcCoords circle_arc_coords(int cx, int cy, int radius, const ArcRange& range) {
    if (radius < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    return to_arc_coords(cx, cy, arc_end_points(CircleConic{clamp_radius(radius)}, range));
}

ArcCoords ellipse_arc_coords(int cx, int cy, int rx, int ry, const ArcRange& range) {
    if (rx < 0 || ry < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    return to_arc_coords(cx, cy,
                         arc_end_points(EllipseConic{clamp_radius(rx), clamp_radius(ry)}, range));
}

void stroke_circle(Canvas& canvas, int cx, int cy, int radius, Color color, int width) {
    if (radius < 0) {
        return;
    }
    const i64 r = clamp_radius(radius);
    if (width > 1) {
        const auto [outer, inner] = ring_radii(r, width);
        thick_outline(canvas, cx, cy, CircleConic{outer}, circle_hole(inner), color);
        return;
    }
    const DeviceBox& clip = canvas.clip();
    if (box_misses(clip, i64{cx} - r, i64{cy} - r, i64{cx} + r, i64{cy} + r)) {
        return;
    }
    if (r > walk_radius_limit) {
        outline_rows(canvas, cx, cy, CircleConic{r}, color);
    } else if (box_inside(clip, i64{cx} - r, i64{cy} - r, i64{cx} + r, i64{cy} + r)) {
        if (color.opaque()) {
            opaque_circle_outline_inside(canvas, cx, cy, static_cast<int>(r), color.argb);
        } else {
            for_each_circle_pixel(cx, cy, static_cast<int>(r),
                                  [&](int x, int y) { canvas.plot_unchecked(x, y, color); });
        }
    } else if (color.opaque()) {
        // Crossing the clip box's edge (a band of the frame, mostly, which only cuts rows).
        if (i64{cx} - r >= clip.x0 && i64{cx} + r <= clip.x1) {
            opaque_circle_outline_clipped<ColumnCheck::No>(canvas, cx, cy, static_cast<int>(r),
                                                           color.argb);
        } else {
            opaque_circle_outline_clipped<ColumnCheck::Yes>(canvas, cx, cy, static_cast<int>(r),
                                                            color.argb);
        }
    } else {
        for_each_circle_pixel(cx, cy, static_cast<int>(r),
                              [&](int x, int y) { canvas.plot(x, y, color); });
    }
}

void fill_circle(Canvas& canvas, int cx, int cy, int radius, const Paint& fill,
                 std::optional<Color> outline) {
    if (radius < 0) {
        return;
    }
    const i64 r = clamp_radius(radius);
    const DeviceBox& clip = canvas.clip();
    if (box_misses(clip, i64{cx} - r, i64{cy} - r, i64{cx} + r, i64{cy} + r)) {
        return;
    }
    const CircleConic conic{r};
    if (conic.walkable()) {
        fill_inside(canvas, cx, cy, conic, fill, outline);
        return;
    }
    fill_rows(canvas, cx, cy, conic, fill, outline);
}

void stroke_ellipse(Canvas& canvas, int cx, int cy, int rx, int ry, Color color, int width) {
    if (rx < 0 || ry < 0) {
        return;
    }
    const i64 a = clamp_radius(rx);
    const i64 b = clamp_radius(ry);
    if (width > 1) {
        const auto [outer_x, inner_x] = ring_radii(a, width);
        const auto [outer_y, inner_y] = ring_radii(b, width);
        thick_outline(canvas, cx, cy, EllipseConic{outer_x, outer_y},
                      ellipse_hole(inner_x, inner_y), color);
        return;
    }
    const DeviceBox& clip = canvas.clip();
    if (box_misses(clip, i64{cx} - a, i64{cy} - b, i64{cx} + a, i64{cy} + b)) {
        return;
    }
    const EllipseConic conic{a, b};
    if (!conic.walkable()) {
        outline_rows(canvas, cx, cy, conic, color);
    } else if (box_inside(clip, i64{cx} - a, i64{cy} - b, i64{cx} + a, i64{cy} + b)) {
        if (color.opaque()) {
            opaque_ellipse_outline_inside(canvas, cx, cy, static_cast<int>(a), static_cast<int>(b),
                                          color.argb);
        } else {
            for_each_ellipse_pixel(cx, cy, static_cast<int>(a), static_cast<int>(b),
                                   [&](int x, int y) { canvas.plot_unchecked(x, y, color); });
        }
    } else {
        for_each_ellipse_pixel(cx, cy, static_cast<int>(a), static_cast<int>(b),
                               [&](int x, int y) { canvas.plot(x, y, color); });
    }
}

void fill_ellipse(Canvas& canvas, int cx, int cy, int rx, int ry, const Paint& fill,
                  std::optional<Color> outline) {
    if (rx < 0 || ry < 0) {
        return;
    }
    const i64 a = clamp_radius(rx);
    const i64 b = clamp_radius(ry);
    const DeviceBox& clip = canvas.clip();
    if (box_misses(clip, i64{cx} - a, i64{cy} - b, i64{cx} + a, i64{cy} + b)) {
        return;
    }
    const EllipseConic conic{a, b};
    if (conic.walkable()) {
        fill_inside(canvas, cx, cy, conic, fill, outline);
        return;
    }
    fill_rows(canvas, cx, cy, conic, fill, outline);
}

ArcCoords stroke_arc(Canvas& canvas, int cx, int cy, int radius, double start_degrees,
                     double end_degrees, Color color, int width) {
    if (radius < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    const i64 r = clamp_radius(radius);
    const auto [outer, inner] = ring_radii(r, width);
    return arc(canvas, cx, cy, CircleConic{r}, ArcRange::from_degrees(start_degrees, end_degrees),
               color, width, CircleConic{outer}, circle_hole(inner));
}

ArcCoords stroke_elliptical_arc(Canvas& canvas, int cx, int cy, int rx, int ry,
                                double start_degrees, double end_degrees, Color color, int width) {
    if (rx < 0 || ry < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    const i64 a = clamp_radius(rx);
    const i64 b = clamp_radius(ry);
    const auto [outer_x, inner_x] = ring_radii(a, width);
    const auto [outer_y, inner_y] = ring_radii(b, width);
    return arc(canvas, cx, cy, EllipseConic{a, b},
               ArcRange::from_degrees(start_degrees, end_degrees), color, width,
               EllipseConic{outer_x, outer_y}, ellipse_hole(inner_x, inner_y));
}

ArcCoords fill_pie_slice(Canvas& canvas, int cx, int cy, int radius, double start_degrees,
                         double end_degrees, const Paint& fill, std::optional<Color> outline) {
    if (radius < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    return wedge(canvas, cx, cy, CircleConic{clamp_radius(radius)},
                 ArcRange::from_degrees(start_degrees, end_degrees), fill, outline);
}

ArcCoords fill_sector(Canvas& canvas, int cx, int cy, int rx, int ry, double start_degrees,
                      double end_degrees, const Paint& fill, std::optional<Color> outline) {
    if (rx < 0 || ry < 0) {
        return {cx, cy, cx, cy, cx, cy};
    }
    return wedge(canvas, cx, cy, EllipseConic{clamp_radius(rx), clamp_radius(ry)},
                 ArcRange::from_degrees(start_degrees, end_degrees), fill, outline);
}

} // namespace df::raster
