/* Reflection of a flag-shaped polygon about the x axis, the y axis, the origin and the line
   y = x, with the axes through the centre of the screen. */
#include <graphics.h>
#include <conio.h>

int n = 6;
int fx[6] = { 20, 20, 90, 60, 90, 20 };
int fy[6] = { 110, 200, 200, 175, 150, 150 };

void show(int sx, int sy, int swap, int color)
{
    int i, p[14], x, y, t;
    for (i = 0; i < n; i++) {
        x = fx[i] * sx;
        y = fy[i] * sy;
        if (swap) {
            t = x; x = y; y = t;
        }
        p[2 * i] = 320 + x;
        p[2 * i + 1] = 240 - y;
    }
    p[2 * n] = p[0];
    p[2 * n + 1] = p[1];
    setcolor(color);
    setfillstyle(SOLID_FILL, color);
    fillpoly(n, p);
}

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(DARKGRAY);
    line(0, 240, 639, 240);
    line(320, 0, 320, 479);
    line(100, 460, 560, 0); /* y = x */
    show(1, 1, 0, WHITE);        /* the object */
    show(1, -1, 0, LIGHTRED);    /* about the x axis */
    show(-1, 1, 0, LIGHTGREEN);  /* about the y axis */
    show(-1, -1, 0, LIGHTBLUE);  /* about the origin */
    show(1, 1, 1, YELLOW);       /* about y = x */
    outtextxy(10, 10, "Reflection: x axis, y axis, origin, y = x");
    getch();
    closegraph();
}
