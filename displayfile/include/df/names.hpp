// The words of the script format for attribute values, both ways: what the listing and saving
// print, and what the script parser reads. One table per enum, so the two never disagree.
#pragma once

#include <df/attributes.hpp>
#include <df/color.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace df {

std::string_view line_style_name(LineStyle style);
std::optional<LineStyle> parse_line_style(std::string_view word);

std::string_view fill_style_name(FillStyle style);
std::optional<FillStyle> parse_fill_style(std::string_view word);

std::string_view line_algorithm_name(LineAlgorithm algorithm);
std::optional<LineAlgorithm> parse_line_algorithm(std::string_view word);

std::string_view text_direction_name(TextDirection direction);
std::optional<TextDirection> parse_text_direction(std::string_view word);

std::string_view marker_name(MarkerType type);
std::optional<MarkerType> parse_marker(std::string_view word);

// A BGI name where the color is one of the 16, else #rrggbb (opaque) or #rrggbbaa.
std::string color_name(Color color);
// A BGI name, #rrggbb or #rrggbbaa.
std::optional<Color> parse_color(std::string_view word);
// The value of a hexadecimal digit (0-9, a-f, A-F), for the readers of #rrggbb and \xHH.
std::optional<unsigned> hex_digit_value(char c);

// A double as the shortest text that reads back as the same double ("0.1", "1e+300", "-0").
std::string format_number(double value);

// Text in double quotes with \" and \\ escaped, and control bytes as \n, \t, \r or \xHH (an
// extension of the spec's two escapes, so that any string round-trips through a script).
std::string quote_text(std::string_view text);

} // namespace df
