// The script's lexer and parser: UTF-8 lines of tokens (words, quoted strings, # comments) into
// checked Commands, with one diagnostic per line that does not parse.
#include "program.hpp"

#include <df/names.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

namespace df::script_detail {

namespace {

constexpr std::array<CommandWord, 53> words{{
    {"dfs", CommandKind::Header},
    {"size", CommandKind::Size},
    {"background", CommandKind::Background},
    {"window", CommandKind::Window},
    {"viewport", CommandKind::Viewport},
    {"clip", CommandKind::Clip},
    {"create", CommandKind::Create},
    {"close", CommandKind::Close},
    {"delete", CommandKind::Delete},
    {"rename", CommandKind::Rename},
    {"visible", CommandKind::Visible},
    {"highlight", CommandKind::Highlight},
    {"priority", CommandKind::Priority},
    {"detectable", CommandKind::Detectable},
    {"transform", CommandKind::Transform},
    {"newframe", CommandKind::NewFrame},
    {"color", CommandKind::Color},
    {"linestyle", CommandKind::LineStyle},
    {"linewidth", CommandKind::LineWidth},
    {"fill", CommandKind::Fill},
    {"linealgo", CommandKind::LineAlgo},
    {"textsize", CommandKind::TextSize},
    {"textdir", CommandKind::TextDir},
    {"marker", CommandKind::Marker},
    {"pickid", CommandKind::PickId},
    {"move", CommandKind::Move},
    {"line", CommandKind::Line},
    {"point", CommandKind::Point},
    {"polyline", CommandKind::Polyline},
    {"polygon", CommandKind::Polygon},
    {"rect", CommandKind::Rect},
    {"bar", CommandKind::Bar},
    {"circle", CommandKind::Circle},
    {"fillcircle", CommandKind::FillCircle},
    {"ellipse", CommandKind::Ellipse},
    {"fillellipse", CommandKind::FillEllipse},
    {"arc", CommandKind::Arc},
    {"ellarc", CommandKind::EllArc},
    {"pieslice", CommandKind::PieSlice},
    {"sector", CommandKind::Sector},
    {"bezier", CommandKind::Bezier},
    {"bspline", CommandKind::BSpline},
    {"hermite", CommandKind::Hermite},
    {"text", CommandKind::Text},
    {"mark", CommandKind::Mark},
    {"floodfill", CommandKind::FloodFill},
    {"boundaryfill", CommandKind::BoundaryFill},
    {"frame", CommandKind::Frame},
    {"fps", CommandKind::Fps},
    {"key", CommandKind::Key},
    {"keyvisible", CommandKind::KeyVisible},
    {"ease", CommandKind::Ease},
    {"duration", CommandKind::Duration},
}};

constexpr int max_frame_side = max_frame_dimension; // what render(…, Framebuffer&) allocates

} // namespace

// ---- UTF-8 and columns ----------------------------------------------------------------------

// The length of the valid UTF-8 sequence at s[i], or 0 if it is not one (overlong forms,
// surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) {
        return static_cast<unsigned char>(s[k]);
    };
    const unsigned char c = byte(i);
    if (c < 0x80) {
        return 1;
    }
    std::size_t n = 0;
    unsigned lo = 0x80;
    unsigned hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        lo = c == 0xE0 ? 0xA0 : 0x80;
        hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        lo = c == 0xF0 ? 0x90 : 0x80;
        hi = c == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (i + n > s.size()) {
        return 0;
    }
    if (byte(i + 1) < lo || byte(i + 1) > hi) {
        return 0;
    }
    for (std::size_t k = 2; k < n; ++k) {
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) {
            return 0;
        }
    }
    return n;
}

