// Text, pages, palettes, images, keys, the mouse and named segments.
#include "bgi_checks.hpp"

#include "input.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

using bgi_test::art;

TEST_CASE("textwidth and textheight: 8 pixels a character times the size") {
    bgi_test::open_graphics();
    CHECK(textwidth("Hello") == 40);
    CHECK(textheight("Hello") == 8);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 3);
    CHECK(textwidth("Hello") == 120);
    CHECK(textheight("Hello") == 24);
    textsettingstype t{};
    gettextsettings(&t);
    CHECK(t.font == TRIPLEX_FONT);
    CHECK(t.charsize == 3);
    CHECK(t.horiz == LEFT_TEXT);
    CHECK(t.vert == TOP_TEXT);
    settextstyle(42, HORIZ_DIR, 1);
    CHECK(graphresult() == grInvalidFontNum);
}

namespace {

// The bounding box of the non-background pixels in a region.
struct Bounds {
    int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
};
Bounds ink(int x0, int y0, int x1, int y1) {
    Bounds b;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            if (getpixel(x, y) != 0) {
                b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
            }
        }
    }
    return b;
}

} // namespace

TEST_CASE("settextjustify places the text box's edges or centre at the point") {
    bgi_test::open_graphics();
    // "HH": the H glyph has ink in its whole height but not its right column.
    settextjustify(RIGHT_TEXT, BOTTOM_TEXT);
    outtextxy(100, 100, "HH");
    Bounds b = ink(60, 60, 140, 140);
    CHECK(b.x0 >= 100 - 15);
    CHECK(b.x1 <= 100);
    CHECK(b.y1 <= 100);
    CHECK(b.y0 >= 100 - 7);
    cleardevice();
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    outtextxy(100, 100, "HH");
    b = ink(60, 60, 140, 140);
    CHECK(b.x0 >= 92);
    CHECK(b.x1 <= 107);
    CHECK(b.y0 >= 96);
    CHECK(b.y1 <= 103);
    cleardevice();
    settextjustify(LEFT_TEXT, TOP_TEXT);
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    outtextxy(100, 100, "HH");
    b = ink(60, 60, 140, 140);
    CHECK(b.x0 >= 100);
    CHECK(b.x1 <= 107);
    CHECK(b.y0 >= 100);
    CHECK(b.y1 <= 115);
    CHECK(b.y1 > 108); // two cells, one above the other
}

TEST_CASE("setactivepage draws on the other page; getpixel reads the active page") {
    bgi_test::open_graphics();
    setactivepage(1);
    CHECK(getactivepage() == 1);
    putpixel(3, 3, RED);
    CHECK(getpixel(3, 3) == RED);
    setactivepage(0);
    CHECK(getpixel(3, 3) == BLACK);
    setvisualpage(1);
    CHECK(getvisualpage() == 1);
    swapbuffers();
    CHECK(getactivepage() == 1);
    CHECK(getvisualpage() == 0);
    setactivepage(5);
    CHECK(graphresult() == grError);
}

TEST_CASE("setpalette changes how the pixels drawn look, not the colour getpixel returns") {
    bgi_test::open_graphics();
    putpixel(0, 0, BLUE);
    CHECK(df::bgi::state().display_colors()[BLUE] == 0xFF0000AAu);
    setpalette(BLUE, EGA_RED);
    CHECK(getpixel(0, 0) == BLUE);
    CHECK(df::bgi::state().display_colors()[BLUE] == 0xFFAA0000u);
    palettetype p{};
    getpalette(&p);
    CHECK(p.size == 16);
    CHECK(p.colors[BLUE] == EGA_RED);
    CHECK(getdefaultpalette()->colors[BROWN] == EGA_BROWN);
    setallpalette(getdefaultpalette());
    CHECK(df::bgi::state().display_colors()[BLUE] == 0xFF0000AAu);
    setrgbpalette(EGA_BLUE, 255, 128, 0);
    CHECK(df::bgi::state().display_colors()[BLUE] == 0xFFFC8000u);
    setbkcolor(GREEN);
    CHECK(getbkcolor() == GREEN);
    CHECK(getpixel(5, 5) == BLACK); // the background is colour 0 whatever it looks like
    CHECK(df::bgi::state().display_colors()[0] == 0xFF00AA00u);
}

