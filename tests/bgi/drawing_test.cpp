// The drawing functions against the Borland reference's documented behaviour: the current
// position, arc coordinates, viewport-relative coordinates and clipping, what getpixel sees
// after each primitive, fill patterns, write modes.
#include "bgi_checks.hpp"

#include <catch2/catch.hpp>

using bgi_test::art;

TEST_CASE("lineto, linerel, moveto and moverel move the current position; line does not") {
    bgi_test::open_graphics();
    CHECK(getx() == 0);
    CHECK(gety() == 0);
    moveto(10, 20);
    CHECK(getx() == 10);
    CHECK(gety() == 20);
    lineto(30, 25);
    CHECK(getx() == 30);
    CHECK(gety() == 25);
    linerel(-5, 10);
    CHECK(getx() == 25);
    CHECK(gety() == 35);
    moverel(1, -1);
    CHECK(getx() == 26);
    CHECK(gety() == 34);
    line(100, 100, 200, 200);
    CHECK(getx() == 26);
    CHECK(gety() == 34);
    CHECK(getpixel(10, 20) == WHITE);
    CHECK(getpixel(30, 25) == WHITE);
    CHECK(getpixel(25, 35) == WHITE);
}

TEST_CASE("outtext moves the current position by textwidth for left-justified horizontal text") {
    bgi_test::open_graphics();
    moveto(5, 5);
    outtext("abc");
    CHECK(getx() == 5 + 24);
    CHECK(gety() == 5);
    settextjustify(CENTER_TEXT, TOP_TEXT);
    outtext("abc");
    CHECK(getx() == 29);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    outtext("abc");
    CHECK(getx() == 29);
}

TEST_CASE("getarccoords after arc, circle, ellipse and pieslice") {
    bgi_test::open_graphics();
    arccoordstype a{};
    arc(100, 100, 0, 90, 50);
    getarccoords(&a);
    CHECK(a.x == 100);
    CHECK(a.y == 100);
    CHECK(a.xstart == 150);
    CHECK(a.ystart == 100);
    CHECK(a.xend == 100);
    CHECK(a.yend == 50); // 90° is up on the screen
    CHECK(getpixel(150, 100) == WHITE);
    CHECK(getpixel(100, 50) == WHITE);
    CHECK(getpixel(100, 150) == BLACK); // the lower half is not drawn

    ellipse(300, 200, 180, 270, 40, 20);
    getarccoords(&a);
    CHECK(a.xstart == 260);
    CHECK(a.ystart == 200);
    CHECK(a.xend == 300);
    CHECK(a.yend == 220);
    CHECK(getpixel(260, 200) == WHITE);
    CHECK(getpixel(300, 220) == WHITE);
    CHECK(getpixel(340, 200) == BLACK);

    pieslice(400, 300, 45, 135, 30);
    getarccoords(&a);
    CHECK(a.xstart == 421);
    CHECK(a.ystart == 279);
    CHECK(a.xend == 379);
    CHECK(a.yend == 279);
    CHECK(getpixel(400, 285) == WHITE); // inside the slice, solid white fill
    CHECK(getpixel(400, 315) == BLACK);

    circle(50, 400, 10);
    getarccoords(&a);
    CHECK(a.x == 50);
    CHECK(a.y == 400);
    CHECK(a.xstart == 60);
    CHECK(a.xend == 60);
}

TEST_CASE("Coordinates are relative to the viewport, which clips when clipping is on") {
    bgi_test::open_graphics();
    setviewport(10, 10, 19, 14, 1);
    viewporttype v{};
    getviewsettings(&v);
    CHECK(v.left == 10);
    CHECK(v.top == 10);
    CHECK(v.right == 19);
    CHECK(v.bottom == 14);
    CHECK(v.clip == 1);
    line(-5, 2, 30, 2);
    putpixel(0, 0, RED);
    putpixel(12, 0, RED); // outside the viewport: clipped
    CHECK(getpixel(0, 0) == RED);
    CHECK(art(8, 9, 21, 15) == "..............\n"
                               "..4...........\n"
                               "..............\n"
                               "..FFFFFFFFFF..\n"
                               "..............\n"
                               "..............\n"
                               "..............\n");
    setviewport(10, 10, 19, 14, 0);
    line(-2, 4, 13, 4);
    CHECK(art(8, 14, 23, 14) == "FFFFFFFFFFFFFFFF\n");
    CHECK(getx() == 0); // setviewport moves the current position to the viewport's origin
}

