// Scan-line polygon fill: the edge table, the active edge list and the runs of each row.
// Algorithm: seeds 000/001's scan-line fill, with the seeds' incremental edge step (x += 1/m
// per row) kept in 64-bit fixed point and checked against the division it replaces.
// Invariants: edges_ is sorted by first_row; an edge is active on the rows whose centre yc has
// y_low < yc <= y_high (so a vertex is counted once where the contour goes on through it and
// twice or not at all where it turns back, as the seed's two cases ask); every active edge's
// pixel is the one its division gives; active_ is sorted by pixel before runs are made.
#include "raster/scanline_fill.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace df::raster {

namespace {

// ceil(t) clamped to [lo, hi]; the conversion to int happens only inside that range.
[[gnu::always_inline]] inline int ceil_clamped(double t, int lo, int hi) {
    if (!(t > lo)) {
        return lo; // also NaN
    }
    if (t > hi - 1) {
        return hi;
    }
    const int i = static_cast<int>(t); // truncation toward zero
    return i < t ? i + 1 : i;
}

// The smallest integer greater than t, clamped to [lo, hi].
[[gnu::always_inline]] inline int first_greater_clamped(double t, int lo, int hi) {
    if (!(t >= lo)) {
        return lo; // also NaN
    }
    if (t >= hi - 1) {
        return hi;
    }
    int i = static_cast<int>(t);
    if (i > t) {
        --i;
    }
    return i + 1;
}

bool usable(Point p) {
    constexpr double limit = ScanlineScanner::max_coordinate;
    return std::abs(p.x) <= limit && std::abs(p.y) <= limit; // false for NaN
}

} // namespace

void ScanlineScanner::reset(std::span<const std::span<const Point>> contours, FillRule rule,
                            DeviceBox clip) {
    edges_.clear();
    active_.clear();
    run_count_ = 0;
    next_edge_ = 0;
    clip_ = clip;
    rule_ = rule;
    row_ = clip.y0;
    next_row_ = clip.y1 + 1;
    first_end_ = std::numeric_limits<int>::max();
    next_start_ = std::numeric_limits<int>::max();
    next_event_ = std::numeric_limits<int>::max();
    if (clip.empty()) {
        return;
    }
    for (const auto& contour : contours) {
        if (!std::all_of(contour.begin(), contour.end(), usable)) {
            return; // render not at all rather than wrongly
        }
    }
    for (const auto& contour : contours) {
        add_contour(contour);
    }
    assert(edges_.size() < std::numeric_limits<std::uint32_t>::max());
    if (edges_.empty()) {
        return;
    }
    // A row has at most one run per two edges: room for them all, so no push_back per run.
    runs_.resize(edges_.size() / 2 + 1);
    std::sort(edges_.begin(), edges_.end(),
              [](const Edge& a, const Edge& b) { return a.first_row < b.first_row; });
    next_row_ = edges_.front().first_row;
    next_start_ = next_row_;
    next_event_ = next_row_;
}

void ScanlineScanner::add_contour(std::span<const Point> contour) {
    const std::size_t n = contour.size();
    // Rows whose centre lies in (lowest, highest] are the only ones an edge can touch.
    const double lowest = clip_.y0 + 0.5;
    const double highest = clip_.y1 + 0.5;
    for (std::size_t i = 0; i < n; ++i) {
        const Point a = contour[i];
        const Point b = contour[i + 1 == n ? 0 : i + 1];
        if (a.y == b.y) {
            continue; // horizontal edges cross no row centre by the half-open rule
        }
        // The lower end first, whichever way the contour runs, so that an edge shared by two
        // polygons yields bit-identical crossings in both.
        const bool up = a.y < b.y;
        const Point low = up ? a : b;
        const Point high = up ? b : a;
        if (high.y < lowest || !(low.y < highest)) {
            continue;
        }
        // Row y is crossed when y_low < y + 0.5 <= y_high: the first is the smallest integer
        // above y_low - 0.5, the last the largest at or below y_high - 0.5 (the subtractions
        // are exact wherever the result is within 1/4 of an integer below 2^52).
        const int first = first_greater_clamped(low.y - 0.5, clip_.y0, clip_.y1 + 1);
        const int last =
            std::min(first_greater_clamped(high.y - 0.5, clip_.y0, clip_.y1 + 1) - 1, clip_.y1);
        if (first > last) {
            continue;
        }
        constexpr double limit = max_stepped_coordinate;
        const bool steppable = std::abs(low.x) <= limit && std::abs(high.x) <= limit;
        edges_.push_back({low.y, high.y, low.x, high.x - low.x, high.y - low.y, first, last,
                          up ? 1 : -1, steppable});
    }
}

