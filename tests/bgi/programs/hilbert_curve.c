/* The Hilbert curve of order 5 by recursion with moveto/lineto: the four sub-curves turned
   left, straight, straight and right (the L-system A -> +BF-AFA-FB+). */
#include <graphics.h>
#include <conio.h>

int x = 0, y = 0, step = 14, dir = 0; /* 0 right, 1 up, 2 left, 3 down */

void forward(void)
{
    int dx[4] = { 1, 0, -1, 0 }, dy[4] = { 0, -1, 0, 1 };
    x += dx[dir] * step;
    y += dy[dir] * step;
    lineto(x, y);
}

void turn(int by)
{
    dir = (dir + by + 4) % 4;
}

void hilbert(int order, int angle)
{
    if (order == 0)
        return;
    turn(angle);
    hilbert(order - 1, -angle);
    forward();
    turn(-angle);
    hilbert(order - 1, angle);
    forward();
    hilbert(order - 1, angle);
    turn(-angle);
    forward();
    hilbert(order - 1, -angle);
    turn(angle);
}

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    x = 100;
    y = 460;
    moveto(x, y);
    setcolor(LIGHTMAGENTA);
    hilbert(5, 1);
    setcolor(WHITE);
    outtextxy(10, 10, "Hilbert curve, order 5");
    getch();
    closegraph();
}
