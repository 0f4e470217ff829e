// The instruction set of the display file: one plain, trivially copyable struct per opcode,
// and Instruction, the variant of them all. Operands that do not fit in 24 bytes (polygon
// vertices, the corners of a rectangle, arc angles, text) live in the segment's side pools and
// are referred to by a PoolRef, so every instruction is 32 bytes and a delete is a memmove.
#pragma once

#include <df/attributes.hpp>
#include <df/color.hpp>
#include <df/geometry.hpp>

#include <cstdint>
#include <string_view>
#include <type_traits>
#include <variant>

namespace df {

// A run of values in a segment's pool: first is relative to the segment's own pool start, so
// moving a segment (delete compacts the store) never rewrites its instructions.
struct PoolRef {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    friend bool operator==(const PoolRef&, const PoolRef&) = default;
};

namespace op {

// Attributes. Each is recorded only when it changes the segment's current state.
struct SetColor {
    Color color;
    friend bool operator==(const SetColor&, const SetColor&) = default;
};
struct SetLineStyle {
    LineStyle style = LineStyle::Solid;
    std::uint16_t pattern = 0xFFFF; // with LineStyle::Pattern
    friend bool operator==(const SetLineStyle&, const SetLineStyle&) = default;
};
struct SetLineWidth {
    std::uint32_t width = 1;
    friend bool operator==(const SetLineWidth&, const SetLineWidth&) = default;
};
struct SetFill {
    FillStyle style = FillStyle::Solid;
    Color color;
    std::uint64_t pattern = 0; // with FillStyle::Pattern: row 0 in the top byte, bit 7 left
    friend bool operator==(const SetFill&, const SetFill&) = default;
};
struct SetLineAlgorithm {
    LineAlgorithm algorithm = LineAlgorithm::Bresenham;
    friend bool operator==(const SetLineAlgorithm&, const SetLineAlgorithm&) = default;
};
struct SetTextSize {
    std::uint32_t scale = 1;
    friend bool operator==(const SetTextSize&, const SetTextSize&) = default;
};
struct SetTextDirection {
    TextDirection direction = TextDirection::Horizontal;
    friend bool operator==(const SetTextDirection&, const SetTextDirection&) = default;
};
struct SetMarker {
    MarkerType type = MarkerType::Star;
    friend bool operator==(const SetMarker&, const SetMarker&) = default;
};
struct SetPickId {
    std::int32_t id = 0;
    friend bool operator==(const SetPickId&, const SetPickId&) = default;
};

// Primitives, in world coordinates.
struct Move { // the current point
    Point to;
    friend bool operator==(const Move&, const Move&) = default;
};
struct Line { // from the current point to `to`, which becomes the current point
    Point to;
    friend bool operator==(const Line&, const Line&) = default;
};
struct Dot { // one pixel (the script's `point`)
    Point at;
    friend bool operator==(const Dot&, const Dot&) = default;
};
struct Polyline { // values: x0 y0 x1 y1 …, at least 2 points
    PoolRef points;
    friend bool operator==(const Polyline&, const Polyline&) = default;
};
struct Polygon { // values: x0 y0 …, at least 3 points; filled, outlined unless fill is solid
    PoolRef points;
    friend bool operator==(const Polygon&, const Polygon&) = default;
};
struct Rect { // values: x1 y1 x2 y2 (outline)
    PoolRef corners;
    friend bool operator==(const Rect&, const Rect&) = default;
};
struct Bar { // values: x1 y1 x2 y2 (filled with the fill style)
    PoolRef corners;
    friend bool operator==(const Bar&, const Bar&) = default;
};
struct Circle {
    Point center;
    double radius = 0.0;
    friend bool operator==(const Circle&, const Circle&) = default;
};
struct FillCircle {
    Point center;
    double radius = 0.0;
    friend bool operator==(const FillCircle&, const FillCircle&) = default;
};
struct Ellipse { // values: cx cy rx ry
    PoolRef params;
    friend bool operator==(const Ellipse&, const Ellipse&) = default;
};
struct FillEllipse { // values: cx cy rx ry
    PoolRef params;
    friend bool operator==(const FillEllipse&, const FillEllipse&) = default;
};
struct Arc { // values: cx cy r start end (degrees, counter-clockwise)
    PoolRef params;
    friend bool operator==(const Arc&, const Arc&) = default;
};
struct EllipticalArc { // values: cx cy rx ry start end
    PoolRef params;
    friend bool operator==(const EllipticalArc&, const EllipticalArc&) = default;
};
struct PieSlice { // values: cx cy r start end; a filled circular sector
    PoolRef params;
    friend bool operator==(const PieSlice&, const PieSlice&) = default;
};
struct Sector { // values: cx cy rx ry start end; a filled elliptical sector
    PoolRef params;
    friend bool operator==(const Sector&, const Sector&) = default;
};
struct Bezier { // values: control points x0 y0 … xn yn, n >= 1
    PoolRef points;
    friend bool operator==(const Bezier&, const Bezier&) = default;
};
struct BSpline { // uniform B-spline of order `order` over the control points in values
    std::uint32_t order = 4;
    PoolRef points;
    friend bool operator==(const BSpline&, const BSpline&) = default;
};
struct Hermite { // values: x0 y0 x1 y1 tx0 ty0 tx1 ty1
    PoolRef params;
    friend bool operator==(const Hermite&, const Hermite&) = default;
};
struct Text { // `at` is the top-left of the first 8x8 cell; chars in the segment's text pool
    Point at;
    PoolRef chars;
    friend bool operator==(const Text&, const Text&) = default;
};
struct Mark {
    Point at;
    friend bool operator==(const Mark&, const Mark&) = default;
};
struct FloodFill { // the region of the seed pixel's color, with the fill style
    Point seed;
    friend bool operator==(const FloodFill&, const FloodFill&) = default;
};
struct BoundaryFill { // outward from the seed up to pixels of `border`
    Point seed;
    Color border;
    friend bool operator==(const BoundaryFill&, const BoundaryFill&) = default;
};

} // namespace op

// The order of the alternatives is the in-memory opcode order only; the saved format names
// opcodes by their script command, so this order may change freely.
using Instruction =
    std::variant<op::SetColor, op::SetLineStyle, op::SetLineWidth, op::SetFill,
                 op::SetLineAlgorithm, op::SetTextSize, op::SetTextDirection, op::SetMarker,
                 op::SetPickId, op::Move, op::Line, op::Dot, op::Polyline, op::Polygon, op::Rect,
                 op::Bar, op::Circle, op::FillCircle, op::Ellipse, op::FillEllipse, op::Arc,
                 op::EllipticalArc, op::PieSlice, op::Sector, op::Bezier, op::BSpline, op::Hermite,
                 op::Text, op::Mark, op::FloodFill, op::BoundaryFill>;

static_assert(std::is_trivially_copyable_v<Instruction>, "delete compacts with memmove");
static_assert(sizeof(Instruction) <= 32, "a line instruction costs at most 32 bytes");

// The opcode's name for people (the disassembler): the script command that records it.
std::string_view opcode_name(const Instruction& instruction);

// True for instructions that draw (everything but the Set* attributes).
bool is_primitive(const Instruction& instruction);

} // namespace df