TEST_CASE("Each primitive is what getpixel sees afterwards") {
    bgi_test::open_graphics();
    SECTION("rectangle") {
        setcolor(LIGHTGREEN);
        rectangle(1, 1, 5, 3);
        CHECK(art(0, 0, 6, 4) == ".......\n"
                                 ".AAAAA.\n"
                                 ".A...A.\n"
                                 ".AAAAA.\n"
                                 ".......\n");
    }
    SECTION("bar fills its corners inclusively without an outline") {
        setcolor(WHITE);
        setfillstyle(SOLID_FILL, RED);
        bar(1, 1, 4, 2);
        CHECK(art(0, 0, 5, 3) == "......\n"
                                 ".4444.\n"
                                 ".4444.\n"
                                 "......\n");
    }
    SECTION("circle") {
        circle(5, 5, 3);
        CHECK(art(1, 1, 9, 9) == ".........\n"
                                 "...FFF...\n"
                                 "..F...F..\n"
                                 ".F.....F.\n"
                                 ".F.....F.\n"
                                 ".F.....F.\n"
                                 "..F...F..\n"
                                 "...FFF...\n"
                                 ".........\n");
    }
    SECTION("fillpoly fills in the fill colour and outlines in the drawing colour") {
        setcolor(YELLOW);
        setfillstyle(SOLID_FILL, BLUE);
        const int points[] = {1, 1, 6, 1, 6, 4, 1, 4};
        fillpoly(4, points);
        CHECK(art(0, 0, 7, 5) == "........\n"
                                 ".EEEEEE.\n"
                                 ".E1111E.\n"
                                 ".E1111E.\n"
                                 ".EEEEEE.\n"
                                 "........\n");
    }
    SECTION("drawpoly draws the open polyline") {
        const int points[] = {1, 1, 4, 1, 4, 3};
        drawpoly(3, points);
        CHECK(art(0, 0, 5, 4) == "......\n"
                                 ".FFFF.\n"
                                 "....F.\n"
                                 "....F.\n"
                                 "......\n");
    }
    SECTION("bar3d: the front outlined and filled, the depth lines up and right") {
        setfillstyle(SOLID_FILL, GREEN);
        bar3d(2, 4, 6, 7, 2, 1);
        CHECK(art(0, 0, 9, 8) == "..........\n"
                                 "..........\n"
                                 "....FFFFF.\n"
                                 "...F...FF.\n"
                                 "..FFFFF.F.\n"
                                 "..F222F.F.\n"
                                 "..F222FF..\n"
                                 "..FFFFF...\n"
                                 "..........\n");
    }
    SECTION("floodfill fills up to the border colour") {
        setcolor(WHITE);
        rectangle(0, 0, 6, 4);
        line(3, 0, 3, 4);
        setfillstyle(SOLID_FILL, CYAN);
        floodfill(1, 1, WHITE);
        CHECK(art(0, 0, 6, 4) == "FFFFFFF\n"
                                 "F33F..F\n"
                                 "F33F..F\n"
                                 "F33F..F\n"
                                 "FFFFFFF\n");
    }
    SECTION("putpixel and getpixel agree on every colour") {
        for (int c = 0; c < 16; ++c) {
            putpixel(c, 0, c);
        }
        for (int c = 0; c < 16; ++c) {
            CHECK(getpixel(c, 0) == static_cast<unsigned>(c));
        }
        putpixel(0, 1, COLOR(10, 20, 30));
        CHECK(getpixel(0, 1) == static_cast<unsigned>(COLOR(10, 20, 30)));
    }
}

