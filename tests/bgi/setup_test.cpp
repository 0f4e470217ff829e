// initgraph and friends: DETECT, drivers and modes, graphresult codes, Borland's messages.
#include "bgi_checks.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <string>

TEST_CASE("initgraph with DETECT gives VGA VGAHI, 640x480, 16 colours") {
    setenv("DFBGI_HEADLESS", "1", 1);
    int gd = DETECT, gm = -5;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    CHECK(graphresult() == grOk);
    CHECK(gd == VGA);
    CHECK(gm == VGAHI);
    CHECK(getmaxx() == 639);
    CHECK(getmaxy() == 479);
    CHECK(getmaxcolor() == 15);
    CHECK(getgraphmode() == VGAHI);
    CHECK(getmaxmode() == 2);
    CHECK(std::string(getdrivername()) == "EGAVGA");
    CHECK(std::string(getmodename(VGAHI)) == "640 x 480 VGA");
    CHECK(dfbgi_is_headless() == 1);
    closegraph();
}

TEST_CASE("initgraph ignores the driver path whatever it holds, and other VGA modes size the "
          "screen") {
    setenv("DFBGI_HEADLESS", "1", 1);
    int gd = VGA, gm = VGAMED;
    initgraph(&gd, &gm, nullptr);
    CHECK(graphresult() == grOk);
    CHECK(getmaxy() == 349);
    gd = VGA;
    gm = VGAMAX;
    initgraph(&gd, &gm, "\\\\no\\such\\dir");
    CHECK(getmaxx() == 1023);
    CHECK(getmaxy() == 767);
    closegraph();
}

TEST_CASE("initgraph with a bad mode or driver fails with Borland's codes") {
    setenv("DFBGI_HEADLESS", "1", 1);
    int gd = VGA, gm = 7;
    initgraph(&gd, &gm, "");
    CHECK(graphresult() == grInvalidMode);
    CHECK(graphresult() == grOk); // graphresult resets the code
    gd = 42;
    gm = 0;
    initgraph(&gd, &gm, "");
    CHECK(graphresult() == grInvalidDriver);
}

TEST_CASE("Drawing before initgraph sets grNoInitGraph") {
    closegraph();
    line(0, 0, 10, 10);
    CHECK(graphresult() == grNoInitGraph);
}

TEST_CASE("grapherrormsg gives Borland's messages") {
    CHECK(std::string(grapherrormsg(grOk)) == "No error");
    CHECK(std::string(grapherrormsg(grNoInitGraph)) ==
          "(BGI) graphics not installed (use initgraph)");
    CHECK(std::string(grapherrormsg(grNotDetected)) == "Graphics hardware not detected");
    CHECK(std::string(grapherrormsg(grFileNotFound)) == "Device driver file not found");
    CHECK(std::string(grapherrormsg(grInvalidMode)) == "Invalid graphics mode for selected driver");
    CHECK(std::string(grapherrormsg(grError)) == "Graphics error");
    CHECK(std::string(grapherrormsg(grInvalidFontNum)) == "Invalid font number");
}

TEST_CASE("getmoderange and the aspect ratio") {
    int lo = 0, hi = 0;
    getmoderange(VGA, &lo, &hi);
    CHECK(lo == VGALO);
    CHECK(hi == VGAHI);
    getmoderange(CGA, &lo, &hi);
    CHECK(lo == 0);
    CHECK(hi == 4);
    getmoderange(99, &lo, &hi);
    CHECK(lo == -1);
    CHECK(hi == -1);
    CHECK(graphresult() == grInvalidDriver);
    bgi_test::open_graphics();
    int xasp = 0, yasp = 0;
    getaspectratio(&xasp, &yasp);
    CHECK(xasp == 10000);
    CHECK(yasp == 10000);
}

TEST_CASE("setgraphmode starts afresh in the new mode; the user driver and font calls are "
          "accepted") {
    bgi_test::open_graphics();
    setcolor(RED);
    setgraphmode(VGAMED);
    CHECK(graphresult() == grOk);
    CHECK(getmaxy() == 349);
    CHECK(getcolor() == WHITE);
    CHECK(registerbgidriver(EGAVGA_driver) >= 0);
    CHECK(registerbgifont(triplex_font) >= 0);
    CHECK(installuserfont("LITT.CHR") >= 0);
    CHECK(installuserdriver("SVGA", nullptr) >= 0);
    restorecrtmode();
    setgraphmode(VGAHI);
    CHECK(getmaxy() == 479);
}

TEST_CASE("initwindow opens a window of the size asked for") {
    setenv("DFBGI_HEADLESS", "1", 1);
    CHECK(initwindow(320, 200, "test") == 0);
    CHECK(getmaxx() == 319);
    CHECK(getmaxy() == 199);
    CHECK(getwindowwidth() == 320);
    closegraph(ALL_WINDOWS);
}
