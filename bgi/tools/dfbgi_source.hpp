// What dfbgi does to a DOS-era source file before gcc sees it, and how it reads the linker's
// complaints: pure functions on text, tested without a compiler.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace df::dfbgi {

enum class Language { C, Cxx };

// Cuts the text at a ^Z (DOS's end of file), turns CRLF and lone CR into LF, and replaces
// every byte >= 0x80 outside string and character literals and comments with a space
// (no-break spaces, Latin-1 and CP437 leftovers); inside literals and comments bytes are kept.
// The line count is kept, so that the compiler's line numbers stay the original's.
std::string normalize_text(std::string_view bytes);

// C++ when the file name says so (.cpp .cc .cxx .c++ .cp, any case), or when a .c file
// includes a C++ header (iostream.h, fstream.h, iomanip.h, or any <name> without an
// extension) or uses cout, cin, cerr, endl, a namespace, a template or a class.
Language detect_language(std::string_view file_name, std::string_view text);

// `void main` becomes `int main`, and a `main(` at the start of a line outside any braces (an
// implicit int) becomes `int main(`.
std::string fix_main(std::string_view text);

// One #include line's header name as the program wrote it.
struct IncludeName {
    std::string name;
    bool angled = false; // <name> rather than "name"
};

// The name an #include should use: backslashes become slashes, a DOS drive and directory
// before a known header are dropped (C:\TC\INCLUDE\GRAPHICS.H is graphics.h), and an upper-case
// name (GRAPHICS.H) or a known header in any case becomes lower case.
std::string dos_header_name(std::string_view written);

// Rewrites every #include line's name. `resolve_quoted` gets the cleaned-up name of each
// "quoted" include and returns the path to include instead (a prepared copy of the program's
// own header) or nothing to keep the name (then found on the include path, like <name>).
std::string rewrite_includes(
    std::string_view text,
    const std::function<std::optional<std::string>(const std::string&)>& resolve_quoted);

// The #include names in the text, in order.
std::vector<IncludeName> include_names(std::string_view text);

// The symbols the linker reported as undefined ("undefined reference to `X'", GNU ld; and
// "undefined symbol: X", lld and gold), each once, in the order first reported, with the file
// the first report names (empty when none).
struct UndefinedSymbol {
    std::string name;
    std::string file;
};
std::vector<UndefinedSymbol> undefined_symbols(std::string_view linker_output);

} // namespace df::dfbgi
