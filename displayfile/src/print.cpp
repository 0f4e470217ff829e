// The segment table printed like the seed's figure, and the instruction listing.
#include <df/names.hpp>
#include <df/print.hpp>

#include <fmt/format.h>

#include <string>

namespace df {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
    using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

std::string numbers(std::span<const double> values) {
    std::string out;
    for (double v : values) {
        if (!out.empty()) {
            out += ' ';
        }
        out += format_number(v);
    }
    return out;
}

std::string point_text(Point p) {
    return format_number(p.x) + " " + format_number(p.y);
}

std::string on_off(bool on) {
    return on ? "ON" : "OFF";
}

} // namespace

std::string format_operands(const SegmentView& view, const Instruction& instruction) {
    return std::visit(
        Overloaded{
            [](const op::SetColor& o) { return color_name(o.color); },
            [](const op::SetLineStyle& o) {
                if (o.style == LineStyle::Pattern) {
                    return fmt::format("pattern 0x{:04X}", o.pattern);
                }
                return std::string(line_style_name(o.style));
            },
            [](const op::SetLineWidth& o) { return fmt::format("{}", o.width); },
            [](const op::SetFill& o) {
                if (o.style == FillStyle::Pattern) {
                    return fmt::format("pattern 0x{:016X} {}", o.pattern, color_name(o.color));
                }
                return fmt::format("{} {}", fill_style_name(o.style), color_name(o.color));
            },
            [](const op::SetLineAlgorithm& o) {
                return std::string(line_algorithm_name(o.algorithm));
            },
            [](const op::SetTextSize& o) { return fmt::format("{}", o.scale); },
            [](const op::SetTextDirection& o) {
                return std::string(text_direction_name(o.direction));
            },
            [](const op::SetMarker& o) { return std::string(marker_name(o.type)); },
            [](const op::SetPickId& o) { return fmt::format("{}", o.id); },
            [](const op::Move& o) { return point_text(o.to); },
            [](const op::Line& o) { return point_text(o.to); },
            [](const op::Dot& o) { return point_text(o.at); },
            [&](const op::Polyline& o) { return numbers(view[o.points]); },
            [&](const op::Polygon& o) { return numbers(view[o.points]); },
            [&](const op::Rect& o) { return numbers(view[o.corners]); },
            [&](const op::Bar& o) { return numbers(view[o.corners]); },
            [](const op::Circle& o) {
                return point_text(o.center) + " " + format_number(o.radius);
            },
            [](const op::FillCircle& o) {
                return point_text(o.center) + " " + format_number(o.radius);
            },
            [&](const op::Ellipse& o) { return numbers(view[o.params]); },
            [&](const op::FillEllipse& o) { return numbers(view[o.params]); },
            [&](const op::Arc& o) { return numbers(view[o.params]); },
            [&](const op::EllipticalArc& o) { return numbers(view[o.params]); },
            [&](const op::PieSlice& o) { return numbers(view[o.params]); },
            [&](const op::Sector& o) { return numbers(view[o.params]); },
            [&](const op::Bezier& o) { return numbers(view[o.points]); },
            [&](const op::BSpline& o) {
                return fmt::format("{} {}", o.order, numbers(view[o.points]));
            },
            [&](const op::Hermite& o) { return numbers(view[o.params]); },
            [&](const op::Text& o) {
                return point_text(o.at) + " " + quote_text(view.chars(o.chars));
            },
            [](const op::Mark& o) { return point_text(o.at); },
            [](const op::FloodFill& o) { return point_text(o.seed); },
            [](const op::BoundaryFill& o) {
                return point_text(o.seed) + " " + color_name(o.border);
            },
        },
        instruction);
}

std::string format_segment_table(const DisplayFile& display_file) {
    std::string out = fmt::format(
        "{:>12}  {:>13}  {:>12}  {:<10}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}  {:>8}  {:<9}  "
        "{:<10}\n",
        "Segment name", "Segment start", "Segment size", "Visibility", "Scale x", "Scale y",
        "Angle", "Trans x", "Trans y", "Priority", "Highlight", "Detectable");
    for (const Segment& row : display_file.segments()) {
        const SegmentAttributes& a = row.attributes;
        std::string name =
            row.name == unnamed_segment ? "0 (unnamed)" : fmt::format("{}", row.name);
        if (display_file.open_segment() == row.name) {
            name += " *";
        }
        std::string transform;
        if (const auto d = a.transform.decompose()) {
            transform = fmt::format("{:>8.4g}  {:>8.4g}  {:>8.4g}  {:>8.4g}  {:>8.4g}", d->scale_x,
                                    d->scale_y, d->angle_degrees, d->translate_x, d->translate_y);
        } else {
            const Transform2D& t = a.transform;
            transform =
                fmt::format("{:<48}", fmt::format("matrix {:.4g} {:.4g} {:.4g} {:.4g} "
                                                  "{:.4g} {:.4g}",
                                                  t.a(), t.b(), t.c(), t.d(), t.e(), t.f()));
        }
        out += fmt::format("{:>12}  {:>13}  {:>12}  {:<10}  {}  {:>8.4g}  {:<9}  {:<10}\n", name,
                           row.start, row.size, on_off(a.visibility == Visibility::Visible),
                           transform, a.priority, on_off(a.highlighting == Highlighting::On),
                           on_off(a.detectability == Detectability::Detectable));
    }
    out += fmt::format("free index: {}{}\n", display_file.free_index(),
                       display_file.open_segment() ? fmt::format("   (* open segment)")
                                                   : std::string());
    return out;
}

std::string format_listing(const DisplayFile& display_file, SegmentName name) {
    const SegmentView view = display_file.view(name);
    std::string out = fmt::format("segment {} (start {}, size {})\n", name, view.segment->start,
                                  view.segment->size);
    std::size_t index = view.segment->start;
    for (const Instruction& instruction : view.instructions) {
        out += fmt::format("{:>8}  {:<12} {}\n", index++, opcode_name(instruction),
                           format_operands(view, instruction));
    }
    return out;
}

} // namespace df