namespace {

bool is_continuation(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// ---- tokens ---------------------------------------------------------------------------------

struct ParseFailure {
    int column = 0;
    std::string message;
};

enum class TokenKind : std::uint8_t { Word, String };

struct Token {
    TokenKind kind = TokenKind::Word;
    std::string text; // a string's decoded contents
    int column = 0;
};

struct LexedLine {
    std::vector<Token> tokens;
    int end_column = 1; // the column just after the last token
    // The first word of a comment on the line, and its column, for "found the comment '#12345'".
    std::string comment_word;
    int comment_column = 0;
};

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

// "#rrggbb" or "#rrggbbaa" followed by a blank or the end of the line.
bool is_color_literal(std::string_view line, std::size_t i) {
    std::size_t n = 0;
    while (i + 1 + n < line.size() && hex_digit_value(line[i + 1 + n])) {
        ++n;
    }
    const std::size_t after = i + 1 + n;
    return (n == 6 || n == 8) && (after == line.size() || is_blank(line[after]));
}

class Lexer {
public:
    explicit Lexer(std::string_view line) : line_(line) {}

    LexedLine run() {
        LexedLine out;
        while (true) {
            while (i_ < line_.size() && is_blank(line_[i_])) {
                advance();
            }
            if (i_ >= line_.size()) {
                break;
            }
            const char c = line_[i_];
            // A '#' that starts a token begins a comment, except a color after the command.
            if (c == '#' && !(!out.tokens.empty() && is_color_literal(line_, i_))) {
                std::size_t end = i_;
                while (end < line_.size() && !is_blank(line_[end])) {
                    ++end;
                }
                out.comment_word = std::string(line_.substr(i_, end - i_));
                out.comment_column = column_;
                break;
            }
            if (c == '"') {
                out.tokens.push_back(string_token());
            } else {
                out.tokens.push_back(word_token());
            }
            out.end_column = column_;
        }
        return out;
    }

private:
    void advance() {
        ++i_;
        if (i_ >= line_.size() || !is_continuation(line_[i_])) {
            ++column_;
        }
    }

    Token word_token() {
        Token token{TokenKind::Word, {}, column_};
        const std::size_t start = i_;
        // The first character may be the '#' of a color; after it a '#' begins a comment.
        advance();
        while (i_ < line_.size() && !is_blank(line_[i_]) && line_[i_] != '#') {
            if (line_[i_] == '"') {
                throw ParseFailure{column_, "unexpected '\"' inside a word (a string needs a "
                                            "space before it)"};
            }
            advance();
        }
        token.text = std::string(line_.substr(start, i_ - start));
        return token;
    }

    Token string_token() {
        Token token{TokenKind::String, {}, column_};
        advance(); // the opening quote
        while (true) {
            if (i_ >= line_.size()) {
                throw ParseFailure{token.column, "unterminated string"};
            }
            const char c = line_[i_];
            if (c == '"') {
                advance();
                break;
            }
            if (c != '\\') {
                token.text += c;
                advance();
                continue;
            }
            const int escape_column = column_;
            advance();
            if (i_ >= line_.size()) {
                throw ParseFailure{token.column, "unterminated string"};
            }
            const char e = line_[i_];
            switch (e) {
            case '"':
            case '\\':
                token.text += e;
                break;
            case 'n':
                token.text += '\n';
                break;
            case 't':
                token.text += '\t';
                break;
            case 'r':
                token.text += '\r';
                break;
            case 'x': {
                const auto h =
                    i_ + 1 < line_.size() ? hex_digit_value(line_[i_ + 1]) : std::nullopt;
                const auto l =
                    i_ + 2 < line_.size() ? hex_digit_value(line_[i_ + 2]) : std::nullopt;
                if (!h || !l) {
                    throw ParseFailure{escape_column,
                                       "expected two hex digits after '\\x' in a string"};
                }
                token.text += static_cast<char>(*h * 16 + *l);
                advance();
                advance();
                break;
            }
            default: {
                std::size_t n = utf8_sequence(line_, i_);
                throw ParseFailure{escape_column,
                                   fmt::format("unknown escape '\\{}' in a string (the escapes "
                                               "are \\\" \\\\ \\n \\t \\r \\xHH)",
                                               line_.substr(i_, n == 0 ? 1 : n))};
            }
            }
            advance();
        }
        if (i_ < line_.size() && !is_blank(line_[i_]) && line_[i_] != '#') {
            throw ParseFailure{column_, "expected a space after the closing '\"'"};
        }
        return token;
    }

    std::string_view line_;
    std::size_t i_ = 0;
    int column_ = 1;
};

// ---- numbers --------------------------------------------------------------------------------

enum class NumberStatus : std::uint8_t { Ok, NotANumber, OutOfRange };

// A decimal number: optional sign, digits with an optional fraction, optional exponent.
NumberStatus parse_decimal(std::string_view s, double& value) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        ++i;
    }
    std::size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
        ++i;
        ++digits;
    }
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
            ++i;
            ++digits;
        }
    }
    if (digits == 0) {
        return NumberStatus::NotANumber;
    }
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
            ++i;
        }
        std::size_t exponent_digits = 0;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
            ++i;
            ++exponent_digits;
        }
        if (exponent_digits == 0) {
            return NumberStatus::NotANumber;
        }
    }
    if (i != s.size()) {
        return NumberStatus::NotANumber;
    }
    // from_chars takes no '+'; it does take '-'.
    const std::size_t from = s[0] == '+' ? 1 : 0;
    const auto result = std::from_chars(s.data() + from, s.data() + s.size(), value);
    if (result.ec == std::errc::result_out_of_range) {
        // Underflow to a subnormal or zero is fine; only overflow is out of range.
        std::string copy(s);
        const double approximate = std::strtod(copy.c_str(), nullptr);
        if (std::isinf(approximate)) {
            return NumberStatus::OutOfRange;
        }
        value = approximate;
        return NumberStatus::Ok;
    }
    if (result.ec != std::errc{} || result.ptr != s.data() + s.size()) {
        return NumberStatus::NotANumber;
    }
    return NumberStatus::Ok;
}

