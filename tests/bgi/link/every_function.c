/* Every function and macro of graphics.h called once, from C (and, through
 * every_function_cpp.cpp, from C++): the whole Borland BGI list and the WinBGIm / libgraph
 * extensions declare, link and run. Headless; prints "every function ran" at the end. */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>

static void on_move(int x, int y) {
    (void)x;
    (void)y;
}

static int detect_nothing(void) {
    return 0;
}

int main(void) {
    int gd = DETECT, gm = 0, lo = 0, hi = 0, x = 0, y = 0, w = 0;
    int poly[] = {10, 10, 60, 10, 35, 40, 10, 10};
    char pattern[8] = {1, 2, 4, 8, 16, 32, 64, (char)128};
    char got[8];
    struct arccoordstype arcs;
    struct fillsettingstype fill;
    struct linesettingstype lines;
    struct textsettingstype text;
    struct viewporttype view;
    struct palettetype palette;
    struct palettetype* defaults;
    struct pointtype point = {1, 2};
    void* image;
    void* memory;

    registerbgidriver(EGAVGA_driver);
    registerbgifont(triplex_font);
    registerfarbgidriver(EGAVGA_driver_far);
    registerfarbgifont(sansserif_font_far);
    installuserdriver("SVGA", detect_nothing);
    installuserfont("LITT.CHR");
    setgraphbufsize(8192);
    detectgraph(&gd, &gm);
    gd = DETECT;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    if (graphresult() != grOk || gd != VGA || gm != VGAHI || getmaxx() != 639 || getmaxy() != 479 ||
        getmaxcolor() != 15) {
        printf("initgraph: %s\n", grapherrormsg(graphresult()));
        return 1;
    }
    getmoderange(VGA, &lo, &hi);
    printf("%s %s %d %d %d %d\n", getdrivername(), getmodename(getgraphmode()), lo, hi,
           getmaxmode(), getpalettesize());
    getaspectratio(&x, &y);
    setaspectratio(x, y);

    setcolor(YELLOW);
    setbkcolor(BLUE);
    setlinestyle(USERBIT_LINE, 0xF0F0, THICK_WIDTH);
    getlinesettings(&lines);
    setwritemode(XOR_PUT);
    line(0, 0, 100, 100);
    setwritemode(COPY_PUT);
    moveto(5, 5);
    lineto(50, 5);
    linerel(0, 20);
    moverel(5, 5);
    rectangle(200, 200, 300, 260);
    drawpoly(4, poly);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    circle(320, 240, 50);
    arc(320, 240, 0, 90, 60);
    getarccoords(&arcs);
    ellipse(320, 240, 0, 360, 80, 40);
    setfillstyle(XHATCH_FILL, GREEN);
    getfillsettings(&fill);
    fillellipse(100, 300, 30, 20);
    pieslice(400, 100, 45, 135, 40);
    sector(500, 100, 0, 270, 40, 20);
    setfillpattern(pattern, RED);
    getfillpattern(got);
    fillpoly(4, poly);
    bar(10, 400, 50, 450);
    bar3d(100, 400, 150, 450, 10, 1);
    setfillstyle(SOLID_FILL, CYAN);
    floodfill(320, 240, YELLOW);
    putpixel(point.x, point.y, getcolor());
    if (getpixel(point.x, point.y) != YELLOW || getx() != 55 || gety() != 30) {
        printf("getpixel %u, position %d,%d\n", getpixel(point.x, point.y), getx(), gety());
        return 1;
    }

    settextstyle(SANS_SERIF_FONT, HORIZ_DIR, 2);
    setusercharsize(1, 1, 1, 1);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    gettextsettings(&text);
    outtextxy(320, 20, "outtextxy");
    settextjustify(LEFT_TEXT, TOP_TEXT);
    moveto(0, 460);
    outtext("outtext");
    w = textwidth("outtext") + textheight("outtext");

    image = malloc(imagesize(0, 0, 20, 20));
    getimage(0, 0, 20, 20, image);
    putimage(600, 400, image, OR_PUT);
    free(image);
    memory = _graphgetmem(64);
    _graphfreemem(memory, 64);

    setviewport(10, 10, 200, 200, 1);
    getviewsettings(&view);
    clearviewport();
    setviewport(0, 0, getmaxx(), getmaxy(), 1);

    getpalette(&palette);
    defaults = getdefaultpalette();
    setpalette(1, defaults->colors[2]);
    setallpalette(&palette);
    setrgbpalette(2, 10, 20, 30);

    setactivepage(1);
    setvisualpage(0);
    swapbuffers();
    if (getactivepage() != 0 || getvisualpage() != 1) {
        printf("pages %d %d\n", getactivepage(), getvisualpage());
        return 1;
    }
    setactivepage(0);
    setvisualpage(0);
    putpixel(1, 1, COLOR(200, 100, 50));
    x = (int)getpixel(1, 1);
    if (!IS_RGB_COLOR(x) || IS_BGI_COLOR(x) || RED_VALUE(x) != 200 || GREEN_VALUE(x) != 100 ||
        BLUE_VALUE(x) != 50 || converttorgb(x) != x || getdisplaycolor(x) != x ||
        RGB(1, 2, 3) != COLOR(1, 2, 3)) {
        printf("RGB colours\n");
        return 1;
    }

    registermousehandler(WM_MOUSEMOVE, on_move);
    setmousequeuestatus(WM_LBUTTONDOWN, 1);
    if (ismouseclick(WM_LBUTTONDOWN)) {
        getmouseclick(WM_LBUTTONDOWN, &x, &y);
    }
    clearmouseclick(WM_LBUTTONDOWN);
    x = mousex() + mousey();
    setcurrentwindow(getcurrentwindow());
    x = getwindowwidth() + getwindowheight() + getmaxwidth() + getmaxheight();
    setrefreshingbgi(getrefreshingbgi());
    refreshallbgi();
    refreshbgi(0, 0, 10, 10);
    clearresizeevent();
    x = isresizeevent();
    writeimagefile("bgi_every_function.bmp", 0, 0, 99, 99, 1, NULL);
    readimagefile("bgi_every_function.bmp", 100, 100, 149, 149);
    printimage("BGI", 7.0, 0.75, 0.75, 0, 0, 100, 100, 1, NULL);
    showerrorbox("showerrorbox: a message on stderr");

    x = random(10) + w;
    randomize();
    delay(10);
    if (kbhit()) {
        getch();
    }
    graphdefaults();
    restorecrtmode();
    setgraphmode(VGAMED);
    if (getmaxy() != 349) {
        printf("setgraphmode: getmaxy %d\n", getmaxy());
        return 1;
    }
    cleardevice();
    closegraph();

    x = initwindow(320, 200, "again", 0, 0, 0, 1) + VGAMAX + CURRENT_WINDOW + ALL_WINDOWS +
        NO_CURRENT_WINDOW + KEY_UP + KEY_F10;
    closegraph();
    printf("every function ran\n");
    return 0;
}
