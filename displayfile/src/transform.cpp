// Transform2D builders that need trigonometry, the inverse and the Harrington decomposition.
#include <df/transform.hpp>

#include <cmath>
#include <numbers>

namespace df {

namespace {

// cos and sin of an angle in degrees, exact at multiples of 90° so that a quarter turn of
// integer coordinates stays integral.
void cos_sin_degrees(double degrees, double& c, double& s) {
    const double turns = degrees / 90.0;
    if (std::isfinite(turns) && turns == std::floor(turns) && std::fabs(turns) < 1e15) {
        static constexpr double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        const auto k = static_cast<long long>(turns);
        const auto i = static_cast<std::size_t>(((k % 4) + 4) % 4);
        c = cs[i][0];
        s = cs[i][1];
        return;
    }
    const double r = degrees * std::numbers::pi / 180.0;
    c = std::cos(r);
    s = std::sin(r);
}

} // namespace

Transform2D Transform2D::scale_about(double sx, double sy, Point fixed) {
    return translate(-fixed.x, -fixed.y).then(scale(sx, sy)).then(translate(fixed.x, fixed.y));
}

Transform2D Transform2D::rotate(double degrees) {
    double c = 0;
    double s = 0;
    cos_sin_degrees(degrees, c, s);
    return matrix(c, -s, 0, s, c, 0);
}

Transform2D Transform2D::rotate_about(double degrees, Point pivot) {
    return translate(-pivot.x, -pivot.y).then(rotate(degrees)).then(translate(pivot.x, pivot.y));
}

std::optional<Transform2D> Transform2D::reflect_line(double a, double b, double c) {
    // Reflection of p about a x + b y + c = 0: p - 2 (a px + b py + c) / (a² + b²) (a, b).
    const double n = a * a + b * b;
    if (!(n > 0.0) || !std::isfinite(n) || !std::isfinite(c)) {
        return std::nullopt;
    }
    return matrix(1 - 2 * a * a / n, -2 * a * b / n, -2 * a * c / n, -2 * a * b / n,
                  1 - 2 * b * b / n, -2 * b * c / n);
}

std::optional<Transform2D> Transform2D::inverse() const {
    const double det = determinant();
    if (det == 0.0 || !std::isfinite(det)) {
        return std::nullopt;
    }
    const auto& m = m_;
    const double ia = m[4] / det;
    const double ib = -m[1] / det;
    const double id = -m[3] / det;
    const double ie = m[0] / det;
    const double ic = -(ia * m[2] + ib * m[5]);
    const double if_ = -(id * m[2] + ie * m[5]);
    Transform2D t = matrix(ia, ib, ic, id, ie, if_);
    for (double v : t.m_) {
        if (!std::isfinite(v)) {
            return std::nullopt;
        }
    }
    return t;
}

std::optional<Decomposition> Transform2D::decompose() const {
    // M = T · R(θ) · S(sx, sy): the first column is sx (cos θ, sin θ), the second
    // sy (-sin θ, cos θ). It exists when the columns are orthogonal and neither is zero.
    const double ax = m_[0];
    const double ay = m_[3];
    const double bx = m_[1];
    const double by = m_[4];
    const double sx = std::hypot(ax, ay);
    const double len_b = std::hypot(bx, by);
    if (!(sx > 0.0) || !(len_b > 0.0)) {
        return std::nullopt;
    }
    const double dot = ax * bx + ay * by;
    if (std::fabs(dot) > 1e-12 * sx * len_b) {
        return std::nullopt; // shear: no Harrington form
    }
    const double det = determinant();
    const double sy = det < 0 ? -len_b : len_b;
    double angle = std::atan2(ay, ax) * 180.0 / std::numbers::pi;
    if (angle == 0.0) {
        angle = 0.0; // no negative zero in printed tables
    }
    return Decomposition{sx, sy, angle, m_[2], m_[5]};
}

} // namespace df