// An integer literal; saturates at the limits of int64.
bool parse_integer(std::string_view s, std::int64_t& value) {
    std::size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        negative = s[i] == '-';
        ++i;
    }
    if (i == s.size()) {
        return false;
    }
    constexpr std::uint64_t limit = std::uint64_t{1} << 63; // |INT64_MIN|
    std::uint64_t magnitude = 0;
    for (; i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') {
            return false;
        }
        const auto digit = static_cast<std::uint64_t>(s[i] - '0');
        magnitude = magnitude > (limit - digit) / 10 ? limit : magnitude * 10 + digit;
    }
    if (negative) {
        value = magnitude >= limit ? std::numeric_limits<std::int64_t>::min()
                                   : -static_cast<std::int64_t>(magnitude);
    } else {
        value = magnitude >= limit ? std::numeric_limits<std::int64_t>::max()
                                   : static_cast<std::int64_t>(magnitude);
    }
    return true;
}

// 0x followed by 1 to max_digits hex digits.
std::optional<std::uint64_t> parse_hex(std::string_view s, std::size_t max_digits) {
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        s.remove_prefix(2);
    } else {
        return std::nullopt;
    }
    if (s.empty() || s.size() > max_digits) {
        return std::nullopt;
    }
    std::uint64_t value = 0;
    for (char c : s) {
        const auto d = hex_digit_value(c);
        if (!d) {
            return std::nullopt;
        }
        value = (value << 4) | *d;
    }
    return value;
}

std::string suggestion(std::string_view word, std::span<const std::string_view> candidates) {
    const std::string_view near = nearest_word(word, candidates);
    if (near.empty()) {
        return {};
    }
    return fmt::format("; did you mean '{}'?", near);
}

constexpr std::array<std::string_view, 16> color_words{
    "black",    "blue",         "green",    "cyan",      "red",        "magenta",
    "brown",    "lightgray",    "darkgray", "lightblue", "lightgreen", "lightcyan",
    "lightred", "lightmagenta", "yellow",   "white"};
constexpr std::array<std::string_view, 5> line_style_words{"solid", "dotted", "dashed", "center",
                                                           "pattern"};
constexpr std::array<std::string_view, 14> fill_style_words{
    "hollow",    "empty", "solid",  "line",       "ltslash", "slash",    "bkslash",
    "ltbkslash", "hatch", "xhatch", "interleave", "widedot", "closedot", "pattern"};