// The crossing's pixel as it is defined: the row centre's x on the edge by one division
// (multiplying first makes it exact whenever it is representable and the product is, so
// ties are decided exactly), then the first pixel whose centre is at or right of it.
int ScanlineScanner::crossing_by_division(const Edge& e, int y) const {
    const double yc = y + 0.5;
    const double x = e.x_low + ((yc - e.y_low) * e.dx) / e.dy;
    return ceil_clamped(x - 0.5, clip_.x0, clip_.x1 + 1);
}

// An edge's first row: its pixel by the division, and the fixed-point state that steps it.
//
// Why a stepped pixel is the division's. Let X(yc) be the division's double and x*(yc) the
// exact value of the same formula on the stored doubles (linear in yc, slope dx / dy). Four
// roundings of relative error u = 2^-53 give |X - x*| <= E = u (4.02 |dx| + |x_low|) (for a
// stepped row dy >= 1, so an underflow costs at most 2^-1074). x_fixed starts at
// trunc(2^32 (X0 - 0.5)) and adds step = trunc(2^32 fl(dx / dy)) per row; after k rows it is
// within 2^32 (E + 1.01 u |dx|) + 1 + k of 2^32 (x* - 0.5), so within
// margin = 2^-21 (10 |dx| + 2 |x_low|) + 2 + k of 2^32 (X - 0.5) (X - 0.5 is exact for
// |X| < 2^52). When x_fixed is farther than that from every multiple of 2^32, both lie
// strictly between the same two multiples, and ceil(X - 0.5) = floor(x_fixed / 2^32) + 1.
// Otherwise the row divides (for a 100-row edge about one row in 2 x 10^7). Steppable edges keep
// |x| <= 2^29, so |x_fixed| < 2^62 and |step| <= 2^62.
ScanlineScanner::Active ScanlineScanner::first_crossing(std::uint32_t index, int y) const {
    const Edge& e = edges_[index];
    const double yc = y + 0.5;
    const double x = e.x_low + ((yc - e.y_low) * e.dx) / e.dy;
    // x_fixed = 0 is within the margin: every row divides.
    Active a{0, 0, 1, ceil_clamped(x - 0.5, clip_.x0, clip_.x1 + 1), e.last_row, index};
    const int rows_after = e.last_row - y;
    if (e.steppable && rows_after > 0) {
        constexpr double one = 4294967296.0; // 2^32
        const double margin =
            std::ceil(0x1p-21 * (10.0 * std::abs(e.dx) + 2.0 * std::abs(e.x_low))) + 2.0 +
            rows_after;
        if (margin < 0x1p30) {
            a.x_fixed = static_cast<std::int64_t>((x - 0.5) * one);
            a.step = static_cast<std::int64_t>((e.dx / e.dy) * one);
            a.margin = static_cast<std::uint32_t>(margin);
        }
    }
    return a;
}

// Steps the active edges to row y (on which none ends); false if their order no longer holds.
[[gnu::always_inline]] inline bool ScanlineScanner::step_active(Active* active, std::size_t count,
                                                                int y) const {
    const int lo = clip_.x0;
    const int hi = clip_.x1 + 1;
    bool sorted = true;
    int previous = std::numeric_limits<int>::min();
    for (std::size_t i = 0; i < count; ++i) {
        Active& a = active[i];
        a.x_fixed += a.step;
        const auto low = static_cast<std::uint32_t>(a.x_fixed);
        int pixel;
        if (static_cast<std::uint32_t>(low + a.margin) <= 2 * a.margin) [[unlikely]] {
            pixel = crossing_by_division(edges_[a.edge], y);
        } else {
            pixel = static_cast<int>(std::clamp<std::int64_t>((a.x_fixed >> 32) + 1, lo, hi));
        }
        a.pixel = pixel;
        sorted &= previous <= pixel;
        previous = pixel;
    }
    return sorted;
}

