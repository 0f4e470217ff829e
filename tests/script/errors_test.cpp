// Every error message of the script, at its FILE:LINE:COL; a script with errors applies nothing;
// all errors are reported, up to the limit.
#include "script_checks.hpp"

#include <df/display_file.hpp>

#include <string>
#include <vector>

using df_test::body_errors;
using df_test::errors_of;
using Errors = std::vector<std::string>;

TEST_CASE("The header: missing, wrong version, not first, empty script") {
    CHECK(errors_of("create 1\nclose\n") ==
          Errors{"test.dfs:1:1: error: missing header: a script begins with 'dfs 1'"});
    CHECK(errors_of("# only a comment\n\n") ==
          Errors{"test.dfs:2:1: error: missing header: a script begins with 'dfs 1'"});
    CHECK(errors_of("") == Errors{"test.dfs:1:1: error: missing header: a script begins with "
                                  "'dfs 1'"});
    CHECK(errors_of("dfs 2\n") ==
          Errors{"test.dfs:1:5: error: unsupported format version '2': this program reads "
                 "'dfs 1'"});
    CHECK(errors_of("dfs\n") ==
          Errors{"test.dfs:1:4: error: expected the format version 1 after 'dfs'"});
    CHECK(errors_of("dfs 1 2\n") ==
          Errors{"test.dfs:1:7: error: unexpected '2' at the end of the dfs command"});
    CHECK(body_errors("dfs 1\n") ==
          Errors{"test.dfs:2:1: error: 'dfs 1' may only be the first line"});
}

TEST_CASE("Unknown commands, with a suggestion when one is near") {
    CHECK(body_errors("polygn 0 0 1 1 2 0\n") ==
          Errors{"test.dfs:2:1: error: unknown command 'polygn'; did you mean 'polygon'?"});
    CHECK(body_errors("  fillcirle 1 1 1\n") ==
          Errors{"test.dfs:2:3: error: unknown command 'fillcirle'; did you mean 'fillcircle'?"});
    CHECK(body_errors("teapot 1\n") == Errors{"test.dfs:2:1: error: unknown command 'teapot'"});
    CHECK(body_errors("\"text\"\n") ==
          Errors{"test.dfs:2:1: error: expected a command, found a string"});
}

TEST_CASE("Numbers: missing, not a number, out of range, integers") {
    CHECK(body_errors("circle 1 2\n") == Errors{"test.dfs:2:11: error: expected a number"});
    CHECK(body_errors("line 1 x\n") == Errors{"test.dfs:2:8: error: expected a number, found 'x'"});
    CHECK(body_errors("point nan 1\n") ==
          Errors{"test.dfs:2:7: error: expected a number, found 'nan'"});
    CHECK(body_errors("point 1e999 1\n") ==
          Errors{"test.dfs:2:7: error: number '1e999' is out of range"});
    CHECK(body_errors("point 0x10 1\n") ==
          Errors{"test.dfs:2:7: error: expected a number, found '0x10'"});
    CHECK(body_errors("create 1.5\n") ==
          Errors{"test.dfs:2:8: error: expected a segment name (an integer), found '1.5'"});
    CHECK(body_errors("text 1 2 \"a\" 3\n") ==
          Errors{"test.dfs:2:14: error: unexpected '3' at the end of the text command"});
    CHECK(body_errors("close now\n") ==
          Errors{"test.dfs:2:7: error: unexpected 'now' at the end of the close command"});
    CHECK(body_errors("polyline 0 0 1\n") ==
          Errors{"test.dfs:2:10: error: polyline has an odd number of coordinates: each point "
                 "needs an x and a y"});
}

