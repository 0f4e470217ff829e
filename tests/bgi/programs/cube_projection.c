/* Three-dimensional objects on a two-dimensional screen: a cube in parallel (oblique
   cavalier) projection, the same cube in perspective projection, and bar3d. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

double cube[8][3] = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 },
                      { -1, -1, 1 },  { 1, -1, 1 },  { 1, 1, 1 },  { -1, 1, 1 } };
int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 },
                     { 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

void draw(int sx[8], int sy[8], int color)
{
    int i;
    setcolor(color);
    for (i = 0; i < 12; i++)
        line(sx[edges[i][0]], sy[edges[i][0]], sx[edges[i][1]], sy[edges[i][1]]);
}

void main()
{
    int gd = DETECT, gm, i, sx[8], sy[8];
    double s = 60, d = 4; /* size; viewer distance for the perspective */
    initgraph(&gd, &gm, "C:\\TC\\BGI");

    /* oblique: x' = x + z cos(45) / 2, y' = y + z sin(45) / 2 */
    for (i = 0; i < 8; i++) {
        sx[i] = 160 + (int)floor(s * (cube[i][0] + cube[i][2] * 0.3536) + 0.5);
        sy[i] = 200 - (int)floor(s * (cube[i][1] + cube[i][2] * 0.3536) + 0.5);
    }
    draw(sx, sy, LIGHTGREEN);
    outtextxy(100, 320, "parallel (oblique)");

    /* perspective: viewed from z = -d, turned 30 degrees about y and 20 about x */
    for (i = 0; i < 8; i++) {
        double a = 30 * M_PI / 180, b = 20 * M_PI / 180;
        double x = cube[i][0] * cos(a) + cube[i][2] * sin(a);
        double z = -cube[i][0] * sin(a) + cube[i][2] * cos(a);
        double y = cube[i][1] * cos(b) - z * sin(b);
        z = cube[i][1] * sin(b) + z * cos(b);
        sx[i] = 470 + (int)floor(s * 2.2 * x / (z + d) + 0.5);
        sy[i] = 200 - (int)floor(s * 2.2 * y / (z + d) + 0.5);
    }
    draw(sx, sy, LIGHTCYAN);
    outtextxy(400, 320, "perspective");

    setfillstyle(CLOSE_DOT_FILL, YELLOW);
    setcolor(YELLOW);
    bar3d(100, 380, 300, 440, 25, 1);
    bar3d(380, 400, 560, 440, 15, 1);
    getch();
    closegraph();
}
