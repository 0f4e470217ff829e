// Sutherland-Hodgman polygon clipping against the window, one window edge at a time, with the
// origin of every output edge (an edge of the input polygon, or one made along the window).
#pragma once

#include "clip/rect.hpp"

#include <df/geometry.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace df::clip {

// The window edges in the order the seed clips against them (seed 002: left, top, right,
// bottom). Inside means x >= xmin, y <= ymax, x <= xmax, y >= ymin: the boundary is inside.
enum class WindowEdge : std::uint8_t { Left, Top, Right, Bottom };
inline constexpr std::array<WindowEdge, 4> window_edges = {WindowEdge::Left, WindowEdge::Top,
                                                           WindowEdge::Right, WindowEdge::Bottom};

// The seed's four cases for a polygon edge from -> to against one window edge.
enum class EdgeCase : std::uint8_t {
    OutToIn,  // output the intersection, then `to`
    InToIn,   // output `to`
    InToOut,  // output the intersection
    OutToOut, // output nothing
};

// Whether an output edge is (a piece of) an edge of the input polygon, or was made by the
// clipping along the window boundary. An input edge lying on the boundary stays Original.
enum class EdgeOrigin : std::uint8_t { Original, Boundary };

// A clipped polygon: edge i goes from points[i] to points[(i + 1) % n] and edge_origin[i] says
// where it comes from; both vectors have the same size. A concave polygon that the window cuts
// into several pieces comes out as one polygon whose pieces are joined by Boundary edges (which
// may run over each other along the window): fill it whole, outline only its Original edges.
// Fewer than 3 points means nothing to fill.
struct ClippedPolygon {
    std::vector<Point> points;
    std::vector<EdgeOrigin> edge_origin;

    void clear() {
        points.clear();
        edge_origin.clear();
    }
    std::size_t size() const { return points.size(); }
};

bool inside(WindowEdge edge, const ClipRect& window, Point p);
EdgeCase classify(WindowEdge edge, const ClipRect& window, Point from, Point to);
// Where the segment between a and b, which lie on different sides of the edge, crosses it. The
// result is on the boundary line exactly, within the segment's bounding box, and the same for
// (a, b) and (b, a), so that two polygons sharing an edge are cut at the same point.
Point intersection(WindowEdge edge, const ClipRect& window, Point a, Point b);

// The seed's table for one polygon edge: writes the 0, 1 or 2 points it outputs into `emitted`
// and returns how many.
int clip_edge_step(WindowEdge edge, const ClipRect& window, Point from, Point to,
                   std::array<Point, 2>& emitted);

// One Sutherland-Hodgman pass: `input` clipped against one window edge into `output` (which is
// replaced; it must not be `input`). Linear time. Consecutive equal points are merged.
void clip_against_edge(const ClippedPolygon& input, WindowEdge edge, const ClipRect& window,
                       ClippedPolygon& output);

// The polygon (vertices in order, closed implicitly; every edge Original) clipped against the
// four window edges. Empty when a vertex or the window is not finite, or when nothing is
// inside. `scratch` is a buffer for the intermediate passes (pass the same one again to reuse
// its memory). Linear time in the number of vertices.
void clip_polygon(std::span<const Point> polygon, const ClipRect& window, ClippedPolygon& output,
                  ClippedPolygon& scratch);
ClippedPolygon clip_polygon(std::span<const Point> polygon, const ClipRect& window);

} // namespace df::clip
