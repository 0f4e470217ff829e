// The segment walk's map of world points to device points: its short form for a scale and
// translation gives the full affine map's points (differential, random maps from a fixed seed).
#include "pipeline/segment_walker.hpp"

#include <df/display_file.hpp>
#include <df/transform.hpp>

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <span>
#include <string_view>
#include <vector>

using df::Point;
namespace pipeline = df::pipeline;
namespace raster = df::raster;

namespace {

// A sink that keeps the device points it is handed, in order.
struct PointSink {
    std::vector<Point> points;

    void add(std::span<const Point> p) { points.insert(points.end(), p.begin(), p.end()); }
    void pick_id(std::int32_t) {}
    void polyline(std::span<const Point> p, raster::PolylineClosure, const raster::Stroke&, int&) {
        add(p);
    }
    void area(std::span<const Point> p, const pipeline::AreaStyle&) { add(p); }
    void box(Point a, Point b, const raster::Paint&) {
        points.push_back(a);
        points.push_back(b);
    }
    void conic(const pipeline::DeviceConic&, pipeline::ConicPart, const pipeline::AreaStyle&,
               const raster::Stroke&, pipeline::Filled) {}
    void dot(Point p, df::Color) { points.push_back(p); }
    void marker(Point p, df::MarkerType, df::Color) { points.push_back(p); }
    void text(Point p, std::string_view, int, df::TextDirection, df::Color) { points.push_back(p); }
    void flood(Point p, const raster::Paint&) { points.push_back(p); }
    void boundary(Point p, df::Color, const raster::Paint&) { points.push_back(p); }
};

double random_coordinate(df_test::SplitMix64& random) {
    switch (random.range(0, 5)) {
    case 0:
        return 0.0;
    case 1:
        return -0.0;
    case 2:
        return random.uniform(-1e300, 1e300);
    case 3:
        return static_cast<double>(random.range(-3000, 3000));
    default:
        return random.uniform(-3000.0, 3000.0);
    }
}

double random_coefficient(df_test::SplitMix64& random) {
    switch (random.range(0, 5)) {
    case 0:
        return 0.0;
    case 1:
        return -0.0;
    case 2:
        return random.uniform(-1e200, 1e200);
    case 3:
        return random.range(0, 1) == 0 ? 1.0 : -1.0;
    default:
        return random.uniform(-8.0, 8.0);
    }
}

} // namespace

TEST_CASE("The walk's scale-and-translate map gives the device points of the full affine map") {
    const std::uint64_t seed = 20261213;
    df_test::SplitMix64 random{seed};
    for (int trial = 0; trial < 400; ++trial) {
        CAPTURE(seed, trial);
        const bool rotated = trial % 4 == 3; // now and then the general map, as a control
        const df::Transform2D map = df::Transform2D::matrix(
            random_coefficient(random), rotated ? random_coefficient(random) : 0.0,
            random_coefficient(random), rotated ? random_coefficient(random) : -0.0,
            random_coefficient(random), random_coefficient(random));
        df::DisplayFile file;
        file.create_segment(1);
        std::vector<Point> world;
        const auto random_point = [&] {
            const double x = random_coordinate(random);
            return Point{x, random_coordinate(random)};
        };
        Point pen{};
        for (int i = 0; i < 40; ++i) {
            const Point p = random_point();
            switch (random.range(0, 3)) {
            case 0:
                file.move(p);
                pen = p;
                break;
            case 1:
                file.line(p);
                world.push_back(pen);
                world.push_back(p);
                pen = p;
                break;
            case 2:
                file.point(p);
                world.push_back(p);
                break;
            default: {
                const Point points[3] = {p, random_point(), random_point()};
                file.polyline(points);
                world.insert(world.end(), std::begin(points), std::end(points));
                break;
            }
            }
        }
        file.close_segment();
        const df::SegmentView view = file.view(*file.segment(1));
        PointSink sink;
        pipeline::SegmentWalker walker(view, map, df::Color{0xFF000000u},
                                       df::clip::ClipRect{0, 0, 64, 48}, sink);
        walker.walk();
        REQUIRE(sink.points.size() == world.size());
        for (std::size_t i = 0; i < world.size(); ++i) {
            CAPTURE(i, world[i].x, world[i].y);
            const Point expected = map.apply(world[i]);
            const Point got = sink.points[i];
            // Equal as numbers (a zero may differ in its sign), NaN where the full map's is.
            CHECK((got.x == expected.x || (std::isnan(got.x) && std::isnan(expected.x))));
            CHECK((got.y == expected.y || (std::isnan(got.y) && std::isnan(expected.y))));
        }
    }
}