TEST_CASE("getimage and putimage: a round trip, and XOR_PUT twice restores") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, RED);
    bar(1, 1, 3, 2);
    putpixel(2, 1, YELLOW);
    const unsigned size = imagesize(0, 0, 4, 3);
    CHECK(size == 4 + 4 * 5 * 4);
    std::vector<unsigned char> image(size);
    getimage(0, 0, 4, 3, image.data());
    const std::string picture = art(0, 0, 4, 3);
    putimage(10, 10, image.data(), COPY_PUT);
    CHECK(art(10, 10, 14, 13) == picture);
    putimage(10, 10, image.data(), XOR_PUT);
    CHECK(art(10, 10, 14, 13) == ".....\n.....\n.....\n.....\n");
    putimage(10, 10, image.data(), NOT_PUT);
    CHECK(art(11, 11, 13, 11) == "B1B\n");
}

TEST_CASE("DFBGI_KEYS: characters, escapes, names and extended keys as DOS gives them") {
    std::string message;
    const auto keys = df::bgi::parse_keys("a\\n{ENTER}{UP}{WAIT:500}{F1}\\x41{ESC}", message);
    REQUIRE(keys);
    std::vector<int> codes;
    for (const auto& k : *keys) {
        codes.push_back(k.code);
    }
    CHECK(codes == std::vector<int>{'a', '\n', 13, 0, 72, 0, 59, 'A', 27});
    CHECK((*keys)[4].at_ms == 0);
    CHECK((*keys)[5].at_ms == 500);
    CHECK_FALSE(df::bgi::parse_keys("{NOPE}", message));
    CHECK(message.find("NOPE") != std::string::npos);
    CHECK_FALSE(df::bgi::parse_keys("\\q", message));
}

TEST_CASE("getch returns queued keys, extended keys as 0 then the scan code; kbhit tells") {
    bgi_test::open_graphics();
    auto& input = df::bgi::state().input;
    std::string message;
    const auto keys = df::bgi::parse_keys("x{LEFT}", message);
    REQUIRE(keys);
    for (const auto& k : *keys) {
        input.push_key(k);
    }
    CHECK(kbhit() == 1);
    CHECK(getch() == 'x');
    CHECK(getch() == 0);
    CHECK(getch() == KEY_LEFT);
    const unsigned long before = dfbgi_now_ms();
    CHECK(kbhit() == 0);
    CHECK(dfbgi_now_ms() > before); // the virtual clock moves on while a program polls
    delay(250);
    CHECK(dfbgi_now_ms() >= before + 250);
}

TEST_CASE("DFBGI_MOUSE clicks reach getmouseclick and dfbgi_mouse_state") {
    std::string message;
    const auto clicks = df::bgi::parse_clicks("10,20,1;30,40,2", message);
    REQUIRE(clicks);
    CHECK(clicks->size() == 2);
    CHECK((*clicks)[1] == df::bgi::Click{30, 40, df::bgi::Button::Right});
    CHECK_FALSE(df::bgi::parse_clicks("1,2,3", message));
    bgi_test::open_graphics();
    for (const auto& c : *clicks) {
        df::bgi::state().input.push_click(c);
    }
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 1);
    int x = 0, y = 0;
    getmouseclick(WM_LBUTTONDOWN, x, y);
    CHECK(x == 10);
    CHECK(y == 20);
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 0);
    clearmouseclick(WM_LBUTTONUP);
    int buttons = 0;
    CHECK(dfbgi_mouse_state(&x, &y, &buttons) == 1);
    CHECK(x == 30);
    CHECK(buttons == 2);
    dfbgi_mouse_state(&x, &y, &buttons);
    CHECK(buttons == 0); // released
}

TEST_CASE("random(n) is in 0 … n-1") {
    for (int i = 0; i < 1000; ++i) {
        const int r = random(7);
        CHECK(r >= 0);
        CHECK(r < 7);
    }
    CHECK(random(0) == 0);
}