TEST_CASE("Strings: unterminated, unknown escapes, bad \\x, no space after") {
    CHECK(body_errors("text 1 2 \"abc\n") == Errors{"test.dfs:2:10: error: unterminated string"});
    CHECK(body_errors("text 1 2 \"abc\\\"\n") ==
          Errors{"test.dfs:2:10: error: unterminated string"});
    CHECK(body_errors("text 1 2 \"a\\qb\"\n") ==
          Errors{"test.dfs:2:12: error: unknown escape '\\q' in a string (the escapes are \\\" "
                 "\\\\ \\n \\t \\r \\xHH)"});
    CHECK(body_errors("text 1 2 \"a\\x4\"\n") ==
          Errors{"test.dfs:2:12: error: expected two hex digits after '\\x' in a string"});
    CHECK(body_errors("text 1 2 \"a\"b\n") ==
          Errors{"test.dfs:2:13: error: expected a space after the closing '\"'"});
    CHECK(body_errors("text 1 2 a\"b\"\n") ==
          Errors{"test.dfs:2:11: error: unexpected '\"' inside a word (a string needs a space "
                 "before it)"});
    CHECK(body_errors("text 1 2 hello\n") ==
          Errors{"test.dfs:2:10: error: expected a string in double quotes, found 'hello'"});
}

TEST_CASE("Invalid UTF-8 is reported with its column") {
    CHECK(body_errors("text 1 2 \"\xc3\xa9\xff\"\n") ==
          Errors{"test.dfs:2:12: error: invalid UTF-8"});
    CHECK(body_errors("# \xc0\xaf overlong\n") == Errors{"test.dfs:2:3: error: invalid UTF-8"});
}

TEST_CASE("Columns count code points, not bytes") {
    CHECK(body_errors("text 1 2 \"\xc3\xa9\xc3\xa9\" x\n") ==
          Errors{"test.dfs:2:15: error: unexpected 'x' at the end of the text command"});
}

TEST_CASE("Words: colors, on/off, styles, algorithms, directions, markers, ease") {
    CHECK(body_errors("color reed\n") ==
          Errors{"test.dfs:2:7: error: expected a color, found 'reed'; did you mean 'red'?"});
    CHECK(body_errors("color #12345\n") ==
          Errors{"test.dfs:2:7: error: expected a color, found the comment '#12345' (a color is "
                 "#rrggbb or #rrggbbaa; any other '#' starts a comment)"});
    CHECK(body_errors("color\n") == Errors{"test.dfs:2:6: error: expected a color"});
    CHECK(body_errors("create 1\nclose\nvisible 1 yes\n") ==
          Errors{"test.dfs:4:11: error: expected 'on' or 'off', found 'yes'"});
    CHECK(body_errors("clip of\n") ==
          Errors{"test.dfs:2:6: error: expected 'on' or 'off', found 'of'; did you mean 'off'?"});
    CHECK(body_errors("linestyle dashd\n") ==
          Errors{"test.dfs:2:11: error: expected a line style (solid, dotted, dashed, center, "
                 "pattern HEX16), found 'dashd'; did you mean 'dashed'?"});
    CHECK(body_errors("linestyle pattern F0F0\n") ==
          Errors{"test.dfs:2:19: error: expected a 16-bit hex mask such as 0xF0F0, found "
                 "'F0F0'"});
    CHECK(body_errors("linestyle pattern 0x12345\n") ==
          Errors{"test.dfs:2:19: error: expected a 16-bit hex mask such as 0xF0F0, found "
                 "'0x12345'"});
    CHECK(body_errors("fill solidd red\n") ==
          Errors{"test.dfs:2:6: error: expected a fill style (hollow, empty, solid, line, "
                 "ltslash, slash, bkslash, ltbkslash, hatch, xhatch, interleave, widedot, "
                 "closedot, pattern HEX8x8), found 'solidd'; did you mean 'solid'?"});
    CHECK(body_errors("fill pattern 0xZZ red\n") ==
          Errors{"test.dfs:2:14: error: expected an 8x8 pattern of up to 16 hex digits such as "
                 "0xAA55AA55AA55AA55, found '0xZZ'"});
    CHECK(body_errors("fill solid\n") == Errors{"test.dfs:2:11: error: expected a color"});
    CHECK(body_errors("linealgo wu\n") ==
          Errors{"test.dfs:2:10: error: expected a line algorithm (bresenham or dda), found "
                 "'wu'"});
    CHECK(body_errors("textdir up\n") ==
          Errors{"test.dfs:2:9: error: expected horizontal or vertical, found 'up'"});
    CHECK(body_errors("marker square\n") ==
          Errors{"test.dfs:2:8: error: expected a marker (dot, plus, star, circle, cross), "
                 "found 'square'"});
    CHECK(body_errors("ease smooth\n") ==
          Errors{"test.dfs:2:6: error: expected 'linear' or 'inout', found 'smooth'"});
}

