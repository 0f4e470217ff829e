// Opcode names for people and the primitive/attribute split.
#include <df/instruction.hpp>

namespace df {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

} // namespace

std::string_view opcode_name(const Instruction& instruction) {
    return std::visit(Overloaded{
                          [](const op::SetColor&) { return "color"; },
                          [](const op::SetLineStyle&) { return "linestyle"; },
                          [](const op::SetLineWidth&) { return "linewidth"; },
                          [](const op::SetFill&) { return "fill"; },
                          [](const op::SetLineAlgorithm&) { return "linealgo"; },
                          [](const op::SetTextSize&) { return "textsize"; },
                          [](const op::SetTextDirection&) { return "textdir"; },
                          [](const op::SetMarker&) { return "marker"; },
                          [](const op::SetPickId&) { return "pickid"; },
                          [](const op::Move&) { return "move"; },
                          [](const op::Line&) { return "line"; },
                          [](const op::Dot&) { return "point"; },
                          [](const op::Polyline&) { return "polyline"; },
                          [](const op::Polygon&) { return "polygon"; },
                          [](const op::Rect&) { return "rect"; },
                          [](const op::Bar&) { return "bar"; },
                          [](const op::Circle&) { return "circle"; },
                          [](const op::FillCircle&) { return "fillcircle"; },
                          [](const op::Ellipse&) { return "ellipse"; },
                          [](const op::FillEllipse&) { return "fillellipse"; },
                          [](const op::Arc&) { return "arc"; },
                          [](const op::EllipticalArc&) { return "ellarc"; },
                          [](const op::PieSlice&) { return "pieslice"; },
                          [](const op::Sector&) { return "sector"; },
                          [](const op::Bezier&) { return "bezier"; },
                          [](const op::BSpline&) { return "bspline"; },
                          [](const op::Hermite&) { return "hermite"; },
                          [](const op::Text&) { return "text"; },
                          [](const op::Mark&) { return "mark"; },
                          [](const op::FloodFill&) { return "floodfill"; },
                          [](const op::BoundaryFill&) { return "boundaryfill"; },
                      },
                      instruction);
}

bool is_primitive(const Instruction& instruction) {
    return instruction.index() >= Instruction(op::Move{}).index();
}

} // namespace df
