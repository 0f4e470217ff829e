// Transform2D: the seeds' transformation exercises as exact checks, composition in both
// orders, inverses, and the Harrington decomposition.
#include <df/transform.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using df::Point;
using df::Transform2D;

namespace {

constexpr double eps = 1e-12;

bool near(Point a, Point b, double tolerance = eps) {
    return std::fabs(a.x - b.x) <= tolerance && std::fabs(a.y - b.y) <= tolerance;
}

bool near(const Transform2D& a, const Transform2D& b, double tolerance = eps) {
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            if (std::fabs(a.at(r, c) - b.at(r, c)) > tolerance) {
                return false;
            }
        }
    }
    return true;
}

const double h = std::sqrt(0.5); // cos 45° = sin 45°

} // namespace

TEST_CASE("Seed: triangle A(2,3) B(5,5) C(4,3) rotated 45 degrees counter-clockwise about (1,1)") {
    const Transform2D t = Transform2D::rotate_about(45, {1, 1});
    // Translate (1,1) to the origin, rotate, translate back.
    CHECK(near(t, Transform2D::translate(1, 1) * Transform2D::rotate(45) *
                      Transform2D::translate(-1, -1)));
    CHECK(near(t.apply({2, 3}), {1 + (1 - 2) * h, 1 + (1 + 2) * h}));
    CHECK(near(t.apply({5, 5}), {1.0, 1 + 8 * h}));
    CHECK(near(t.apply({4, 3}), {1 + (3 - 2) * h, 1 + 5 * h}));
    CHECK(near(t.apply({2, 3}), {0.29289321881345254, 3.1213203435596424}, 1e-12));
}

TEST_CASE("Seed: point (4,3) rotated 45 degrees counter-clockwise has matrix [c -s; s c]") {
    const Transform2D r = Transform2D::rotate(45);
    CHECK(std::fabs(r.a() - h) < eps);
    CHECK(std::fabs(r.b() + h) < eps);
    CHECK(std::fabs(r.d() - h) < eps);
    CHECK(std::fabs(r.e() - h) < eps);
    CHECK(near(r.apply({4, 3}), {h, 7 * h}));
}

TEST_CASE("Seed: polygon (2,5) (7,10) (10,2) translated by (3,4) and scaled by 2") {
    const Transform2D t = Transform2D::translate(3, 4);
    CHECK(t.apply({2, 5}) == Point{5, 9});
    CHECK(t.apply({7, 10}) == Point{10, 14});
    CHECK(t.apply({10, 2}) == Point{13, 6});
    const Transform2D s = Transform2D::scale(2, 2);
    CHECK(s.apply({2, 5}) == Point{4, 10});
    CHECK(s.apply({7, 10}) == Point{14, 20});
    CHECK(s.apply({10, 2}) == Point{20, 4});
}

TEST_CASE("Seed: P(2,3) reflected about the x axis is (2,-3)") {
    CHECK(Transform2D::reflect_x_axis().apply({2, 3}) == Point{2, -3});
    CHECK(Transform2D::reflect_y_axis().apply({2, 3}) == Point{-2, 3});
    CHECK(Transform2D::reflect_origin().apply({2, 3}) == Point{-2, -3});
    CHECK(Transform2D::reflect_diagonal().apply({2, 3}) == Point{3, 2});
}

TEST_CASE("Composite matrices depend on the order: translate then scale vs scale then translate") {
    const Transform2D translate = Transform2D::translate(3, 4);
    const Transform2D scale = Transform2D::scale(2, 2);
    const Transform2D translate_then_scale = translate.then(scale);
    const Transform2D scale_then_translate = scale.then(translate);
    CHECK(translate_then_scale == scale * translate);
    CHECK(scale_then_translate == translate * scale);
    CHECK(translate_then_scale.apply({2, 5}) == Point{10, 18});
    CHECK(translate_then_scale.apply({7, 10}) == Point{20, 28});
    CHECK(translate_then_scale.apply({10, 2}) == Point{26, 12});
    CHECK(scale_then_translate.apply({2, 5}) == Point{7, 14});
    CHECK(scale_then_translate.apply({7, 10}) == Point{17, 24});
    CHECK(scale_then_translate.apply({10, 2}) == Point{23, 8});
    CHECK_FALSE(translate_then_scale == scale_then_translate);
}