constexpr std::array<std::string_view, 2> line_algorithm_words{"bresenham", "dda"};
constexpr std::array<std::string_view, 2> text_direction_words{"horizontal", "vertical"};
constexpr std::array<std::string_view, 5> marker_words{"dot", "plus", "star", "circle", "cross"};
constexpr std::array<std::string_view, 2> ease_words{"linear", "inout"};
constexpr std::array<std::string_view, 2> on_off_words{"on", "off"};
constexpr std::array<std::string_view, 7> transform_words{
    "identity", "translate", "scale", "rotate", "reflect", "shear", "matrix"};
constexpr std::array<std::string_view, 5> reflect_words{"x", "y", "origin", "diagonal", "line"};

// The operands of one command line.
class Operands {
public:
    Operands(const LexedLine& line, std::string_view command)
        : tokens_(line.tokens), end_column_(line.end_column), command_(command),
          comment_word_(line.comment_word), comment_column_(line.comment_column) {}

    bool at_end() const { return next_ >= tokens_.size(); }
    int column() const { return at_end() ? end_column_ : tokens_[next_].column; }
    const Token* peek() const { return at_end() ? nullptr : &tokens_[next_]; }

    [[noreturn]] void fail(const std::string& message) const {
        throw ParseFailure{column(), message};
    }

    // "expected X" at the end of the line, "expected X, found 'y'" at a wrong token.
    [[noreturn]] void expected(std::string_view what, std::string_view hint = {}) const {
        if (at_end()) {
            fail(fmt::format("expected {}", what));
        }
        fail(fmt::format("expected {}, found {}{}", what, shown(tokens_[next_]), hint));
    }

    static std::string shown(const Token& token) {
        return token.kind == TokenKind::String ? "a string" : fmt::format("'{}'", token.text);
    }

    std::string_view word() const {
        const Token* token = peek();
        return token && token->kind == TokenKind::Word ? std::string_view(token->text)
                                                       : std::string_view();
    }

    double number() {
        const Token* token = peek();
        double value = 0.0;
        if (!token || token->kind != TokenKind::Word) {
            expected("a number");
        }
        switch (parse_decimal(token->text, value)) {
        case NumberStatus::Ok:
            break;
        case NumberStatus::NotANumber:
            expected("a number");
        case NumberStatus::OutOfRange:
            fail(fmt::format("number '{}' is out of range", token->text));
        }
        ++next_;
        return value;
    }

    Point point() {
        const double x = number();
        const double y = number();
        return {x, y};
    }

