/* Line, circle and ellipse attributes with the BGI's own primitives: ellipse arcs, fillellipse,
   sector and pieslice in several fill styles, arcs with getarccoords joined by lines. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    struct arccoordstype a;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(WHITE);
    ellipse(110, 100, 0, 360, 90, 50);
    setcolor(LIGHTGREEN);
    ellipse(110, 100, 30, 150, 70, 30);
    setfillstyle(SOLID_FILL, BLUE);
    setcolor(LIGHTBLUE);
    fillellipse(320, 100, 90, 45);
    setfillstyle(HATCH_FILL, RED);
    setcolor(YELLOW);
    sector(530, 100, 45, 315, 90, 60);

    setfillstyle(SLASH_FILL, GREEN);
    pieslice(110, 320, 0, 270, 80);
    setfillstyle(XHATCH_FILL, MAGENTA);
    pieslice(110, 320, 270, 360, 95);

    setcolor(LIGHTCYAN);
    arc(330, 320, 20, 160, 100);
    getarccoords(&a);
    line(a.xstart, a.ystart, a.x, a.y);
    setcolor(LIGHTRED);
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    arc(330, 340, 200, 340, 80);
    getarccoords(&a);
    line(a.xstart, a.ystart, a.xend, a.yend);

    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(WHITE);
    setfillstyle(INTERLEAVE_FILL, CYAN);
    fillellipse(540, 330, 60, 100);
    outtextxy(10, 460, "ellipse, fillellipse, sector, pieslice, arc + getarccoords");
    getch();
    closegraph();
}