TEST_CASE("Integer operands: linewidth, textsize, pickid, size, bspline order") {
    CHECK(body_errors("linewidth 0\n") ==
          Errors{"test.dfs:2:11: error: linewidth must be an integer of at least 1, found '0'"});
    CHECK(body_errors("linewidth 2.5\n") ==
          Errors{"test.dfs:2:11: error: linewidth must be an integer of at least 1, found "
                 "'2.5'"});
    CHECK(body_errors("textsize -1\n") ==
          Errors{"test.dfs:2:10: error: textsize must be an integer of at least 1, found '-1'"});
    CHECK(body_errors("linewidth 5000\n") ==
          Errors{"test.dfs:2:1: error: Line width is more than 4096"});
    CHECK(body_errors("pickid 3000000000\n") ==
          Errors{"test.dfs:2:8: error: pickid must be an integer between -2147483648 and "
                 "2147483647, found '3000000000'"});
    CHECK(body_errors("size 0 10\n") ==
          Errors{"test.dfs:2:6: error: size must be between 1 and 16384 pixels each way, found "
                 "'0'"});
    CHECK(body_errors("size 10\n") ==
          Errors{"test.dfs:2:8: error: size must be between 1 and 16384 pixels each way"});
    CHECK(body_errors("bspline x 0 0 1 1\n") ==
          Errors{"test.dfs:2:9: error: expected the order of the B-spline (an integer), found "
                 "'x'"});
}

TEST_CASE("Window, viewport, fps, duration and keyframe times are checked") {
    CHECK(body_errors("window 0 0 0 10\n") ==
          Errors{"test.dfs:2:8: error: window must have a non-zero width and height"});
    CHECK(body_errors("viewport 0 5 10 5\n") ==
          Errors{"test.dfs:2:10: error: viewport must have a non-zero width and height"});
    CHECK(body_errors("fps 0\n") ==
          Errors{"test.dfs:2:5: error: fps must be a number greater than 0 and at most 1000"});
    CHECK(body_errors("duration -1\n") ==
          Errors{"test.dfs:2:10: error: duration must not be negative"});
    CHECK(body_errors("create 1\nclose\nkey 1 -1 identity\n") ==
          Errors{"test.dfs:4:7: error: keyframe time must not be negative"});
    CHECK(body_errors("create 1\nclose\nkeyvisible 1 -0.5 on\n") ==
          Errors{"test.dfs:4:14: error: keyframe time must not be negative"});
}

TEST_CASE("Transformation ops: missing, unknown, reflect, then") {
    const std::string s = "create 1\nclose\n";
    CHECK(body_errors(s + "transform 1\n") ==
          Errors{"test.dfs:4:12: error: expected a transformation (identity, translate, scale, "
                 "rotate, reflect, shear, matrix)"});
    CHECK(body_errors(s + "transform 1 rotat 30\n") ==
          Errors{"test.dfs:4:13: error: unknown transformation 'rotat'; did you mean "
                 "'rotate'?"});
    CHECK(body_errors(s + "transform 1 reflect z\n") ==
          Errors{"test.dfs:4:21: error: expected x, y, origin, diagonal or line after reflect, "
                 "found 'z'"});
    CHECK(body_errors(s + "transform 1 reflect orign\n") ==
          Errors{"test.dfs:4:21: error: expected x, y, origin, diagonal or line after reflect, "
                 "found 'orign'; did you mean 'origin'?"});
    CHECK(body_errors(s + "transform 1 reflect line 0 0 5\n") ==
          Errors{"test.dfs:4:13: error: reflect line needs A and B not both zero"});
    CHECK(body_errors(s + "transform 1 scale 2 2 about 1\n") ==
          Errors{"test.dfs:4:30: error: expected a number"});
    CHECK(body_errors(s + "transform 1 translate 1 1 then\n") ==
          Errors{"test.dfs:4:31: error: expected a transformation after 'then'"});
    CHECK(body_errors(s + "key 1 0 matrix 1 2 3\n") ==
          Errors{"test.dfs:4:21: error: expected a number"});
}