    void numbers(std::vector<double>& out, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) {
            out.push_back(number());
        }
    }

    // All the remaining operands, as x y pairs.
    void coordinates(std::vector<double>& out) {
        const int first = column();
        while (!at_end()) {
            out.push_back(number());
        }
        if (out.size() % 2 != 0) {
            throw ParseFailure{first, fmt::format("{} has an odd number of coordinates: each "
                                                  "point needs an x and a y",
                                                  command_)};
        }
    }

    std::int64_t integer(std::string_view what) {
        const Token* token = peek();
        std::int64_t value = 0;
        if (!token || token->kind != TokenKind::Word || !parse_integer(token->text, value)) {
            expected(what);
        }
        ++next_;
        return value;
    }

    // An integer in [low, high], else `message` (with the token shown).
    std::int64_t bounded_integer(std::int64_t low, std::int64_t high, std::string_view message) {
        const Token* token = peek();
        std::int64_t value = 0;
        if (!token || token->kind != TokenKind::Word || !parse_integer(token->text, value) ||
            value < low || value > high) {
            if (!token) {
                fail(std::string(message));
            }
            fail(fmt::format("{}, found {}", message, shown(*token)));
        }
        ++next_;
        return value;
    }

    std::int64_t segment_name() {
        // Out-of-range integers saturate, so the API reports them as not a valid name.
        return integer("a segment name (an integer)");
    }

    template <class Enum>
    Enum choice(std::optional<Enum> (*parse)(std::string_view),
                std::span<const std::string_view> candidates, std::string_view what) {
        const std::string_view w = word();
        if (w.empty()) {
            expected(what);
        }
        const auto value = parse(w);
        if (!value) {
            expected(what, suggestion(w, candidates));
        }
        ++next_;
        return *value;
    }

    Color color() {
        const std::string_view w = word();
        if (at_end() && comment_word_.size() > 1 && hex_digit_value(comment_word_[1])) {
            // "#12345": not a color, so the lexer took it for a comment.
            throw ParseFailure{comment_column_,
                               fmt::format("expected a color, found the comment '{}' (a color "
                                           "is #rrggbb or #rrggbbaa; any other '#' starts a "
                                           "comment)",
                                           comment_word_)};
        }
        if (w.empty()) {
            expected("a color");
        }
        const auto value = parse_color(w);
        if (!value) {
            expected("a color", w.starts_with('#') ? "" : suggestion(w, color_words));
        }
        ++next_;
        return *value;
    }

    bool on_off() {
        return choice<bool>(
            [](std::string_view w) -> std::optional<bool> {
                if (w == "on") {
                    return true;
                }
                if (w == "off") {
                    return false;
                }
                return std::nullopt;
            },
            on_off_words, "'on' or 'off'");
    }

    std::uint64_t hex(std::size_t max_digits, std::string_view what) {
        const std::string_view w = word();
        const auto value = w.empty() ? std::nullopt : parse_hex(w, max_digits);
        if (!value) {
            expected(what);
        }
        ++next_;
        return *value;
    }

    std::string string() {
        const Token* token = peek();
        if (!token || token->kind != TokenKind::String) {
            expected("a string in double quotes");
        }
        ++next_;
        return token->text;
    }

    bool accept(std::string_view w) {
        if (!at_end() && tokens_[next_].kind == TokenKind::Word && tokens_[next_].text == w) {
            ++next_;
            return true;
        }
        return false;
    }

    void end() const {
        if (!at_end()) {
            fail(fmt::format("unexpected {} at the end of the {} command", shown(tokens_[next_]),
                             command_));
        }
    }

    // Transformation ops up to the end of the line (an optional "then" between two).
    std::vector<TransformOp> ops() {
        std::vector<TransformOp> out;
        while (!at_end()) {
            if (!out.empty() && accept("then") && at_end()) {
                expected("a transformation after 'then'");
            }
            out.push_back(op());
        }
        if (out.empty()) {
            expected("a transformation (identity, translate, scale, rotate, reflect, shear, "
                     "matrix)");
        }
        return out;
    }

private:
    TransformOp op() {
        const std::string_view w = word();
        const int op_column = column();
        if (w.empty()) {
            expected("a transformation");
        }
        ++next_;
        if (w == "identity") {
            return TransformOp::identity();
        }
        if (w == "translate") {
            const double tx = number();
            const double ty = number();
            return TransformOp::translate(tx, ty);
        }
        if (w == "scale") {
            const double sx = number();
            const double sy = number();
            const Point about = accept("about") ? point() : Point{};
            return TransformOp::scale(sx, sy, about);
        }
        if (w == "rotate") {
            const double degrees = number();
            const Point about = accept("about") ? point() : Point{};
            return TransformOp::rotate(degrees, about);
        }
        if (w == "shear") {
            const double shx = number();
            const double shy = number();
            const Point ref = accept("ref") ? point() : Point{};
            return TransformOp::shear(shx, shy, ref);
        }
        if (w == "matrix") {
            std::array<double, 6> v{};
            for (double& x : v) {
                x = number();
            }
            return TransformOp::matrix(v[0], v[1], v[2], v[3], v[4], v[5]);
        }
        if (w == "reflect") {
            const std::string_view about = word();
            const auto reflect_hint = [&] {
                return suggestion(about, reflect_words);
            };
            if (about == "x") {
                ++next_;
                return TransformOp::reflect_x();
            }
            if (about == "y") {
                ++next_;
                return TransformOp::reflect_y();
            }
            if (about == "origin") {
                ++next_;
                return TransformOp::reflect_origin();
            }
            if (about == "diagonal") {
                ++next_;
                return TransformOp::reflect_diagonal();
            }
            if (about == "line") {
                ++next_;
                const double a = number();
                const double b = number();
                const double c = number();
                if (!Transform2D::reflect_line(a, b, c)) {
                    throw ParseFailure{op_column, "reflect line needs A and B not both zero"};
                }
                return TransformOp::reflect_line(a, b, c);
            }
            expected("x, y, origin, diagonal or line after reflect",
                     about.empty() ? "" : reflect_hint());
        }
        --next_;
        fail(fmt::format("unknown transformation '{}'{}", w, suggestion(w, transform_words)));
    }

    const std::vector<Token>& tokens_;
    std::size_t next_ = 1; // token 0 is the command word
    int end_column_;
    std::string_view command_;
    std::string_view comment_word_;
    int comment_column_;
};