// Brings active_ from row y - 1 (or from nothing) to row y, on which edges end or start, sorted
// by pixel. False when no edge is active on row y; next_row_ is then the next row that may
// have one.
bool ScanlineScanner::change_active(int y) {
    if (first_end_ < y) {
        const auto ended = [y](const Active& a) {
            return a.last_row < y;
        };
        active_.erase(std::remove_if(active_.begin(), active_.end(), ended), active_.end());
        first_end_ = std::numeric_limits<int>::max();
        for (const Active& a : active_) {
            first_end_ = std::min(first_end_, a.last_row);
        }
    }
    const std::size_t old = active_.size();
    const bool sorted = step_active(active_.data(), old, y);
    while (next_start_ <= y) {
        const Active a = first_crossing(static_cast<std::uint32_t>(next_edge_), y);
        assert(a.last_row >= y);
        first_end_ = std::min(first_end_, a.last_row);
        active_.push_back(a);
        ++next_edge_;
        next_start_ = next_edge_ < edges_.size() ? edges_[next_edge_].first_row
                                                 : std::numeric_limits<int>::max();
    }
    next_event_ = first_end_ == std::numeric_limits<int>::max()
                      ? next_start_
                      : std::min(first_end_ + 1, next_start_);
    if (active_.empty()) {
        next_row_ = std::min(next_start_, clip_.y1 + 1);
        return false;
    }
    if (!sorted || old != active_.size()) {
        sort_active();
    }
    return true;
}

// Calls emit(y, x0, x1) for the runs of row y; whether there were any. A pixel x is in the run
// between crossings a and b when a <= x + 0.5 < b, that is when pixel(a) <= x < pixel(b).
template <class EmitRun>
[[gnu::always_inline]] inline bool ScanlineScanner::emit_runs(const Active* active, std::size_t n,
                                                              int y, EmitRun& emit) const {
    assert(n % 2 == 0); // every closed contour crosses a row an even number of times
    bool some = false;
    if (rule_ == FillRule::EvenOdd) {
        for (std::size_t i = 0; i + 1 < n; i += 2) {
            const int first = active[i].pixel;
            const int end = active[i + 1].pixel;
            if (first < end) {
                emit(y, first, end - 1);
                some = true;
            }
        }
        return some;
    }
    int winding = 0;
    int start = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const int before = winding;
        winding += edges_[active[i].edge].winding;
        if (before == 0) {
            start = active[i].pixel;
        } else if (winding == 0 && start < active[i].pixel) {
            emit(y, start, active[i].pixel - 1);
            some = true;
        }
    }
    return some;
}

// The rows from next_row_ on, or the first of them that has runs (RowsWanted::First). The
// state is in locals between the rows on which edges end or start (the runs' stores could
// alias the members).
template <class EmitRun>
bool ScanlineScanner::scan(EmitRun& emit, RowsWanted wanted) {
    int y = next_row_;
    const int last = clip_.y1;
    int next_event = next_event_;
    Active* active = active_.data();
    std::size_t count = active_.size();
    while (y <= last) {
        if (y >= next_event) [[unlikely]] {
            const bool any = change_active(y);
            next_event = next_event_;
            active = active_.data();
            count = active_.size();
            if (!any) {
                y = next_row_;
                continue;
            }
        } else if (!step_active(active, count, y)) {
            sort_active();
        }
        const bool some = emit_runs(active, count, y, emit);
        ++y;
        if (some && wanted == RowsWanted::First) {
            next_row_ = y;
            row_ = y - 1;
            return true;
        }
    }
    next_row_ = y;
    return false;
}

bool ScanlineScanner::next_row() {
    run_count_ = 0;
    const auto keep = [this](int, int x0, int x1) {
        assert(run_count_ < runs_.size());
        runs_[run_count_++] = {x0, x1};
    };
    return scan(keep, RowsWanted::First);
}