TEST_CASE("Segment errors are the API's messages at the command's position") {
    CHECK(body_errors("create 1\ncreate 2\n") ==
          Errors{"test.dfs:3:1: error: Segment is still open"});
    CHECK(body_errors("create 0\n") ==
          Errors{"test.dfs:2:1: error: Segment name is not a valid name"});
    CHECK(body_errors("create 99999999999999999999\n") ==
          Errors{"test.dfs:2:1: error: Segment name is not a valid name"});
    CHECK(body_errors("create 1\nclose\ncreate 1\nclose\n") ==
          Errors{"test.dfs:4:1: error: Segment name already exists in name list"});
    CHECK(body_errors("close\n") == Errors{"test.dfs:2:1: error: No segment is open now"});
    CHECK(body_errors("delete -3\n") ==
          Errors{"test.dfs:2:1: error: Segment name is not a valid name"});
    CHECK(body_errors("create 1\ndelete 1\n") ==
          Errors{"test.dfs:3:1: error: Can't delete an open segment"});
    CHECK(body_errors("delete 4\n") == Errors{"test.dfs:2:1: error: Segment does not exist"});
    CHECK(body_errors("rename 1 0\n") ==
          Errors{"test.dfs:2:1: error: Segment names are not valid names"});
    CHECK(body_errors("create 1\nrename 1 2\n") ==
          Errors{"test.dfs:3:1: error: Segments are still open"});
    CHECK(body_errors("create 1\nclose\ncreate 2\nclose\nrename 1 2\n") ==
          Errors{"test.dfs:6:1: error: Segment name already exists"});
    CHECK(body_errors("create 1\nclose\npriority 1 1.5\n") ==
          Errors{"test.dfs:4:1: error: Segment priority is outside [0,1]"});
    CHECK(body_errors("visible 3 on\n") == Errors{"test.dfs:2:1: error: Segment does not exist"});
    CHECK(body_errors("highlight 0 on\n") ==
          Errors{"test.dfs:2:1: error: Segment name is not a valid name"});
    CHECK(body_errors("create 1\nclose\ntransform 1 scale 1e300 1 scale 1e300 1\n") ==
          Errors{"test.dfs:4:1: error: Coordinate is not a finite number"});
}

TEST_CASE("Primitive errors are the API's messages") {
    CHECK(body_errors("polygon 0 0 1 1\n") ==
          Errors{"test.dfs:2:1: error: polygon needs at least 3 points"});
    CHECK(body_errors("polyline 0 0\n") ==
          Errors{"test.dfs:2:1: error: polyline needs at least 2 points"});
    CHECK(body_errors("bezier 0 0\n") ==
          Errors{"test.dfs:2:1: error: bezier needs at least 2 points"});
    CHECK(body_errors("bspline 5 0 0 1 1 2 2\n") ==
          Errors{"test.dfs:2:1: error: bspline order must be between 2 and the number of control "
                 "points"});
    CHECK(body_errors("circle 0 0 -1\n") == Errors{"test.dfs:2:1: error: Radius must not be "
                                                   "negative"});
}

