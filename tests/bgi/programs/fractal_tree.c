/* Generating fractal images: a recursive binary tree (each branch splits in two, shorter and
   turned) and the Sierpinski triangle by the chaos game with putpixel and random(). */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <stdlib.h>

void tree(double x, double y, double len, double angle, int depth)
{
    double x2 = x + len * cos(angle), y2 = y - len * sin(angle);
    if (depth == 0)
        return;
    setcolor(depth > 3 ? BROWN : LIGHTGREEN);
    line((int)x, (int)y, (int)x2, (int)y2);
    tree(x2, y2, len * 0.72, angle + 0.45, depth - 1);
    tree(x2, y2, len * 0.72, angle - 0.35, depth - 1);
}

void main()
{
    int gd = DETECT, gm, i, k;
    int vx[3] = { 460, 630, 545 }, vy[3] = { 420, 420, 250 };
    double px = 500, py = 400;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    tree(200, 460, 110, M_PI / 2, 11);
    for (i = 0; i < 20000; i++) {
        k = random(3);
        px = (px + vx[k]) / 2;
        py = (py + vy[k]) / 2;
        if (i > 10)
            putpixel((int)px, (int)py, LIGHTMAGENTA);
    }
    setcolor(WHITE);
    outtextxy(10, 10, "Fractals: a binary tree and the Sierpinski triangle");
    getch();
    closegraph();
}
