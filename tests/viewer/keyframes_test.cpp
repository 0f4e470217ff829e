// Track: keyframed values with linear and ease-in-out interpolation.
#include <df/viewer/keyframes.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace df::viewer;
using df::Point;

TEST_CASE("A linear track interpolates between keys and holds outside them",
          "[viewer][keyframes]") {
    Track<double> track;
    track.key(1.0, 10.0).key(3.0, 30.0);
    CHECK(track.at(0.0) == 10.0);
    CHECK(track.at(1.0) == 10.0);
    CHECK(track.at(2.0) == 20.0);
    CHECK(track.at(2.5) == 25.0);
    CHECK(track.at(3.0) == 30.0);
    CHECK(track.at(99.0) == 30.0);
    CHECK(track.duration() == 3.0);
}

TEST_CASE("Keys may be added in any order", "[viewer][keyframes]") {
    Track<double> track;
    track.key(2.0, 20.0).key(0.0, 0.0).key(1.0, 5.0);
    CHECK(track.at(0.5) == 2.5);
    CHECK(track.at(1.5) == 12.5);
}

TEST_CASE("Ease in-out starts and arrives with zero speed and passes the middle at the middle",
          "[viewer][keyframes]") {
    Track<double> track;
    track.key(0.0, 0.0).key(1.0, 100.0, Ease::InOut);
    CHECK(track.at(0.5) == Approx(50.0));
    // Slow in, slow out: near the keys it moves less than linear would, faster in the middle.
    CHECK(track.at(0.1) < 10.0);
    CHECK(track.at(0.9) > 90.0);
    const double h = 1e-4;
    CHECK((track.at(h) - track.at(0.0)) / h == Approx(0.0).margin(0.05));
    CHECK((track.at(1.0) - track.at(1.0 - h)) / h == Approx(0.0).margin(0.05));
    CHECK((track.at(0.5 + h) - track.at(0.5 - h)) / (2 * h) == Approx(150.0));
    // Monotonic between the keys.
    double previous = -1.0;
    for (int i = 0; i <= 100; ++i) {
        const double v = track.at(i / 100.0);
        CHECK(v >= previous);
        previous = v;
    }
}

TEST_CASE("The ease of a key shapes the interval that ends at it", "[viewer][keyframes]") {
    Track<double> track;
    track.key(0.0, 0.0).key(1.0, 1.0, Ease::InOut).key(2.0, 2.0, Ease::Linear);
    CHECK(track.at(0.25) == Approx(eased(Ease::InOut, 0.25)));
    CHECK(track.at(1.25) == Approx(1.25));
}

TEST_CASE("Two keys at one time make a jump", "[viewer][keyframes]") {
    Track<double> track;
    track.key(0.0, 0.0).key(1.0, 10.0).key(1.0, 50.0).key(2.0, 60.0);
    CHECK(track.at(0.5) == 5.0);
    CHECK(track.at(1.0) == 50.0);
    CHECK(track.at(1.5) == 55.0);
}

TEST_CASE("A point track interpolates both coordinates", "[viewer][keyframes]") {
    Track<Point> track;
    track.key(0.0, {0, 0}).key(2.0, {100, -50});
    CHECK(track.at(1.0) == Point{50, -25});
}

TEST_CASE("An empty track gives the value type's default; NaN gives the first key",
          "[viewer][keyframes]") {
    CHECK(Track<double>{}.at(1.0) == 0.0);
    Track<double> track;
    track.key(1.0, 7.0).key(2.0, 9.0);
    CHECK(track.at(std::nan("")) == 7.0);
}

TEST_CASE("looped folds time into one period", "[viewer][keyframes]") {
    CHECK(looped(2.5, 2.0) == 0.5);
    CHECK(looped(-0.5, 2.0) == 1.5);
    CHECK(looped(3.0, 0.0) == 3.0);
}