std::optional<CommandKind> find_command(std::string_view word) {
    for (const CommandWord& w : words) {
        if (w.word == word) {
            return w.kind;
        }
    }
    return std::nullopt;
}

std::vector<std::string_view> all_command_words() {
    std::vector<std::string_view> out;
    for (const CommandWord& w : words) {
        out.push_back(w.word);
    }
    return out;
}

const std::string_view fill_expected =
    "a fill style (hollow, empty, solid, line, ltslash, slash, bkslash, ltbkslash, hatch, "
    "xhatch, interleave, widedot, closedot, pattern HEX8x8)";

// The operands of a command whose word has been recognised.
void parse_operands(Command& c, Operands& in) {
    using K = CommandKind;
    switch (c.kind) {
    case K::Invalid:
    case K::Header:
        break;
    case K::Size:
        c.name = in.bounded_integer(1, max_frame_side,
                                    "size must be between 1 and 16384 pixels each way");
        c.other = in.bounded_integer(1, max_frame_side,
                                     "size must be between 1 and 16384 pixels each way");
        break;
    case K::Background:
    case K::Color:
        c.color = in.color();
        break;
    case K::Window:
    case K::Viewport: {
        const int column = in.column();
        in.numbers(c.numbers, 4);
        if (c.numbers[0] == c.numbers[2] || c.numbers[1] == c.numbers[3]) {
            throw ParseFailure{column, fmt::format("{} must have a non-zero width and height",
                                                   command_word(c.kind))};
        }
        break;
    }
    case K::Clip:
        c.choice = in.on_off() ? 1 : 0;
        break;
    case K::Create:
    case K::Delete:
        c.name = in.segment_name();
        break;
    case K::Close:
    case K::NewFrame:
    case K::Frame:
        break;
    case K::Rename:
        c.name = in.segment_name();
        c.other = in.segment_name();
        break;
    case K::Visible:
    case K::Highlight:
    case K::Detectable:
        c.name = in.segment_name();
        c.choice = in.on_off() ? 1 : 0;
        break;
    case K::Priority:
        c.name = in.segment_name();
        c.numbers.push_back(in.number());
        break;
    case K::Transform:
        c.name = in.segment_name();
        c.ops = in.ops();
        break;
    case K::LineStyle: {
        const auto style =
            in.choice<df::LineStyle>(&parse_line_style, line_style_words,
                                     "a line style (solid, dotted, dashed, center, pattern HEX16)");
        c.choice = static_cast<std::uint8_t>(style);
        c.pattern = 0xFFFF;
        if (style == df::LineStyle::Pattern) {
            c.pattern = in.hex(4, "a 16-bit hex mask such as 0xF0F0");
        }
        break;
    }
    case K::LineWidth:
        c.name = in.bounded_integer(1, std::numeric_limits<std::uint32_t>::max(),
                                    "linewidth must be an integer of at least 1");
        break;
    case K::TextSize:
        c.name = in.bounded_integer(1, std::numeric_limits<std::uint32_t>::max(),
                                    "textsize must be an integer of at least 1");
        break;
    case K::Fill: {
        const auto style = in.choice<FillStyle>(&parse_fill_style, fill_style_words, fill_expected);
        c.choice = static_cast<std::uint8_t>(style);
        if (style == FillStyle::Pattern) {
            c.pattern = in.hex(16, "an 8x8 pattern of up to 16 hex digits such as "
                                   "0xAA55AA55AA55AA55");
        }
        c.color = in.color();
        break;
    }
    case K::LineAlgo:
        c.choice = static_cast<std::uint8_t>(in.choice<LineAlgorithm>(
            &parse_line_algorithm, line_algorithm_words, "a line algorithm (bresenham or dda)"));
        break;
    case K::TextDir:
        c.choice = static_cast<std::uint8_t>(in.choice<TextDirection>(
            &parse_text_direction, text_direction_words, "horizontal or vertical"));
        break;
    case K::Marker:
        c.choice = static_cast<std::uint8_t>(in.choice<MarkerType>(
            &parse_marker, marker_words, "a marker (dot, plus, star, circle, cross)"));
        break;
    case K::PickId:
        c.name = in.bounded_integer(std::numeric_limits<std::int32_t>::min(),
                                    std::numeric_limits<std::int32_t>::max(),
                                    "pickid must be an integer between -2147483648 and "
                                    "2147483647");
        break;
    case K::Move:
    case K::Line:
    case K::Point:
    case K::Mark:
    case K::FloodFill:
        in.numbers(c.numbers, 2);
        break;
    case K::BoundaryFill:
        in.numbers(c.numbers, 2);
        c.color = in.color();
        break;
    case K::Polyline:
    case K::Polygon:
    case K::Bezier:
        in.coordinates(c.numbers);
        break;
    case K::BSpline:
        c.name = in.bounded_integer(0, std::numeric_limits<std::uint32_t>::max(),
                                    "expected the order of the B-spline (an integer)");
        in.coordinates(c.numbers);
        break;
    case K::Rect:
    case K::Bar:
    case K::Ellipse:
    case K::FillEllipse:
        in.numbers(c.numbers, 4);
        break;
    case K::Circle:
    case K::FillCircle:
        in.numbers(c.numbers, 3);
        break;
    case K::Arc:
    case K::PieSlice:
        in.numbers(c.numbers, 5);
        break;
    case K::EllArc:
    case K::Sector:
        in.numbers(c.numbers, 6);
        break;
    case K::Hermite:
        in.numbers(c.numbers, 8);
        break;
    case K::Text:
        in.numbers(c.numbers, 2);
        c.text = in.string();
        break;
    case K::Fps: {
        const int column = in.column();
        const double fps = in.number();
        if (!(fps > 0.0) || fps > 1000.0) {
            throw ParseFailure{column, "fps must be a number greater than 0 and at most 1000"};
        }
        c.numbers.push_back(fps);
        break;
    }
    case K::Duration: {
        const int column = in.column();
        const double duration = in.number();
        if (duration < 0.0) {
            throw ParseFailure{column, "duration must not be negative"};
        }
        c.numbers.push_back(duration);
        break;
    }
    case K::Ease:
        c.choice = static_cast<std::uint8_t>(
            in.choice<df::Ease>(&parse_ease, ease_words, "'linear' or 'inout'"));
        break;
    case K::Key: {
        c.name = in.segment_name();
        const int column = in.column();
        c.numbers.push_back(in.number());
        if (c.numbers[0] < 0.0) {
            throw ParseFailure{column, "keyframe time must not be negative"};
        }
        c.ops = in.ops();
        break;
    }
    case K::KeyVisible: {
        c.name = in.segment_name();
        const int column = in.column();
        c.numbers.push_back(in.number());
        if (c.numbers[0] < 0.0) {
            throw ParseFailure{column, "keyframe time must not be negative"};
        }
        c.choice = in.on_off() ? 1 : 0;
        break;
    }
    }
    in.end();
}

} // namespace

