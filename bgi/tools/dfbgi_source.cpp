// dfbgi's source preparation (DOS leftovers, main, #include names, C or C++) and its reading of
// the linker's undefined symbols.
#include "dfbgi_source.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>

namespace df::dfbgi {
namespace {

enum class Kind : char { Code, Comment, Literal };

// What each byte of (already LF-only) text is: code, comment or inside a literal. Escapes in
// literals are honoured; a newline ends an unterminated literal, as the compiler would.
std::vector<Kind> classify(std::string_view text) {
    std::vector<Kind> kinds(text.size(), Kind::Code);
    enum class State { Code, LineComment, BlockComment, String, Character };
    State state = State::Code;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const char next = i + 1 < text.size() ? text[i + 1] : '\0';
        switch (state) {
        case State::Code:
            if (c == '/' && next == '/') {
                state = State::LineComment;
                kinds[i] = Kind::Comment;
            } else if (c == '/' && next == '*') {
                state = State::BlockComment;
                kinds[i] = Kind::Comment;
                kinds[i + 1] = Kind::Comment;
                ++i;
            } else if (c == '"') {
                state = State::String;
                kinds[i] = Kind::Literal;
            } else if (c == '\'') {
                state = State::Character;
                kinds[i] = Kind::Literal;
            }
            break;
        case State::LineComment:
            if (c == '\n') {
                state = State::Code;
            } else {
                kinds[i] = Kind::Comment;
            }
            break;
        case State::BlockComment:
            kinds[i] = Kind::Comment;
            if (c == '*' && next == '/') {
                kinds[i + 1] = Kind::Comment;
                ++i;
                state = State::Code;
            }
            break;
        case State::String:
        case State::Character:
            if (c == '\n') {
                state = State::Code;
                break;
            }
            kinds[i] = Kind::Literal;
            if (c == '\\' && next != '\0' && next != '\n') {
                kinds[i + 1] = Kind::Literal;
                ++i;
            } else if ((state == State::String && c == '"') ||
                       (state == State::Character && c == '\'')) {
                state = State::Code;
            }
            break;
        }
    }
    return kinds;
}

bool is_identifier_character(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::string lower(std::string_view text) {
    std::string result(text);
    for (char& c : result) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return result;
}

// The identifiers of the code (not comments or literals), in order.
std::vector<std::string_view> code_identifiers(std::string_view text,
                                               const std::vector<Kind>& kinds) {
    std::vector<std::string_view> identifiers;
    std::size_t i = 0;
    while (i < text.size()) {
        if (kinds[i] == Kind::Code && is_identifier_character(text[i]) &&
            (i == 0 || !is_identifier_character(text[i - 1]))) {
            std::size_t end = i;
            while (end < text.size() && kinds[end] == Kind::Code &&
                   is_identifier_character(text[end])) {
                ++end;
            }
            if (std::isdigit(static_cast<unsigned char>(text[i])) == 0) {
                identifiers.push_back(text.substr(i, end - i));
            }
            i = end;
        } else {
            ++i;
        }
    }
    return identifiers;
}

// The headers of the C library, POSIX and DOS compilers: their names are lower case on Linux.
bool is_known_header(const std::string& lowered) {
    static const std::array<std::string_view, 48> known = {
        "alloc.h",    "assert.h", "bios.h",   "conio.h",   "ctype.h",    "dir.h",
        "dos.h",      "errno.h",  "float.h",  "fstream.h", "graphics.h", "iomanip.h",
        "iostream.h", "limits.h", "locale.h", "malloc.h",  "math.h",     "mem.h",
        "process.h",  "setjmp.h", "signal.h", "stdarg.h",  "stddef.h",   "stdio.h",
        "stdlib.h",   "string.h", "time.h",   "values.h",  "complex.h",  "stdbool.h",
        "stdint.h",   "io.h",     "fcntl.h",  "share.h",   "strstrea.h", "iostream",
        "fstream",    "iomanip",  "cmath",    "cstdio",    "cstdlib",    "cstring",
        "string",     "vector",   "ctime",    "cctype",    "winbgim.h",  "unistd.h"};
    return std::find(known.begin(), known.end(), lowered) != known.end();
}

bool is_cxx_header(const std::string& lowered) {
    if (lowered == "iostream.h" || lowered == "fstream.h" || lowered == "iomanip.h" ||
        lowered == "strstrea.h" || lowered == "strstream.h") {
        return true;
    }
    // <iostream>, <vector>, <cmath>: standard C++ headers have no extension
    return !lowered.empty() && lowered.find('.') == std::string::npos &&
           lowered.find('/') == std::string::npos;
}

// An #include line: where its name starts and ends (exclusive), and its delimiter.
struct IncludeSpan {
    std::size_t begin = 0;
    std::size_t end = 0;
    bool angled = false;
};

std::optional<IncludeSpan> include_span(std::string_view line) {
    std::size_t i = 0;
    auto skip_blanks = [&] {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) {
            ++i;
        }
    };
    skip_blanks();
    if (i >= line.size() || line[i] != '#') {
        return std::nullopt;
    }
    ++i;
    skip_blanks();
    if (line.substr(i, 7) != "include") {
        return std::nullopt;
    }
    i += 7;
    skip_blanks();
    if (i >= line.size() || (line[i] != '<' && line[i] != '"')) {
        return std::nullopt;
    }
    const bool angled = line[i] == '<';
    const char closing = angled ? '>' : '"';
    const std::size_t begin = i + 1;
    const std::size_t end = line.find(closing, begin);
    if (end == std::string_view::npos) {
        return std::nullopt;
    }
    return IncludeSpan{begin, end, angled};
}

// Calls `visit(line_start, line)` for each line of the text.
template <typename Visit>
void for_each_line(std::string_view text, Visit visit) {
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        visit(start, text.substr(start, end - start));
        if (end == text.size()) {
            break;
        }
        start = end + 1;
    }
}

} // namespace

