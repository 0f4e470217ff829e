/* Rotation of a square about an arbitrary pivot: translate the pivot to the origin, rotate by
   the angle, translate back; a fan of copies every 30 degrees around the pivot. */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <dos.h>

#define PI 3.14159265

int sq[4][2] = { { 400, 200 }, { 480, 200 }, { 480, 280 }, { 400, 280 } };

void rotate_draw(double deg, int px, int py, int color)
{
    int i, p[10];
    double a = deg * PI / 180.0, x, y;
    for (i = 0; i < 4; i++) {
        x = sq[i][0] - px;
        y = sq[i][1] - py;
        /* counter-clockwise on the screen, where y grows downwards */
        p[2 * i] = (int)floor(px + x * cos(a) + y * sin(a) + 0.5);
        p[2 * i + 1] = (int)floor(py - x * sin(a) + y * cos(a) + 0.5);
    }
    p[8] = p[0];
    p[9] = p[1];
    setcolor(color);
    drawpoly(5, p);
}

void main()
{
    int gd = DETECT, gm, angle;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(YELLOW);
    circle(320, 240, 4);
    outtextxy(300, 250, "pivot");
    for (angle = 0; angle < 360; angle += 30) {
        rotate_draw(angle, 320, 240, angle == 0 ? WHITE : 1 + angle / 30);
        delay(50);
    }
    outtextxy(10, 10, "Rotation about a pivot point, every 30 degrees");
    getch();
    closegraph();
}