std::span<const CommandWord> command_words() {
    return words;
}

std::string_view command_word(CommandKind kind) {
    for (const CommandWord& w : words) {
        if (w.kind == kind) {
            return w.word;
        }
    }
    return "?";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string_view nearest_word(std::string_view word, std::span<const std::string_view> candidates) {
    // Up to 1 edit for words of 3 letters or fewer, 2 for longer ones, and never a rewrite of
    // most of the word.
    const std::size_t allowed = word.size() <= 3 ? 1 : 2;
    std::string_view best;
    std::size_t best_distance = allowed + 1;
    for (std::string_view candidate : candidates) {
        const std::size_t d = edit_distance(word, candidate);
        // On a tie, a candidate the word begins ("of" for "off") is the likelier typo.
        const bool better =
            d < best_distance || (d == best_distance && !best.empty() &&
                                  candidate.starts_with(word) && !best.starts_with(word));
        if (better && d < candidate.size()) {
            best = candidate;
            best_distance = d;
        }
    }
    return best;
}

namespace {

// A message quoting the script's own bytes with its control bytes (NUL, ESC, …) as \xHH, so
// that printing a diagnostic cannot drive the terminal.
std::string printable(std::string_view message) {
    std::string out;
    out.reserve(message.size());
    for (const char c : message) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7F) {
            out += fmt::format("\\x{:02X}", byte);
        } else {
            out += c;
        }
    }
    return out;
}

} // namespace

