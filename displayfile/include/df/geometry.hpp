// Points in world coordinates: the plain value every primitive is made of.
#pragma once

namespace df {

struct Point {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const Point&, const Point&) = default;
};

} // namespace df