TEST_CASE("randomize in a headless run seeds from the program clock: the same run draws the same") {
    // The tests run with DFBGI_HEADLESS=1, as graded programs do.
    REQUIRE(std::getenv("DFBGI_HEADLESS") != nullptr);
    bgi_test::open_graphics();
    const auto draw = [] {
        std::vector<int> values;
        for (int i = 0; i < 16; ++i) {
            values.push_back(random(1000));
        }
        return values;
    };
    randomize();
    const std::vector<int> first = draw();
    randomize(); // the clock has not moved: the same seed
    CHECK(draw() == first);
    delay(40); // the virtual clock moves: another seed
    randomize();
    CHECK(draw() != first);
}

TEST_CASE("Named segments: moving a segment redraws the page without redrawing by hand") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 0, 20, 3); // the background, in segment 0
    REQUIRE(dfbgi_create_segment(1) == 0);
    setfillstyle(SOLID_FILL, RED);
    bar(2, 6, 3, 7);
    REQUIRE(dfbgi_close_segment() == 0);
    CHECK(getpixel(2, 6) == RED);
    REQUIRE(dfbgi_set_segment_translation(1, 5, 0) == 0);
    CHECK(getpixel(2, 6) == BLACK);
    CHECK(getpixel(7, 6) == RED);
    CHECK(getpixel(0, 0) == BLUE); // what segment 0 drew before is the background
    REQUIRE(dfbgi_set_segment_visibility(1, 0) == 0);
    CHECK(getpixel(7, 6) == BLACK);
    CHECK(dfbgi_delete_segment(99) < 0);
    CHECK(graphresult() == grError);
    REQUIRE(dfbgi_delete_segment(1) == 0);
    CHECK(dfbgi_close_segment() == -1 - static_cast<int>(df::ErrorCode::NoSegmentOpen));
}

TEST_CASE("bgiout and outstreamxy draw what was written to the stream") {
    bgi_test::open_graphics();
    bgiout << "x=" << 42;
    outstreamxy(0, 0);
    CHECK(bgiout.str().empty());
    bool inked = false;
    for (int x = 0; x < 32; ++x) {
        for (int y = 0; y < 8; ++y) {
            inked = inked || getpixel(x, y) != 0;
        }
    }
    CHECK(inked);
}

TEST_CASE("Named segments: putimage COPY_PUT into a segment moves with it; clearviewport stays") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, RED);
    bar(1, 1, 3, 2);
    putpixel(2, 1, YELLOW);
    putpixel(3, 2, COLOR(1, 2, 3));
    std::vector<unsigned char> image(imagesize(0, 0, 4, 3));
    getimage(0, 0, 4, 3, image.data());
    const std::string picture = art(0, 0, 4, 3);
    cleardevice();
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 20, 30, 22); // the background
    REQUIRE(dfbgi_create_segment(1) == 0);
    setviewport(10, 10, 100, 100, 1);
    putimage(0, 0, image.data(), COPY_PUT);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    REQUIRE(dfbgi_close_segment() == 0);
    CHECK(art(10, 10, 14, 13) == picture);
    REQUIRE(dfbgi_set_segment_translation(1, 5, 0) == 0);
    CHECK(art(15, 10, 19, 13) == picture);
    CHECK(art(10, 10, 14, 13) == ".....\n.....\n.....\n.....\n");
    // Clipped by the viewport as putimage is.
    REQUIRE(dfbgi_create_segment(2) == 0);
    setviewport(40, 40, 41, 100, 1);
    putimage(0, 0, image.data(), COPY_PUT);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    REQUIRE(dfbgi_close_segment() == 0);
    CHECK(art(40, 41, 43, 41) == ".4..\n");
    // clearviewport is recorded too: a redraw keeps the cleared part of the background.
    setviewport(0, 21, 5, 21, 1);
    clearviewport();
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    CHECK(art(0, 20, 7, 22) == "11111111\n......11\n11111111\n");
    REQUIRE(dfbgi_set_segment_translation(1, 6, 0) == 0);
    CHECK(art(0, 20, 7, 22) == "11111111\n......11\n11111111\n");
    CHECK(art(16, 10, 20, 13) == picture);
    REQUIRE(dfbgi_delete_segment(1) == 0);
    REQUIRE(dfbgi_delete_segment(2) == 0);
}