Program parse_program(std::string_view text, std::string_view file_name,
                      std::vector<Diagnostic>& diagnostics) {
    Program program;
    program.file_name = std::string(file_name);
    const auto report = [&](int line, int column, const std::string& message) {
        diagnostics.push_back(Diagnostic{program.file_name, line, column, printable(message)});
    };
    if (text.starts_with("\xEF\xBB\xBF")) {
        text.remove_prefix(3); // a UTF-8 byte order mark
    }
    const std::vector<std::string_view> names = all_command_words();
    bool header_seen = false;
    bool first_command = true;
    int line_number = 0;
    std::size_t position = 0;
    while (position < text.size() && diagnostics.size() <= max_diagnostics) {
        std::size_t end = text.find('\n', position);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        std::string_view line = text.substr(position, end - position);
        position = end + 1;
        ++line_number;
        if (line.ends_with('\r')) {
            line.remove_suffix(1);
        }
        // Invalid UTF-8 is reported once for the line, which is then skipped.
        bool valid = true;
        int column = 1;
        for (std::size_t i = 0; i < line.size();) {
            const std::size_t n = utf8_sequence(line, i);
            if (n == 0) {
                report(line_number, column, "invalid UTF-8");
                valid = false;
                break;
            }
            i += n;
            ++column;
        }
        if (!valid) {
            continue;
        }
        LexedLine lexed;
        try {
            lexed = Lexer(line).run();
        } catch (const ParseFailure& failure) {
            report(line_number, failure.column, failure.message);
            first_command = false;
            header_seen = true; // don't also report a missing header for a broken first line
            continue;
        }
        if (lexed.tokens.empty()) {
            continue;
        }
        const Token& head = lexed.tokens.front();
        Command command;
        command.position = {line_number, head.column};
        const bool is_first = first_command;
        first_command = false;
        if (head.kind == TokenKind::String) {
            report(line_number, head.column, "expected a command, found a string");
            continue;
        }
        const auto kind = find_command(head.text);
        if (!kind) {
            const std::string_view near = nearest_word(head.text, names);
            report(line_number, head.column,
                   fmt::format("unknown command '{}'{}", head.text, suggestion(head.text, names)));
            if (is_first && !header_seen) {
                header_seen = true;
            }
            if (!near.empty()) {
                command.intended = *find_command(near);
            }
            program.commands.push_back(std::move(command));
            continue;
        }
        if (*kind == CommandKind::Header) {
            Operands in(lexed, "dfs");
            if (!is_first) {
                report(line_number, head.column, "'dfs 1' may only be the first line");
                continue;
            }
            header_seen = true;
            try {
                const Token* version = in.peek();
                if (!version) {
                    in.expected("the format version 1 after 'dfs'");
                }
                if (version->text != "1") {
                    in.fail(fmt::format("unsupported format version {}: this program reads "
                                        "'dfs 1'",
                                        Operands::shown(*version)));
                }
                in.integer("a version");
                in.end();
            } catch (const ParseFailure& failure) {
                report(line_number, failure.column, failure.message);
            }
            continue;
        }
        if (is_first && !header_seen) {
            report(line_number, head.column, "missing header: a script begins with 'dfs 1'");
            header_seen = true;
        }
        command.kind = *kind;
        Operands in(lexed, head.text);
        try {
            parse_operands(command, in);
        } catch (const ParseFailure& failure) {
            report(line_number, failure.column, failure.message);
            const Position where = command.position;
            command = Command{};
            command.intended = *kind;
            command.position = where;
        }
        program.commands.push_back(std::move(command));
    }
    if (first_command && diagnostics.empty()) {
        report(std::max(line_number, 1), 1, "missing header: a script begins with 'dfs 1'");
    }
    return program;
}

} // namespace df::script_detail
