// Scan-line polygon fill: the edge table, the active edge list and the runs of each row.
// Algorithm: seeds 000/001's scan-line fill. Invariants: edges_ is sorted by y_low; an edge is
// active on the rows whose centre yc has y_low < yc <= y_high (so a vertex is counted once
// where the contour goes on through it and twice or not at all where it turns back, as the
// seed's two cases ask); active_ is sorted by crossing x before runs are made.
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
int first_greater_clamped(double t, int lo, int hi) {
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
              [](const Edge& a, const Edge& b) { return a.y_low < b.y_low; });
    next_row_ = first_row_after(edges_.front().y_low);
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
        edges_.push_back({low.y, high.y, low.x, high.x - low.x, high.y - low.y, up ? 1 : -1});
    }
}

int ScanlineScanner::first_row_after(double y) const {
    return first_greater_clamped(y - 0.5, clip_.y0, clip_.y1 + 1);
}

bool ScanlineScanner::next_row() {
    while (next_row_ <= clip_.y1) {
        const int y = next_row_;
        const double yc = y + 0.5;
        const std::size_t old_count = active_.size();
        while (next_edge_ < edges_.size() && edges_[next_edge_].y_low < yc) {
            if (edges_[next_edge_].y_high >= yc) {
                active_.push_back(
                    {0.0, static_cast<std::uint32_t>(next_edge_), edges_[next_edge_].winding});
            }
            ++next_edge_;
        }
        // One pass drops the edges that ended and computes the crossings of the others.
        // Multiplying before dividing makes the crossing exact whenever it is representable
        // and the product is (small integer or dyadic vertices), so ties are decided exactly.
        Crossing* const crossings = active_.data();
        const Edge* const edges = edges_.data();
        const std::size_t count = active_.size();
        std::size_t kept = 0;
        std::size_t kept_old = 0;
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t index = crossings[i].edge;
            const Edge& e = edges[index];
            if (e.y_high < yc) {
                continue;
            }
            crossings[kept] = crossings[i];
            crossings[kept++].x = e.x_low + ((yc - e.y_low) * e.dx) / e.dy;
            kept_old = i < old_count ? kept : kept_old;
        }
        active_.resize(kept);
        if (active_.empty()) {
            if (next_edge_ == edges_.size()) {
                next_row_ = clip_.y1 + 1;
                return false;
            }
            next_row_ = std::max(y + 1, first_row_after(edges_[next_edge_].y_low));
            continue;
        }
        sort_active(kept_old);
        make_runs();
        next_row_ = y + 1;
        if (run_count_ != 0) {
            row_ = y;
            return true;
        }
    }
    return false;
}

// active_[0, old) keeps last row's order, which edge crossings between the rows disturb only
// a little: insertion sort, with a budget of moves beyond which std::sort is cheaper. The
// edges that became active on this row are sorted on their own and merged in.
void ScanlineScanner::sort_active(std::size_t old) {
    const auto by_x = [](const Crossing& a, const Crossing& b) {
        return a.x < b.x;
    };
    const auto old_end = active_.begin() + static_cast<std::ptrdiff_t>(old);
    Crossing* const a = active_.data();
    const std::size_t budget = 4 * old + 64;
    std::size_t moves = 0;
    for (std::size_t i = 1; i < old; ++i) {
        if (!(a[i].x < a[i - 1].x)) {
            continue;
        }
        if (moves > budget) {
            std::sort(a, a + old, by_x);
            break;
        }
        const Crossing c = a[i];
        std::size_t j = i;
        do {
            a[j] = a[j - 1];
            --j;
            ++moves;
        } while (j > 0 && c.x < a[j - 1].x);
        a[j] = c;
    }
    if (old == active_.size()) {
        return;
    }
    std::sort(old_end, active_.end(), by_x);
    if (old == 0) {
        return;
    }
    merged_.resize(active_.size());
    std::merge(active_.begin(), old_end, old_end, active_.end(), merged_.begin(), by_x);
    active_.swap(merged_);
}

// Pixels whose centre c has a <= c < b: the first is ceil(a - 0.5), the end ceil(b - 0.5).
[[gnu::always_inline]] inline void ScanlineScanner::add_run(double a, double b, int lo, int hi) {
    const int first = ceil_clamped(a - 0.5, lo, hi);
    const int end = ceil_clamped(b - 0.5, lo, hi);
    if (first < end) {
        assert(run_count_ < runs_.size());
        runs_[run_count_++] = {first, end - 1};
    }
}

void ScanlineScanner::make_runs() {
    run_count_ = 0;
    const int lo = clip_.x0;
    const int hi = clip_.x1 + 1;
    const Crossing* const crossings = active_.data();
    const std::size_t n = active_.size();
    assert(n % 2 == 0); // every closed contour crosses a row an even number of times
    if (rule_ == FillRule::EvenOdd) {
        for (std::size_t i = 0; i + 1 < n; i += 2) {
            add_run(crossings[i].x, crossings[i + 1].x, lo, hi);
        }
        return;
    }
    int winding = 0;
    double start = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const int before = winding;
        winding += crossings[i].winding;
        if (before == 0) {
            start = crossings[i].x;
        } else if (winding == 0) {
            add_run(start, crossings[i].x, lo, hi);
        }
    }
}

void fill_polygon(Canvas& canvas, std::span<const std::span<const Point>> contours, FillRule rule,
                  const Paint& paint) {
    thread_local ScanlineScanner scanner;
    scan_polygon(scanner, contours, rule, canvas.clip(),
                 [&](int y, int x0, int x1) { canvas.span(y, x0, x1, paint); });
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
        std::uint32_t* p = canvas.row(y_first) + x_first;
        const int n = x_end - x_first;
        for (int y = y_first; y < y_end; ++y, p -= stride) {
            fill_pixels(p, n, paint.color.argb);
        }
        return;
    }
    for (int y = y_first; y < y_end; ++y) {
        canvas.span(y, x_first, x_end - 1, paint);
    }
}

} // namespace df::raster
