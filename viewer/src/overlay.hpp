// Overlays drawn over the rendered picture with the built-in 8x8 font: boxes of text lines
// (stats, help, status) and the live segment table.
#pragma once

#include <df/color.hpp>
#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/transform.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace df::viewer {

enum class Corner : unsigned char { TopLeft, TopRight, BottomLeft, BottomRight };

// Height of one text line in pixels (an 8-pixel cell and 2 pixels of leading).
inline constexpr int overlay_line_height = 10;

// Lines of text on a translucent dark box in a corner of the target, clipped to it.
void draw_text_box(Framebuffer& target, std::span<const std::string> lines, Corner corner,
                   Color color);

// "identity", "scale 2 2 rotate 30 translate 10 0" (Harrington's form), or "matrix a b c d e f".
std::string transform_text(const Transform2D& transform);

// The segment table as text lines: a heading and one row per segment (name, start, size,
// visible, priority, highlighted, transform), at most max_rows rows and a "… more" line.
std::vector<std::string> segment_table_lines(const DisplayFile& file, std::size_t max_rows);

} // namespace df::viewer
