// Curve flattening by adaptive de Casteljau subdivision (seed 003: "recursive splitting of the
// intervals joining the consecutive control points"; seed 001's de Casteljau steps). A piece is
// flat when every control point is within the tolerance of the chord: the piece lies in the
// convex hull of its control points and the distance to a segment is convex, so the piece is
// then within the tolerance of the chord (and, being connected from one end of the chord to the
// other, covers it within the tolerance). B-spline spans (seed 004's Cox-de Boor definition,
// open uniform knots) are first turned into Bézier pieces by blossoming; a Hermite curve
// (seed 004's basis H0..H3) is a cubic Bézier.
#include "raster/curves.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace df::raster {

namespace {

bool is_finite(Point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

bool all_finite(std::span<const Point> points) {
    return std::all_of(points.begin(), points.end(), [](Point p) { return is_finite(p); });
}

// (1 - t) a + t b, which stays finite for finite a and b (a + t (b - a) may overflow).
Point mix(Point a, Point b, double t) {
    const double s = 1.0 - t;
    return {s * a.x + t * b.x, s * a.y + t * b.y};
}

Point midpoint(Point a, Point b) {
    return {0.5 * a.x + 0.5 * b.x, 0.5 * a.y + 0.5 * b.y};
}

// Squared distance from p to the segment a-b (NaN or infinity when it overflows, which the
// callers read as "not flat").
double squared_distance_to_segment(Point p, Point a, Point b) {
    const double vx = b.x - a.x;
    const double vy = b.y - a.y;
    const double wx = p.x - a.x;
    const double wy = p.y - a.y;
    const double length_squared = vx * vx + vy * vy;
    double t = 0.0;
    if (length_squared > 0.0) {
        t = std::clamp((wx * vx + wy * vy) / length_squared, 0.0, 1.0);
    }
    const double dx = wx - t * vx;
    const double dy = wy - t * vy;
    return dx * dx + dy * dy;
}

// Flattens Bézier pieces one after the other into out, which already holds the start point of
// the first; shares the work budget and the output cap between the pieces of one curve.
class Flattener {
public:
    Flattener(double tolerance, std::vector<Point>& out)
        : tolerance_squared_(tolerance * tolerance), out_(out) {}

    // Appends the points after the piece's start point, down to its end point.
    void piece(std::span<const Point> control) {
        assert(!control.empty());
        const std::size_t size = control.size();
        const std::size_t degree = size - 1;
        if (degree == 0) {
            return;
        }
        const std::size_t split_cost = degree * (degree + 1) / 2;
        if (work_ + size + split_cost > max_flatten_work) {
            emit(control[degree]); // not even one split affordable: the chord, without copying
            return;
        }
        stack_.assign(control.begin(), control.end());
        depths_.assign(1, 0);
        level_.resize(size);
        while (!depths_.empty()) {
            const std::size_t top = stack_.size() - size;
            const int depth = depths_.back();
            const Point* piece = stack_.data() + top;
            const bool can_split = depth < max_subdivision_depth &&
                                   out_.size() < max_flattened_points &&
                                   work_ + size + split_cost <= max_flatten_work;
            if (!can_split || is_flat(piece, size)) {
                emit(piece[degree]);
                stack_.resize(top);
                depths_.pop_back();
                continue;
            }
            work_ += split_cost;
            // De Casteljau at t = 1/2: the left half is the first point of every level, the
            // right half the last. The right half replaces the piece, the left half goes on top
            // (it comes first along the curve).
            std::copy(piece, piece + size, level_.begin());
            stack_.resize(top + 2 * size);
            Point* right = stack_.data() + top;
            Point* left = right + size;
            left[0] = level_[0];
            right[degree] = level_[degree];
            for (std::size_t k = 1; k <= degree; ++k) {
                for (std::size_t i = 0; i + k <= degree; ++i) {
                    level_[i] = midpoint(level_[i], level_[i + 1]);
                }
                left[k] = level_[0];
                right[degree - k] = level_[degree - k];
            }
            depths_.back() = depth + 1;
            depths_.push_back(depth + 1);
        }
    }

    std::size_t work() const { return work_; }
    void add_work(std::size_t amount) { work_ += amount; }

private:
    bool is_flat(const Point* piece, std::size_t size) {
        work_ += size;
        const Point a = piece[0];
        const Point b = piece[size - 1];
        for (std::size_t i = 1; i + 1 < size; ++i) {
            if (!(squared_distance_to_segment(piece[i], a, b) <= tolerance_squared_)) {
                return false;
            }
        }
        // A degree-1 piece, and the end points, are on the chord.
        return true;
    }

    void emit(Point p) {
        if (out_.empty() || !(out_.back() == p)) {
            out_.push_back(p);
        }
    }

    double tolerance_squared_;
    std::vector<Point>& out_;
    std::vector<Point> stack_;
    std::vector<int> depths_;
    std::vector<Point> level_;
    std::size_t work_ = 0;
};

bool valid_tolerance(double tolerance) {
    return tolerance > 0.0;
} // false for NaN

} // namespace

void flatten_bezier(std::span<const Point> control, double tolerance, std::vector<Point>& out) {
    out.clear();
    if (control.empty() || !valid_tolerance(tolerance) || !all_finite(control)) {
        return;
    }
    out.push_back(control.front());
    Flattener flattener(tolerance, out);
    flattener.piece(control);
}

void flatten_bspline(int order, std::span<const Point> control, double tolerance,
                     std::vector<Point>& out) {
    out.clear();
    const std::size_t count = control.size(); // n + 1
    if (order < 2 || static_cast<std::size_t>(order) > count || !valid_tolerance(tolerance) ||
        !all_finite(control)) {
        return;
    }
    const std::size_t k = static_cast<std::size_t>(order);
    const std::size_t degree = k - 1;
    const std::size_t n = count - 1;
    const std::size_t spans = n - k + 2;
    const std::size_t conversion_cost = degree * (degree + 1);
    if (conversion_cost > max_flatten_work / 2 / spans) {
        return;
    }
    // Open uniform knots: t_j = clamp(j - K + 1, 0, n - K + 2), j = 0 .. n + K.
    const auto knot = [&](std::size_t j) {
        const std::size_t last = n + 2 - k;
        const std::size_t value = j + 1 < k ? 0 : std::min(j + 1 - k, last);
        return static_cast<double>(value);
    };
    std::vector<Point> points(degree + 1);
    std::vector<Point> bezier(degree + 1);
    std::vector<double> knots(2 * degree);
    std::vector<double> clamped(2 * degree);
    Flattener flattener(tolerance, out);
    for (std::size_t j = degree; j <= n; ++j) {
        // Span [t_j, t_{j+1}]: control points P_{j-d} .. P_j, knots t_{j-d+1} .. t_{j+d}.
        // Local point i is the blossom f(L_i, …, L_{i+d-1}); replacing the knots before the span
        // by t_j and then those after it by t_{j+1} (two de Boor triangles) leaves the Bézier
        // points f(t_j^{d-r}, t_{j+1}^r).
        for (std::size_t i = 0; i <= degree; ++i) {
            points[i] = control[j - degree + i];
        }
        for (std::size_t i = 0; i < 2 * degree; ++i) {
            knots[i] = knot(j - degree + 1 + i);
        }
        const double a = knots[degree - 1];
        const double b = knots[degree];
        bezier[degree] = points[degree];
        for (std::size_t r = 1; r <= degree; ++r) {
            for (std::size_t i = degree; i >= r; --i) {
                const double alpha = (a - knots[i - 1]) / (knots[i + degree - r] - knots[i - 1]);
                points[i] = mix(points[i - 1], points[i], alpha);
            }
            bezier[degree - r] = points[degree];
        }
        for (std::size_t i = 0; i < 2 * degree; ++i) {
            clamped[i] = i < degree ? a : knots[i];
        }
        for (std::size_t r = 1; r <= degree; ++r) {
            for (std::size_t i = degree; i >= r; --i) {
                const double alpha =
                    (b - clamped[i - 1]) / (clamped[i + degree - r] - clamped[i - 1]);
                bezier[i] = mix(bezier[i - 1], bezier[i], alpha);
            }
        }
        flattener.add_work(conversion_cost);
        if (out.empty()) {
            out.push_back(bezier[0]);
        }
        flattener.piece(bezier);
    }
}

void flatten_hermite(Point p0, Point p1, Point t0, Point t1, double tolerance,
                     std::vector<Point>& out) {
    const std::array<Point, 4> control = {p0, Point{p0.x + t0.x / 3.0, p0.y + t0.y / 3.0},
                                          Point{p1.x - t1.x / 3.0, p1.y - t1.y / 3.0}, p1};
    if (!is_finite(t0) || !is_finite(t1)) {
        out.clear();
        return;
    }
    flatten_bezier(control, tolerance, out);
}

} // namespace df::raster