void ScanlineScanner::fill(Canvas& canvas, const Paint& paint) {
    if (edges_.empty()) {
        return;
    }
    assert(canvas.clip() == clip_);
    if (!paint.patterned && paint.color.opaque()) {
        // The runs are inside the clip box already.
        const std::uint32_t argb = paint.color.argb;
        std::uint32_t* const bottom = canvas.row(0);
        const std::ptrdiff_t stride = canvas.height() >= 2 ? canvas.row(0) - canvas.row(1) : 0;
        if (CoverageMask* const mask = canvas.coverage()) {
            // fill_behind's store, written out: sharing its instantiation of cover with the
            // other callers left cover out of line in this loop (W3: 943 M instructions for two
            // frames against 826 M).
            const auto store = [bottom, stride, argb, mask](int y, int x0, int x1) {
                std::uint32_t* const row = bottom - y * stride;
                mask->cover(y, x0, x1,
                            [row, argb](int a, int b) { fill_pixels(row + a, b - a + 1, argb); });
            };
            scan(store, RowsWanted::All);
            return;
        }
        const auto store = [bottom, stride, argb](int y, int x0, int x1) {
            fill_pixels(bottom - y * stride + x0, x1 - x0 + 1, argb);
        };
        scan(store, RowsWanted::All);
        return;
    }
    const auto paint_span = [&canvas, &paint](int y, int x0, int x1) {
        canvas.span(y, x0, x1, paint);
    };
    scan(paint_span, RowsWanted::All);
}

// active_ keeps last row's order, which edge crossings between the rows disturb only a little,
// and the edges that start on a row are a few at its end: insertion sort, with a budget of
// moves beyond which std::sort is cheaper. Sorting by the pixel rather than the crossing gives
// the same runs: the pixel is monotone in the crossing.
void ScanlineScanner::sort_active() {
    Active* const a = active_.data();
    const std::size_t n = active_.size();
    const std::size_t budget = 4 * n + 64;
    std::size_t moves = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (!(a[i].pixel < a[i - 1].pixel)) {
            continue;
        }
        if (moves > budget) {
            std::sort(a, a + n, [](const Active& p, const Active& q) { return p.pixel < q.pixel; });
            return;
        }
        const Active c = a[i];
        std::size_t j = i;
        do {
            a[j] = a[j - 1];
            --j;
            ++moves;
        } while (j > 0 && c.pixel < a[j - 1].pixel);
        a[j] = c;
    }
}

void fill_polygon(Canvas& canvas, std::span<const std::span<const Point>> contours, FillRule rule,
                  const Paint& paint) {
    thread_local ScanlineScanner scanner;
    scanner.reset(contours, rule, canvas.clip());
    scanner.fill(canvas, paint);
}

void fill_polygon(Canvas& canvas, std::span<const Point> contour, FillRule rule,
                  const Paint& paint) {
    const std::span<const Point> contours[1] = {contour};
    fill_polygon(canvas, contours, rule, paint);
}

void fill_rect(Canvas& canvas, Point a, Point b, const Paint& paint) {
    const DeviceBox& clip = canvas.clip();
    if (clip.empty() || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) ||
        !std::isfinite(b.y)) {
        return;
    }
    const int x_first = ceil_clamped(std::min(a.x, b.x) - 0.5, clip.x0, clip.x1 + 1);
    const int x_end = ceil_clamped(std::max(a.x, b.x) - 0.5, clip.x0, clip.x1 + 1);
    const int y_first = first_greater_clamped(std::min(a.y, b.y) - 0.5, clip.y0, clip.y1 + 1);
    const int y_end = first_greater_clamped(std::max(a.y, b.y) - 0.5, clip.y0, clip.y1 + 1);
    if (x_first >= x_end) {
        return;
    }
    if (!paint.patterned && paint.color.opaque() && y_first < y_end) {
        // Rows already clipped: one span store loop a row, walking the memory upwards.
        const std::ptrdiff_t stride = canvas.height() >= 2 ? canvas.row(0) - canvas.row(1) : 0;
        const std::uint32_t argb = paint.color.argb;
        if (CoverageMask* const mask = canvas.coverage()) {
            std::uint32_t* row = canvas.row(y_first);
            for (int y = y_first; y < y_end; ++y, row -= stride) {
                fill_behind(*mask, row, y, x_first, x_end - 1, argb);
            }
            return;
        }
        fill_block(canvas.row(y_first) + x_first, -stride, y_end - y_first, x_end - x_first, argb);
        return;
    }
    for (int y = y_first; y < y_end; ++y) {
        canvas.span(y, x_first, x_end - 1, paint);
    }
}

} // namespace df::raster