TEST_CASE("Keyframe errors: unknown segment, segment 0, ops that do not match") {
    CHECK(body_errors("key 4 0 identity\n") ==
          Errors{"test.dfs:2:1: error: Segment does not exist"});
    CHECK(body_errors("keyvisible 0 1 on\n") ==
          Errors{"test.dfs:2:1: error: Segment name is not a valid name"});
    CHECK(body_errors("create 1\nclose\nkey 1 0 translate 0 0\nkey 1 1 rotate 90\n") ==
          Errors{"test.dfs:5:1: error: keyframe at 1 has ops (rotate) that do not match the "
                 "keyframe at 0 (translate): interpolation needs ops of the same kind in the same "
                 "order"});
    // A segment created later, or renamed into the name, is fine.
    CHECK(body_errors("key 2 0 identity\ncreate 1\nclose\nrename 1 2\n").empty());
    CHECK(body_errors("key 3 0 identity\ncreate 3\nclose\ndelete 3\n").empty());
}

TEST_CASE("Every error of a script is reported, in line order") {
    CHECK(body_errors("create 1\nline 1 x\nclose\npolygn 1 2\nclose\ncolor blu\n") ==
          Errors{"test.dfs:3:8: error: expected a number, found 'x'",
                 "test.dfs:5:1: error: unknown command 'polygn'; did you mean 'polygon'?",
                 "test.dfs:6:1: error: No segment is open now",
                 "test.dfs:7:7: error: expected a color, found 'blu'; did you mean 'blue'?"});
}

TEST_CASE("A failed create is not reported again by its close") {
    CHECK(body_errors("create 1\nclose\ncreate 1\nline 1 1\nclose\ncreate 2\nclose\n") ==
          Errors{"test.dfs:4:1: error: Segment name already exists in name list"});
    CHECK(body_errors("create x\nline 1 1\nclose\ncreate 2\nclose\n") ==
          Errors{"test.dfs:2:8: error: expected a segment name (an integer), found 'x'"});
    CHECK(body_errors("creat 1\nclose\n") ==
          Errors{"test.dfs:2:1: error: unknown command 'creat'; did you mean 'create'?"});
}

TEST_CASE("After 20 errors one more says there are too many") {
    std::string body;
    for (int i = 0; i < 30; ++i) {
        body += "close\n";
    }
    const Errors errors = body_errors(body);
    REQUIRE(errors.size() == df::max_diagnostics + 1);
    CHECK(errors[19] == "test.dfs:21:1: error: No segment is open now");
    CHECK(errors[20] == "test.dfs:22:1: error: too many errors (only the first 20 are shown)");
}

TEST_CASE("A script with an error applies nothing: the caller's scene is kept") {
    df::Scene scene = df_test::load_body("create 1\nline 5 5\nclose\n");
    const df::DisplayFile before = scene.file;
    std::vector<df::Diagnostic> diagnostics;
    auto loaded =
        df::try_load_scene("dfs 1\ncreate 2\nline 1 1\nclose\nclose\n", "x.dfs", diagnostics);
    CHECK(!loaded);
    REQUIRE(diagnostics.size() == 1);
    CHECK(diagnostics[0] == df::Diagnostic{"x.dfs", 5, 1, "No segment is open now"});
    CHECK(scene.file == before);
    try {
        scene = df::load_scene("dfs 1\ncreate 2\nclose\nclose\n", "x.dfs");
        FAIL("expected a ScriptError");
    } catch (const df::ScriptError& error) {
        CHECK(std::string(error.what()) == "x.dfs:4:1: error: No segment is open now");
    }
    CHECK(scene.file == before);
}

TEST_CASE("A file that cannot be read is a ScriptError without a line") {
    try {
        (void)df::load_scene_file("/nonexistent/folder/scene.dfs");
        FAIL("expected a ScriptError");
    } catch (const df::ScriptError& error) {
        REQUIRE(error.diagnostics().size() == 1);
        CHECK(error.diagnostics()[0].text() ==
              "/nonexistent/folder/scene.dfs: error: cannot open: No such file or directory");
    }
}