std::string normalize_text(std::string_view bytes) {
    const std::size_t end_of_file = bytes.find('\x1a');
    if (end_of_file != std::string_view::npos) {
        bytes = bytes.substr(0, end_of_file);
    }
    std::string text;
    text.reserve(bytes.size() + 1);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        if (bytes[i] == '\r') {
            text += '\n';
            if (i + 1 < bytes.size() && bytes[i + 1] == '\n') {
                ++i;
            }
        } else {
            text += bytes[i];
        }
    }
    const std::vector<Kind> kinds = classify(text);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (kinds[i] == Kind::Code && static_cast<unsigned char>(text[i]) >= 0x80) {
            text[i] = ' ';
        }
    }
    if (!text.empty() && text.back() != '\n') {
        text += '\n';
    }
    return text;
}

Language detect_language(std::string_view file_name, std::string_view text) {
    const std::size_t dot = file_name.rfind('.');
    const std::string extension =
        dot == std::string_view::npos ? "" : std::string(file_name.substr(dot + 1));
    if (extension == "C") {
        return Language::C; // DOS file names were upper case: FILE.C is C
    }
    const std::string lowered = lower(extension);
    if (lowered == "cpp" || lowered == "cc" || lowered == "cxx" || lowered == "c++" ||
        lowered == "cp") {
        return Language::Cxx;
    }
    for (const IncludeName& include : include_names(text)) {
        if (include.angled && is_cxx_header(lower(dos_header_name(include.name)))) {
            return Language::Cxx;
        }
        if (is_cxx_header(lower(dos_header_name(include.name))) &&
            lower(dos_header_name(include.name)).find('.') != std::string::npos) {
            return Language::Cxx; // "iostream.h" in quotes
        }
    }
    const std::vector<Kind> kinds = classify(text);
    const std::vector<std::string_view> identifiers = code_identifiers(text, kinds);
    for (std::size_t i = 0; i < identifiers.size(); ++i) {
        const std::string_view word = identifiers[i];
        if (word == "cout" || word == "cin" || word == "cerr" || word == "endl" ||
            word == "namespace" || word == "template") {
            return Language::Cxx;
        }
        if (word == "class" && i + 1 < identifiers.size()) {
            // `class Name {` or `class Name :`: look at what follows the name in the text
            const std::size_t name_at =
                static_cast<std::size_t>(identifiers[i + 1].data() - text.data());
            std::size_t after = name_at + identifiers[i + 1].size();
            while (after < text.size() && std::isspace(static_cast<unsigned char>(text[after]))) {
                ++after;
            }
            if (after < text.size() && (text[after] == '{' || text[after] == ':')) {
                return Language::Cxx;
            }
        }
    }
    return Language::C;
}

