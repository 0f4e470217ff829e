// Overlays: text boxes and the segment table, drawn through the rasterizers' Canvas.
#include "overlay.hpp"

#include "raster/canvas.hpp"
#include "raster/text.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace df::viewer {

namespace {

// A number as short as it reads well: 1, 0.5, 33.3, -120.
std::string short_number(double value) {
    if (std::abs(value) < 5e-5) {
        value = 0.0; // no "-0" and no 1e-17 from rounding
    }
    return fmt::format("{:.4g}", value);
}

constexpr Color box_color{0xC0000000u}; // black at 75 % opacity
constexpr int box_padding = 4;
constexpr int box_margin = 6;

} // namespace

void draw_text_box(Framebuffer& target, std::span<const std::string> lines, Corner corner,
                   Color color) {
    if (lines.empty() || target.width() <= 0 || target.height() <= 0) {
        return;
    }
    std::size_t longest = 0;
    for (const std::string& line : lines) {
        longest = std::max(longest, raster::text_cell_count(line));
    }
    const int text_width = static_cast<int>(std::min<std::size_t>(longest, 4096) *
                                            static_cast<std::size_t>(raster::font_cell_size));
    const int box_width = text_width + 2 * box_padding;
    const int box_height =
        static_cast<int>(std::min<std::size_t>(lines.size(), 4096)) * overlay_line_height +
        2 * box_padding - 2;
    const bool left = corner == Corner::TopLeft || corner == Corner::BottomLeft;
    const bool top = corner == Corner::TopLeft || corner == Corner::TopRight;
    const int x0 = left ? box_margin : target.width() - box_margin - box_width;
    const int y1 = top ? target.height() - 1 - box_margin : box_margin + box_height - 1;
    const int y0 = y1 - box_height + 1;

    raster::Canvas canvas(target.view());
    for (int y = y0; y <= y1; ++y) {
        canvas.span(y, x0, x0 + box_width - 1, box_color);
    }
    int y_top = y1 - box_padding;
    for (const std::string& line : lines) {
        raster::draw_text(canvas, x0 + box_padding, y_top, line, 1, TextDirection::Horizontal,
                          color);
        y_top -= overlay_line_height;
    }
}

std::string transform_text(const Transform2D& transform) {
    if (transform.is_identity()) {
        return "identity";
    }
    if (const auto d = transform.decompose()) {
        std::string text;
        auto add = [&text](const std::string& part) {
            if (!text.empty()) {
                text += ' ';
            }
            text += part;
        };
        if (std::abs(d->scale_x - 1.0) >= 5e-5 || std::abs(d->scale_y - 1.0) >= 5e-5) {
            add(fmt::format("scale {} {}", short_number(d->scale_x), short_number(d->scale_y)));
        }
        if (std::abs(d->angle_degrees) >= 5e-5) {
            add(fmt::format("rotate {}", short_number(d->angle_degrees)));
        }
        if (std::abs(d->translate_x) >= 5e-5 || std::abs(d->translate_y) >= 5e-5) {
            add(fmt::format("translate {} {}", short_number(d->translate_x),
                            short_number(d->translate_y)));
        }
        if (!text.empty()) {
            return text;
        }
    }
    return fmt::format("matrix {} {} {} {} {} {}", short_number(transform.a()),
                       short_number(transform.b()), short_number(transform.c()),
                       short_number(transform.d()), short_number(transform.e()),
                       short_number(transform.f()));
}

std::vector<std::string> segment_table_lines(const DisplayFile& file, std::size_t max_rows) {
    std::vector<std::string> lines;
    lines.push_back(fmt::format("{:>7} {:>6} {:>5} {:>4} {:>5} {:>3}  {}", "segment", "start",
                                "size", "vis", "prio", "hl", "transform"));
    const auto rows = file.segments();
    std::size_t shown = 0;
    for (const Segment& row : rows) {
        if (shown == max_rows) {
            lines.push_back(fmt::format("... {} more", rows.size() - shown));
            break;
        }
        const SegmentAttributes& a = row.attributes;
        lines.push_back(fmt::format(
            "{:>7} {:>6} {:>5} {:>4} {:>5.2f} {:>3}  {}", row.name, row.start, row.size,
            a.visibility == Visibility::Visible ? "on" : "off", a.priority,
            a.highlighting == Highlighting::On ? "on" : "off", transform_text(a.transform)));
        ++shown;
    }
    return lines;
}

} // namespace df::viewer
