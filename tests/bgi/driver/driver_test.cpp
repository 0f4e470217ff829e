// dfbgi end to end: its messages for what we do not provide and for compile errors, DOS
// leftovers in C++ and in headers, several files, arguments and exit status, the DOS shims'
// behaviour, --help, and grading a folder.
#include "lab_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using df::test::run_command;
using df::test::shell_quote;

namespace {

fs::path sources() {
    return fs::path(DF_SOURCE_DIR) / "tests" / "bgi" / "driver" / "sources";
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(DF_BINARY_DIR) / "dfbgi-driver-test" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string dfbgi() {
    return shell_quote(DF_DFBGI);
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

TEST_CASE("dfbgi names each function a program uses that it does not provide") {
    const fs::path dir = scratch("uses_peek");
    const fs::path source = sources() / "uses_peek.c";
    const auto result = run_command(dfbgi() + " " + shell_quote(source.string()) + " -o " +
                                    shell_quote((dir / "prog").string()) + " 2>&1");
    INFO(result.output);
    CHECK(result.status != 0);
    CHECK_THAT(result.output, Catch::Contains("dfbgi: " + source.string() +
                                              " uses peek, which dfbgi does not provide"));
    CHECK_THAT(result.output, Catch::Contains(" uses outportb, which dfbgi does not provide "
                                              "(there are no I/O ports)"));
    CHECK_THAT(result.output, !Catch::Contains("collect2"));
    CHECK(!fs::exists(dir / "prog"));
}

TEST_CASE("dfbgi shows a compile error at the original file and line") {
    const fs::path source = sources() / "syntax_error.c";
    const auto result = run_command(dfbgi() + " " + shell_quote(source.string()) + " -o " +
                                    shell_quote((scratch("syntax") / "prog").string()) + " 2>&1");
    INFO(result.output);
    CHECK(result.status != 0);
    CHECK_THAT(result.output, Catch::Contains(source.string() + ":6:"));
    CHECK_THAT(result.output, Catch::Contains("dfbgi: " + source.string() + " does not compile"));
}

TEST_CASE("dfbgi compiles a Turbo C++ program with DOS leftovers and a header in another case") {
    const fs::path dir = scratch("leftovers");
    const auto result = run_command(
        dfbgi() + " run " + shell_quote((sources() / "leftovers" / "MAIN.CPP").string()) + " 2>&1");
    INFO(result.output);
    CHECK(result.status == 0);
    CHECK_THAT(result.output, Catch::Contains("point 3,4 i=3"));
    CHECK_THAT(result.output, Catch::Contains("area 12"));
}

TEST_CASE("dfbgi links several files into one program and passes arguments and exit status") {
    const fs::path dir = scratch("twofiles");
    const fs::path program = dir / "both";
    const auto built =
        run_command(dfbgi() + " " + shell_quote((sources() / "twofiles" / "main.c").string()) +
                    " " + shell_quote((sources() / "twofiles" / "more.c").string()) + " -o " +
                    shell_quote(program.string()) + " 2>&1");
    INFO(built.output);
    REQUIRE(built.status == 0);
    const auto ran = run_command(shell_quote(program.string()) + " hello");
    CHECK(ran.status == 0);
    CHECK(ran.output == "44 hello\n");
    const auto via_run =
        run_command(dfbgi() + " run " + shell_quote((sources() / "twofiles" / "main.c").string()) +
                    " " + shell_quote((sources() / "twofiles" / "more.c").string()) + " one two");
    CHECK(via_run.status == 7);
    CHECK(via_run.output == "46 one\n");
}

TEST_CASE("The DOS shims behave as Borland's, with a repeatable clock in headless runs") {
    const auto result = run_command(
        dfbgi() + " run --headless --keys 'a{ESC}{F1}' --mouse '10,20,1;30,40,2;50,60,1' " +
        shell_quote((sources() / "shims.c").string()) + " 2>/dev/null");
    INFO(result.output);
    CHECK(result.status == 0);
    CHECK(result.output == "itoa -255 ff -1\n"
                           "itoa16 ffffffff ultoa 1111\n"
                           "strupr HELLO strrev olleh stricmp 0\n"
                           "setmem/movmem xxxxx maxint 2147483647 coreleft 655360\n"
                           "bioskey 1e61 011b 3b00\n"
                           "time 10:10:00.00 date 1992-04-15\n"
                           "after sleep(2), delay(250): 10:10:02.25\n"
                           "mouse reset ax=ffff buttons=3\n"
                           "poll b=1 at 10,20\n"
                           "poll b=0 at 10,20\n"
                           "left presses 1, last at 50,60\n"
                           "poll b=0 at 25,60\n" // function 5 reached the last click
                           "function 0Ch cflag=1\n");
}

TEST_CASE("dfbgi --help shows how to run a program, with an example") {
    const auto result = run_command(dfbgi() + " --help");
    CHECK(result.status == 0);
    CHECK_THAT(result.output, Catch::Contains("dfbgi run bounce.c"));
    CHECK_THAT(result.output, Catch::Contains("--headless"));
}

TEST_CASE("dfbgi grade runs every program of a folder and writes a contact sheet") {
    const fs::path dir = scratch("grade");
    const fs::path submissions = dir / "submissions";
    fs::create_directories(submissions);
    fs::copy_file(df::test::lab_programs_dir() / "koch_curve.c", submissions / "anna.c");
    fs::copy_file(df::test::lab_programs_dir() / "bouncing_ball.c", submissions / "ben.c");
    fs::copy_file(sources() / "uses_peek.c", submissions / "carl.c");
    fs::copy_file(sources() / "syntax_error.c", submissions / "dora.c");
    fs::create_directories(submissions / "emil");
    fs::copy_file(sources() / "twofiles" / "main.c", submissions / "emil" / "main.c");
    fs::copy_file(sources() / "twofiles" / "more.c", submissions / "emil" / "more.c");
    const auto result = run_command(dfbgi() + " grade --max-ms 2000 --timeout 60 " +
                                    shell_quote(submissions.string()) + " 2>&1");
    INFO(result.output);
    CHECK(result.status == 2); // some did not make it
    const fs::path out = dir / "submissions-graded";
    CHECK(read_text(out / "summary.txt") == "anna\tok\n"
                                            "ben\tok\n"
                                            "carl\tdoes not link\n"
                                            "dora\tdoes not compile\n"
                                            "emil\tno picture\n");
    CHECK(fs::exists(out / "anna.png"));
    CHECK(fs::exists(out / "ben.png"));
    const df::Framebuffer sheet = df::read_png((out / "sheet.png").string());
    CHECK(sheet.width() == 4 * 328 + 8);
    CHECK(sheet.height() == 2 * (240 + 24 + 8) + 8);
    CHECK_THAT(read_text(out / "index.html"),
               Catch::Contains("uses peek, which dfbgi does not provide"));
}