std::string fix_main(std::string_view text) {
    const std::vector<Kind> kinds = classify(text);
    std::string result;
    result.reserve(text.size() + 8);
    int depth = 0;
    bool line_start = true; // only blanks so far on this line
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (kinds[i] != Kind::Code) {
            result += c;
            if (c == '\n') {
                line_start = true;
            } else if (kinds[i] == Kind::Literal) {
                line_start = false;
            } // a comment counts as blanks
            ++i;
            continue;
        }
        if (c == '{') {
            ++depth;
        } else if (c == '}') {
            depth = std::max(0, depth - 1);
        }
        if (is_identifier_character(c) && (i == 0 || !is_identifier_character(text[i - 1]))) {
            std::size_t end = i;
            while (end < text.size() && is_identifier_character(text[end])) {
                ++end;
            }
            const std::string_view word = text.substr(i, end - i);
            auto next_code = [&](std::size_t from) {
                while (from < text.size() &&
                       (std::isspace(static_cast<unsigned char>(text[from])) != 0 ||
                        kinds[from] == Kind::Comment)) {
                    ++from;
                }
                return from;
            };
            if (word == "void" && depth == 0) {
                const std::size_t after = next_code(end);
                if (text.substr(after, 4) == "main" &&
                    (after + 4 >= text.size() || !is_identifier_character(text[after + 4])) &&
                    text[next_code(after + 4)] == '(') {
                    result += "int";
                    i = end;
                    line_start = false;
                    continue;
                }
            }
            if (word == "main" && depth == 0 && line_start && next_code(end) < text.size() &&
                text[next_code(end)] == '(') {
                result += "int ";
            }
            result.append(word);
            i = end;
            line_start = false;
            continue;
        }
        result += c;
        if (c == '\n') {
            line_start = true;
        } else if (c != ' ' && c != '\t') {
            line_start = false;
        }
        ++i;
    }
    return result;
}

std::string dos_header_name(std::string_view written) {
    std::string name(written);
    std::replace(name.begin(), name.end(), '\\', '/');
    const std::size_t slash = name.rfind('/');
    const std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
    const bool drive = name.size() >= 2 && name[1] == ':' &&
                       std::isalpha(static_cast<unsigned char>(name[0])) != 0;
    if ((drive || slash != std::string::npos) && is_known_header(lower(base))) {
        return lower(base); // C:\TC\INCLUDE\GRAPHICS.H, ..\INCLUDE\conio.h
    }
    const bool has_lower_case = std::any_of(name.begin(), name.end(), [](char c) {
        return std::islower(static_cast<unsigned char>(c)) != 0;
    });
    if (!has_lower_case || is_known_header(lower(name))) {
        return lower(name);
    }
    return name;
}

std::vector<IncludeName> include_names(std::string_view text) {
    std::vector<IncludeName> names;
    for_each_line(text, [&](std::size_t, std::string_view line) {
        if (const auto span = include_span(line)) {
            names.push_back(
                {std::string(line.substr(span->begin, span->end - span->begin)), span->angled});
        }
    });
    return names;
}

std::string rewrite_includes(
    std::string_view text,
    const std::function<std::optional<std::string>(const std::string&)>& resolve_quoted) {
    std::string result;
    result.reserve(text.size());
    for_each_line(text, [&](std::size_t start, std::string_view line) {
        if (start != 0) {
            result += '\n';
        }
        const auto span = include_span(line);
        if (!span) {
            result.append(line);
            return;
        }
        const std::string written(line.substr(span->begin, span->end - span->begin));
        std::string replacement = dos_header_name(written);
        if (!span->angled) {
            std::string slashed = written;
            std::replace(slashed.begin(), slashed.end(), '\\', '/');
            if (const auto resolved = resolve_quoted(slashed)) {
                replacement = *resolved;
            }
        }
        result.append(line.substr(0, span->begin));
        result += replacement;
        result.append(line.substr(span->end));
    });
    return result;
}

std::vector<UndefinedSymbol> undefined_symbols(std::string_view linker_output) {
    std::vector<UndefinedSymbol> symbols;
    auto add = [&](std::string name, std::string file) {
        for (const UndefinedSymbol& known : symbols) {
            if (known.name == name) {
                return;
            }
        }
        symbols.push_back({std::move(name), std::move(file)});
    };
    for_each_line(linker_output, [&](std::size_t, std::string_view line) {
        static constexpr std::string_view gnu = "undefined reference to `";
        static constexpr std::string_view lld = "undefined symbol: ";
        if (const std::size_t at = line.find(gnu); at != std::string_view::npos) {
            const std::size_t begin = at + gnu.size();
            const std::size_t end = line.find('\'', begin);
            if (end == std::string_view::npos) {
                return;
            }
            // "FILE:LINE: undefined reference" (with debug information) or "FILE.o:(.text+0x1)"
            std::string_view before = line.substr(0, at);
            if (const std::size_t tool = before.find("ld: ");
                tool != std::string_view::npos &&
                before.substr(0, tool).find(' ') == std::string_view::npos) {
                before.remove_prefix(tool + 4); // "/usr/bin/ld: "
            }
            const std::size_t colon = before.find(':');
            const std::string file =
                colon == std::string_view::npos ? "" : std::string(before.substr(0, colon));
            add(std::string(line.substr(begin, end - begin)), file);
        } else if (const std::size_t lld_at = line.find(lld); lld_at != std::string_view::npos) {
            add(std::string(line.substr(lld_at + lld.size())), "");
        }
    });
    return symbols;
}

} // namespace df::dfbgi
