// A parsed script: one plain Command per line, with its operands already checked and converted
// to the values the DisplayFile API takes. The executor plays them; the frame sequence replays
// them.
#pragma once

#include <df/attributes.hpp>
#include <df/color.hpp>
#include <df/display_file.hpp>
#include <df/keyframes.hpp>
#include <df/script.hpp>
#include <df/view.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace df::script_detail {

enum class CommandKind : std::uint8_t {
    Invalid, // a line that did not parse; `intended` says what it meant to be, if known
    Header,
    // frame and view
    Size,
    Background,
    Window,
    Viewport,
    Clip,
    // segment operations
    Create,
    Close,
    Delete,
    Rename,
    Visible,
    Highlight,
    Priority,
    Detectable,
    Transform,
    NewFrame,
    // attributes
    Color,
    LineStyle,
    LineWidth,
    Fill,
    LineAlgo,
    TextSize,
    TextDir,
    Marker,
    PickId,
    // primitives
    Move,
    Line,
    Point,
    Polyline,
    Polygon,
    Rect,
    Bar,
    Circle,
    FillCircle,
    Ellipse,
    FillEllipse,
    Arc,
    EllArc,
    PieSlice,
    Sector,
    Bezier,
    BSpline,
    Hermite,
    Text,
    Mark,
    FloodFill,
    BoundaryFill,
    // animation
    Frame,
    Fps,
    Key,
    KeyVisible,
    Ease,
    Duration,
};

struct Position {
    int line = 0;
    int column = 0;
};

struct Command {
    CommandKind kind = CommandKind::Invalid;
    CommandKind intended = CommandKind::Invalid; // for Invalid lines
    Position position;
    std::vector<double> numbers; // coordinates, sizes, angles, times in script order
    std::int64_t name = 0;       // segment name, or the integer operand (width, order, id …)
    std::int64_t other = 0;      // rename's new name, size's height
    Color color;
    std::uint8_t choice = 0;   // the enum operand (style, on/off, direction …) as its value
    std::uint64_t pattern = 0; // line or fill pattern
    std::string text;
    std::vector<TransformOp> ops;
};

struct Program {
    std::string file_name;
    std::vector<Command> commands;
    ScriptLimits limits; // a replay runs within the limits the script was loaded with
};

// The script's command words, for the parser and for suggestions.
struct CommandWord {
    std::string_view word;
    CommandKind kind;
};
std::span<const CommandWord> command_words();
std::string_view command_word(CommandKind kind);

// Parses text into commands; every parse error is appended to diagnostics (lines that fail are
// kept as Invalid commands).
Program parse_program(std::string_view text, std::string_view file_name,
                      std::vector<Diagnostic>& diagnostics);

// The length of the valid UTF-8 sequence at s[i], or 0 if the bytes there are not one.
std::size_t utf8_sequence(std::string_view s, std::size_t i);

// Levenshtein distance, and the nearest of candidates to word if it is near enough to be a
// likely typo (empty if none).
std::size_t edit_distance(std::string_view a, std::string_view b);
std::string_view nearest_word(std::string_view word, std::span<const std::string_view> candidates);

} // namespace df::script_detail
