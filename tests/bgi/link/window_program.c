/* A picture drawn as a lab program draws it (lines and styles, circles, fills, text, a palette
 * change, a delay), then an endless wait for a key. In a window the time cap (DFBGI_MAX_MS)
 * ends it; headless, the end of the scripted keys does. Says "drawn" on stdout once the
 * picture is complete, so that the window test can take its screenshot. */
#include <graphics.h>
#include <stdio.h>

int main(void) {
    int gd = DETECT, gm, i;
    int triangle[] = {420, 300, 560, 300, 490, 200, 420, 300};
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setbkcolor(BLUE);
    setcolor(YELLOW);
    rectangle(10, 10, getmaxx() - 10, getmaxy() - 10);
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    for (i = 0; i < 8; ++i) {
        line(40, 40 + 20 * i, 300, 60 + 20 * i);
    }
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    setcolor(LIGHTGREEN);
    circle(200, 320, 80);
    delay(100);
    setfillstyle(HATCH_FILL, LIGHTRED);
    fillpoly(4, triangle);
    setfillstyle(SOLID_FILL, MAGENTA);
    pieslice(500, 120, 30, 300, 60);
    setcolor(WHITE);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(40, 420, "BGI in a window");
    setpalette(LIGHTGREEN, EGA_BROWN);
    delay(100);
    printf("drawn\n");
    fflush(stdout);
    while (getch() != 27) {
    }
    closegraph();
    return 0;
}
