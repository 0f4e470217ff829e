/* Bresenham's line algorithm for every slope (all eight octants), solid, dotted and dashed.
   Lab exercise: "Bresenham's line drawing algorithm" with s1/s2 and the decision parameter. */
#include <graphics.h>
#include <conio.h>
#include <stdlib.h>

int sign(int v)
{
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

/* style: 0 solid, 1 dotted, 2 dashed */
void bresline(int x1, int y1, int x2, int y2, int color, int style)
{
    int dx = abs(x2 - x1), dy = abs(y2 - y1);
    int s1 = sign(x2 - x1), s2 = sign(y2 - y1);
    int swap = 0, temp, p, i, x = x1, y = y1;

    if (dy > dx) {
        temp = dx; dx = dy; dy = temp;
        swap = 1;
    }
    p = 2 * dy - dx;
    for (i = 0; i <= dx; i++) {
        if (style == 0 || (style == 1 && i % 3 == 0) || (style == 2 && i % 10 < 6))
            putpixel(x, y, color);
        while (p >= 0) {
            p = p - 2 * dx;
            if (swap) x += s1; else y += s2;
        }
        p = p + 2 * dy;
        if (swap) y += s2; else x += s1;
    }
}

void main()
{
    int gd = DETECT, gm;
    int cx = 320, cy = 240, k;
    int pts[16][2] = { { 200, 60 }, { 200, -60 }, { -200, 60 }, { -200, -60 },
                       { 60, 200 }, { 60, -200 }, { -60, 200 }, { -60, -200 },
                       { 200, 0 }, { -200, 0 }, { 0, 200 }, { 0, -200 },
                       { 150, 150 }, { -150, 150 }, { 150, -150 }, { -150, -150 } };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (k = 0; k < 16; k++)
        bresline(cx, cy, cx + pts[k][0], cy + pts[k][1], 9 + k % 6, k % 3);
    rectangle(cx - 210, cy - 210, cx + 210, cy + 210);
    outtextxy(10, 10, "Bresenham: 16 directions, solid / dotted / dashed");
    getch();
    closegraph();
}
