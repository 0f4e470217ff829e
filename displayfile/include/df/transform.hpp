// Transform2D: a 2D affine map as a 3x3 homogeneous matrix (last row 0 0 1), with the seeds'
// builders (translation, scaling about a point, rotation about a point, reflections, shear with
// a reference line, any matrix), composition, inverse and the Harrington decomposition.
#pragma once

#include <df/geometry.hpp>

#include <array>
#include <optional>

namespace df {

// Harrington's form of a matrix without shear: scale, then rotate, then translate.
struct Decomposition {
    double scale_x = 1.0;
    double scale_y = 1.0;
    double angle_degrees = 0.0; // counter-clockwise
    double translate_x = 0.0;
    double translate_y = 0.0;
};

// Column-vector convention, as in the seeds: [x' y' 1]^T = M [x y 1]^T, so
// x' = a x + b y + c and y' = d x + e y + f. A * B applies B first, then A;
// a.then(b) applies a first, then b (the order in which a script lists its ops).
class Transform2D {
public:
    constexpr Transform2D() = default;

    // x' = a x + b y + c, y' = d x + e y + f.
    static constexpr Transform2D matrix(double a, double b, double c, double d, double e,
                                        double f) {
        Transform2D t;
        t.m_ = {a, b, c, d, e, f};
        return t;
    }
    static constexpr Transform2D identity() { return {}; }
    static constexpr Transform2D translate(double tx, double ty) {
        return matrix(1, 0, tx, 0, 1, ty);
    }
    static constexpr Transform2D scale(double sx, double sy) { return matrix(sx, 0, 0, 0, sy, 0); }
    // Scaling with a fixed point: translate it to the origin, scale, translate back.
    static Transform2D scale_about(double sx, double sy, Point fixed);
    static Transform2D rotate(double degrees);
    // Rotation about an arbitrary point: translate it to the origin, rotate, translate back.
    static Transform2D rotate_about(double degrees, Point pivot);
    static constexpr Transform2D reflect_x_axis() { return matrix(1, 0, 0, 0, -1, 0); }
    static constexpr Transform2D reflect_y_axis() { return matrix(-1, 0, 0, 0, 1, 0); }
    static constexpr Transform2D reflect_origin() { return matrix(-1, 0, 0, 0, -1, 0); }
    static constexpr Transform2D reflect_diagonal() { return matrix(0, 1, 0, 1, 0, 0); }
    // Reflection about the line a x + b y + c = 0 (a and b not both zero).
    static std::optional<Transform2D> reflect_line(double a, double b, double c);
    // x' = x + shx (y - ref.y), y' = y + shy (x - ref.x): shear relative to the reference lines
    // y = ref.y (for x) and x = ref.x (for y).
    static constexpr Transform2D shear(double shx, double shy, Point ref = {}) {
        // + 0.0 turns a -0 (from a zero reference) into 0, so tables never print "-0".
        return matrix(1, shx, -shx * ref.y + 0.0, shy, 1, -shy * ref.x + 0.0);
    }

    // This map followed by next.
    constexpr Transform2D then(const Transform2D& next) const { return next * *this; }

    friend constexpr Transform2D operator*(const Transform2D& l, const Transform2D& r) {
        const auto& a = l.m_;
        const auto& b = r.m_;
        return matrix(a[0] * b[0] + a[1] * b[3], a[0] * b[1] + a[1] * b[4],
                      a[0] * b[2] + a[1] * b[5] + a[2], a[3] * b[0] + a[4] * b[3],
                      a[3] * b[1] + a[4] * b[4], a[3] * b[2] + a[4] * b[5] + a[5]);
    }

    constexpr Point apply(Point p) const {
        return {m_[0] * p.x + m_[1] * p.y + m_[2], m_[3] * p.x + m_[4] * p.y + m_[5]};
    }
    // The linear part only (for directions and extents).
    constexpr Point apply_vector(Point v) const {
        return {m_[0] * v.x + m_[1] * v.y, m_[3] * v.x + m_[4] * v.y};
    }

    constexpr double determinant() const { return m_[0] * m_[4] - m_[1] * m_[3]; }
    // The inverse map, or nothing when the matrix is singular (or not finite).
    std::optional<Transform2D> inverse() const;
    // Scale, angle and translation when the matrix has that form (its columns are orthogonal
    // and non-zero); a reflection gives a negative scale_y.
    std::optional<Decomposition> decompose() const;

    constexpr bool is_identity() const { return *this == Transform2D{}; }
    // Row r, column c of the 3x3 matrix (r, c in 0..2).
    constexpr double at(int r, int c) const {
        if (r == 2) {
            return c == 2 ? 1.0 : 0.0;
        }
        return m_[static_cast<std::size_t>(r * 3 + c)];
    }
    constexpr double a() const { return m_[0]; }
    constexpr double b() const { return m_[1]; }
    constexpr double c() const { return m_[2]; }
    constexpr double d() const { return m_[3]; }
    constexpr double e() const { return m_[4]; }
    constexpr double f() const { return m_[5]; }

    friend constexpr bool operator==(const Transform2D&, const Transform2D&) = default;

private:
    std::array<double, 6> m_{1, 0, 0, 0, 1, 0};
};

} // namespace df
