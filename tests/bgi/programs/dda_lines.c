/* DDA line drawing in all four quadrants: solid, dotted, dashed and dash-dot lines.
   Lab exercise: "Draw lines using the DDA algorithm; dotted, dashed and solid lines". */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>
#include <dos.h>

#define SOLID 0
#define DOTTED 1
#define DASHED 2
#define DASHDOT 3

int mx, my;

/* a pixel in the coordinates of the drawing: origin at the centre, y up */
void plot(int x, int y, int c)
{
    putpixel(mx + x, my - y, c);
}

int visible(int i, int style)
{
    switch (style) {
    case DOTTED: return i % 4 == 0;
    case DASHED: return i % 12 < 8;
    case DASHDOT: return i % 16 < 8 || i % 16 == 11;
    }
    return 1;
}

void ddaline(int x1, int y1, int x2, int y2, int style, int c)
{
    float x, y, xinc, yinc;
    int dx, dy, steps, i;

    dx = x2 - x1;
    dy = y2 - y1;
    steps = abs(dx) > abs(dy) ? abs(dx) : abs(dy);
    xinc = dx / (float)steps;
    yinc = dy / (float)steps;
    x = x1;
    y = y1;
    for (i = 0; i <= steps; i++) {
        if (visible(i, style))
            plot((int)floor(x + 0.5), (int)floor(y + 0.5), c);
        x += xinc;
        y += yinc;
    }
}

void main()
{
    int gd = DETECT, gm, i;
    int ends[4][2] = { { 250, 170 }, { -250, 170 }, { -250, -170 }, { 250, -170 } };
    int colors[4] = { WHITE, LIGHTGREEN, YELLOW, LIGHTCYAN };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    mx = getmaxx() / 2;
    my = getmaxy() / 2;

    ddaline(-300, 0, 300, 0, SOLID, DARKGRAY);
    ddaline(0, -220, 0, 220, SOLID, DARKGRAY);

    for (i = 0; i < 4; i++) {
        /* a steep and a shallow line in every quadrant, in the quadrant's style */
        ddaline(0, 0, ends[i][0], ends[i][1], i, colors[i]);
        ddaline(0, 0, ends[i][0] / 3, ends[i][1], i, colors[i]);
        ddaline(0, 0, ends[i][0], ends[i][1] / 4, i, colors[i]);
        delay(100);
    }
    setcolor(WHITE);
    outtextxy(mx + 120, my - 200, "I: solid");
    outtextxy(mx - 220, my - 200, "II: dotted");
    outtextxy(mx - 220, my + 190, "III: dashed");
    outtextxy(mx + 120, my + 190, "IV: dash-dot");
    outtextxy(10, 10, "DDA line drawing");
    getch();
    closegraph();
}