TEST_CASE("Line styles: dotted, dashed and the user pattern, and thick lines") {
    bgi_test::open_graphics();
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    line(0, 0, 15, 0);
    setlinestyle(USERBIT_LINE, 0xF0F0, NORM_WIDTH);
    line(0, 1, 15, 1);
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    line(0, 4, 15, 4);
    CHECK(art(0, 0, 15, 6) == "FF..FF..FF..FF..\n"
                              "FFFF....FFFF....\n"
                              "................\n"
                              "FFFFFFFFFFFFFFFF\n"
                              "FFFFFFFFFFFFFFFF\n"
                              "FFFFFFFFFFFFFFFF\n"
                              "................\n");
    linesettingstype s{};
    getlinesettings(&s);
    CHECK(s.linestyle == SOLID_LINE);
    CHECK(s.thickness == THICK_WIDTH);
    setlinestyle(7, 0, 1);
    CHECK(graphresult() == grError);
}

TEST_CASE("Fill patterns: the predefined ones and setfillpattern") {
    bgi_test::open_graphics();
    setfillstyle(LINE_FILL, RED);
    bar(0, 0, 7, 3);
    fillsettingstype f{};
    getfillsettings(&f);
    CHECK(f.pattern == LINE_FILL);
    CHECK(f.color == RED);
    // LINE_FILL: two rows set, two clear (Borland's 0xFF 0xFF 0x00 0x00 …), anchored to the
    // screen's top-left.
    CHECK(art(0, 0, 7, 3) == "44444444\n"
                             "44444444\n"
                             "........\n"
                             "........\n");
    const char pattern[8] = {static_cast<char>(0xAA), 0x55, static_cast<char>(0xAA), 0x55,
                             static_cast<char>(0xAA), 0x55, static_cast<char>(0xAA), 0x55};
    setfillpattern(pattern, YELLOW);
    bar(8, 0, 15, 1);
    CHECK(art(8, 0, 15, 1) == "E.E.E.E.\n"
                              ".E.E.E.E\n");
    char back[8] = {};
    getfillpattern(back);
    CHECK(back[1] == 0x55);
    getfillsettings(&f);
    CHECK(f.pattern == USER_FILL);
    setfillstyle(EMPTY_FILL, RED);
    bar(8, 0, 15, 1);
    CHECK(art(8, 0, 15, 1) == "........\n"
                              "........\n");
}

TEST_CASE("XOR_PUT: a line drawn twice leaves the picture as it was (rubber-band lines)") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 0, 9, 2);
    const std::string before = art(0, 0, 9, 2);
    setwritemode(XOR_PUT);
    setcolor(YELLOW);
    line(0, 1, 9, 1);
    CHECK(art(0, 1, 9, 1) == "FFFFFFFFFF\n"); // 1 xor 14 = 15
    line(0, 1, 9, 1);
    CHECK(art(0, 0, 9, 2) == before);
    setwritemode(COPY_PUT);
    line(0, 1, 9, 1);
    CHECK(art(0, 1, 9, 1) == "EEEEEEEEEE\n");
}

TEST_CASE("cleardevice and clearviewport clear to the background colour") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, RED);
    bar(0, 0, 20, 20);
    setviewport(5, 5, 9, 9, 1);
    clearviewport();
    CHECK(getpixel(0, 0) == BLACK);
    CHECK(getpixel(-1, -1) == RED);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    moveto(3, 3);
    cleardevice();
    CHECK(getpixel(0, 0) == BLACK);
    CHECK(getx() == 0);
}

TEST_CASE("A program that clears and redraws forever keeps the display file small") {
    bgi_test::open_graphics();
    for (int frame = 0; frame < 200; ++frame) {
        cleardevice();
        for (int i = 0; i < 100; ++i) {
            line(i, 0, i, 100);
        }
    }
    CHECK(df::bgi::state().file.free_index() < 1000);
    // And one that never clears stays bounded too: the drawn instructions are dropped.
    for (int i = 0; i < 700000; ++i) {
        putpixel(i % 640, i % 480, i & 15);
    }
    CHECK(getpixel(1, 1) == 1);
    CHECK(df::bgi::state().file.free_index() <= (std::size_t{1} << 18) + 2048);
}
