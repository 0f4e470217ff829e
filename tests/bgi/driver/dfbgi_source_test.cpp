// dfbgi's source preparation: DOS leftovers, main, #include names, C or C++, and the linker's
// undefined symbols.
#include "dfbgi_source.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <string>

using df::dfbgi::Language;

namespace {

std::optional<std::string> keep_quoted(const std::string&) {
    return std::nullopt;
}

} // namespace

TEST_CASE("normalize_text cuts at ^Z and turns CRLF and CR into LF") {
    CHECK(df::dfbgi::normalize_text("int a;\r\nint b;\r\n\x1a garbage after EOF") ==
          "int a;\nint b;\n");
    CHECK(df::dfbgi::normalize_text("a\rb\r\n") == "a\nb\n");
    CHECK(df::dfbgi::normalize_text("no newline at the end") == "no newline at the end\n");
}

TEST_CASE("normalize_text blanks high bytes in code but keeps them in literals and comments") {
    const std::string text = "int\xa0x = 1;\xc2\xa0/* caf\xe9 */ char* s = \"\xdb\xb0\"; // \xe9\n"
                             "char c = '\xdb';\n";
    CHECK(df::dfbgi::normalize_text(text) ==
          "int x = 1;  /* caf\xe9 */ char* s = \"\xdb\xb0\"; // \xe9\n"
          "char c = '\xdb';\n");
}

TEST_CASE("normalize_text keeps the line count so that compiler messages point at the original") {
    const std::string text = "a\r\n\r\nb /* x\r\n y */\r\nc\r\n";
    const std::string normalized = df::dfbgi::normalize_text(text);
    CHECK(std::count(normalized.begin(), normalized.end(), '\n') == 5);
}

TEST_CASE("fix_main makes void main and implicit-int main return int") {
    CHECK(df::dfbgi::fix_main("void main()\n{\n}\n") == "int main()\n{\n}\n");
    CHECK(df::dfbgi::fix_main("void  main ( void ) {}\n") == "int  main ( void ) {}\n");
    CHECK(df::dfbgi::fix_main("main()\n{\n}\n") == "int main()\n{\n}\n");
    CHECK(df::dfbgi::fix_main("/* old */ main(argc, argv)\nint argc; char** argv;\n{}\n") ==
          "/* old */ int main(argc, argv)\nint argc; char** argv;\n{}\n");
}

TEST_CASE("fix_main leaves other mains alone") {
    const std::string untouched = "int main(void) { return 0; }\n"
                                  "void domain(void);\n"
                                  "void f(void) {\n    main();\n}\n"
                                  "const char* s = \"void main()\";\n"
                                  "// void main()\n";
    CHECK(df::dfbgi::fix_main(untouched) == untouched);
}

TEST_CASE("dos_header_name lower-cases DOS names and drops DOS directories") {
    CHECK(df::dfbgi::dos_header_name("GRAPHICS.H") == "graphics.h");
    CHECK(df::dfbgi::dos_header_name("Conio.h") == "conio.h");
    CHECK(df::dfbgi::dos_header_name("C:\\TC\\INCLUDE\\GRAPHICS.H") == "graphics.h");
    CHECK(df::dfbgi::dos_header_name("..\\include\\dos.h") == "dos.h");
    CHECK(df::dfbgi::dos_header_name("MYLIB\\SHAPES.H") == "mylib/shapes.h");
    CHECK(df::dfbgi::dos_header_name("SDL2/SDL.h") == "SDL2/SDL.h");
    CHECK(df::dfbgi::dos_header_name("MyShapes.h") == "MyShapes.h");
}

TEST_CASE("rewrite_includes fixes every #include line and asks about quoted ones") {
    std::string asked;
    const std::string rewritten = df::dfbgi::rewrite_includes(
        "#include <GRAPHICS.H>\n#  include \"shapes\\POINT.H\"\n#include \"CONIO.H\"\nint x;",
        [&](const std::string& name) -> std::optional<std::string> {
            asked += name + ";";
            if (name == "shapes/POINT.H") {
                return std::string("/tmp/prepared/point.h");
            }
            return std::nullopt;
        });
    CHECK(rewritten == "#include <graphics.h>\n#  include \"/tmp/prepared/point.h\"\n#include "
                       "\"conio.h\"\nint x;");
    CHECK(asked == "shapes/POINT.H;CONIO.H;");
    CHECK(df::dfbgi::rewrite_includes("int x; // #include <A.H>\n", keep_quoted) ==
          "int x; // #include <A.H>\n");
}

TEST_CASE("detect_language: a .c file with iostream.h or cout is C++") {
    CHECK(df::dfbgi::detect_language("a.c", "#include <stdio.h>\nint main(){}") == Language::C);
    CHECK(df::dfbgi::detect_language("a.cpp", "int main(){}") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("A.CPP", "int main(){}") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("A.C", "int main(){}") == Language::C);
    CHECK(df::dfbgi::detect_language("a.c", "#include <IOSTREAM.H>\n") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("a.c", "#include <iostream>\n") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("a.c", "void f(){ cout << 1; }\n") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("a.c", "class Shape {\n};\n") == Language::Cxx);
    CHECK(df::dfbgi::detect_language("a.c", "/* cout */ char* s = \"cin\"; int class_;\n") ==
          Language::C);
}

TEST_CASE("undefined_symbols reads GNU ld's and lld's reports, each symbol once") {
    const std::string output =
        "/usr/bin/ld: /tmp/dfbgi-x/0.o: in function `main':\n"
        "/home/s/lab/clip.c:12: undefined reference to `MK_FP'\n"
        "/usr/bin/ld: /home/s/lab/clip.c:14: undefined reference to `MK_FP'\n"
        "/usr/bin/ld: /tmp/dfbgi-x/1.o:(.text+0x1c): undefined reference to `inportb'\n"
        "ld.lld: error: undefined symbol: outportb\n"
        "collect2: error: ld returned 1 exit status\n";
    const auto symbols = df::dfbgi::undefined_symbols(output);
    REQUIRE(symbols.size() == 3);
    CHECK(symbols[0].name == "MK_FP");
    CHECK(symbols[0].file == "/home/s/lab/clip.c");
    CHECK(symbols[1].name == "inportb");
    CHECK(symbols[1].file == "/tmp/dfbgi-x/1.o");
    CHECK(symbols[2].name == "outportb");
}