TEST_CASE("Each builder's inverse undoes it") {
    const Transform2D builders[] = {
        Transform2D::translate(3, -4),
        Transform2D::scale(2, 0.5),
        Transform2D::scale_about(3, 3, {5, 5}),
        Transform2D::rotate(33),
        Transform2D::rotate_about(-120, {2, 7}),
        Transform2D::reflect_x_axis(),
        Transform2D::reflect_y_axis(),
        Transform2D::reflect_origin(),
        Transform2D::reflect_diagonal(),
        *Transform2D::reflect_line(1, -2, 3),
        Transform2D::shear(0.5, 0, {0, 2}),
        Transform2D::shear(0, 1.5, {3, 0}),
        Transform2D::matrix(1, 2, 3, 4, 5, 7),
        Transform2D::translate(3, 4).then(Transform2D::scale(2, 2)),
    };
    for (const Transform2D& t : builders) {
        const auto inverse = t.inverse();
        REQUIRE(inverse);
        CHECK(near(t * *inverse, Transform2D{}, 1e-12));
        CHECK(near(*inverse * t, Transform2D{}, 1e-12));
        CHECK(near(inverse->apply(t.apply({1.5, -2.5})), {1.5, -2.5}, 1e-12));
    }
    CHECK_FALSE(Transform2D::scale(0, 1).inverse());
    CHECK_FALSE(Transform2D::matrix(1, 2, 0, 2, 4, 0).inverse());
}

TEST_CASE("Scaling about a fixed point leaves that point where it is") {
    const Transform2D t = Transform2D::scale_about(3, 0.5, {4, 6});
    CHECK(t.apply({4, 6}) == Point{4, 6});
    CHECK(t.apply({5, 8}) == Point{7, 7});
}

TEST_CASE("Reflection about a line fixes the line's points and swaps its sides") {
    // The line y = x + 1, i.e. x - y + 1 = 0.
    const Transform2D t = *Transform2D::reflect_line(1, -1, 1);
    CHECK(near(t.apply({0, 1}), {0, 1}));
    CHECK(near(t.apply({2, 3}), {2, 3}));
    CHECK(near(t.apply({1, 0}), {-1, 2}));
    CHECK_FALSE(Transform2D::reflect_line(0, 0, 1));
}

TEST_CASE("Shear with a reference line shifts in proportion to the distance from it") {
    const Transform2D x_shear = Transform2D::shear(2, 0, {0, -1});
    CHECK(x_shear.apply({0, -1}) == Point{0, -1}); // on the reference line y = -1
    CHECK(x_shear.apply({1, 1}) == Point{5, 1});
    const Transform2D y_shear = Transform2D::shear(0, 0.5, {2, 0});
    CHECK(y_shear.apply({2, 3}) == Point{2, 3});
    CHECK(y_shear.apply({4, 0}) == Point{4, 1});
}

TEST_CASE("Quarter turns of integer points stay integral") {
    const Transform2D t = Transform2D::rotate(90);
    CHECK(t.apply({3, 4}) == Point{-4, 3});
    CHECK(Transform2D::rotate(180).apply({3, 4}) == Point{-3, -4});
    CHECK(Transform2D::rotate(-90).apply({3, 4}) == Point{4, -3});
}

TEST_CASE("The Harrington decomposition recovers scale, angle and translation") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-5, 5);
    for (int i = 0; i < 1000; ++i) {
        const double sx = 0.1 + std::fabs(u(rng));
        const double sy = (i % 2 ? -1 : 1) * (0.1 + std::fabs(u(rng)));
        const double angle = u(rng) * 30; // within (-180, 180)
        const double tx = u(rng);
        const double ty = u(rng);
        const Transform2D m = Transform2D::scale(sx, sy)
                                  .then(Transform2D::rotate(angle))
                                  .then(Transform2D::translate(tx, ty));
        const auto d = m.decompose();
        REQUIRE(d);
        CAPTURE(i, sx, sy, angle);
        CHECK(d->scale_x == Approx(sx).epsilon(1e-9));
        CHECK(d->scale_y == Approx(sy).epsilon(1e-9));
        CHECK(d->angle_degrees == Approx(angle).margin(1e-9));
        CHECK(d->translate_x == Approx(tx).margin(1e-12));
        CHECK(d->translate_y == Approx(ty).margin(1e-12));
    }
    CHECK_FALSE(Transform2D::shear(1, 0).decompose());
    CHECK_FALSE(Transform2D::scale(0, 1).decompose());
    const auto identity = Transform2D{}.decompose();
    REQUIRE(identity);
    CHECK(identity->scale_x == 1);
    CHECK(identity->angle_degrees == 0);
}
