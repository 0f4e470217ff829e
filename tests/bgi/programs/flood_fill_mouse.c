/* Flood fill (4-connected, recursive on a small explicit stack) where the user clicks: the
   mouse through INT 33h (dos.h int86), as in the lab's "fill the region the mouse points at". */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <stdlib.h>

union REGS in, out;

int initmouse(void)
{
    in.x.ax = 0;
    int86(0x33, &in, &out);
    return out.x.ax;
}

void showmouse(void)
{
    in.x.ax = 1;
    int86(0x33, &in, &out);
}

void getmouse(int *x, int *y, int *b)
{
    in.x.ax = 3;
    int86(0x33, &in, &out);
    *b = out.x.bx;
    *x = out.x.cx;
    *y = out.x.dx;
}

/* flood fill: replace old_color by fill_color from (x, y) on, 4-connected */
int stack_x[100000], stack_y[100000];

void floodfill4(int x, int y, int fill_color, int old_color)
{
    int top = 0;
    stack_x[top] = x;
    stack_y[top] = y;
    top++;
    while (top > 0) {
        top--;
        x = stack_x[top];
        y = stack_y[top];
        if (x < 0 || y < 0 || x > getmaxx() || y > getmaxy())
            continue;
        if (getpixel(x, y) != old_color)
            continue;
        putpixel(x, y, fill_color);
        if (top + 4 < 100000) {
            stack_x[top] = x + 1; stack_y[top++] = y;
            stack_x[top] = x - 1; stack_y[top++] = y;
            stack_x[top] = x; stack_y[top++] = y + 1;
            stack_x[top] = x; stack_y[top++] = y - 1;
        }
    }
}

void main()
{
    int gd = DETECT, gm, x, y, b, fills = 0;
    int colors[] = { LIGHTRED, LIGHTGREEN, YELLOW, LIGHTBLUE };
    int tri[] = { 420, 80, 580, 80, 500, 200, 420, 80 };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    if (!initmouse()) {
        outtextxy(10, 10, "no mouse driver");
        getch();
        return;
    }
    setcolor(WHITE);
    rectangle(50, 50, 250, 200);
    circle(320, 300, 90);
    drawpoly(4, tri);
    rectangle(100, 300, 180, 420);
    line(100, 360, 180, 360);
    outtextxy(10, 460, "click inside a shape to flood fill it; 4 fills end the program");
    showmouse();
    while (fills < 4) {
        getmouse(&x, &y, &b);
        if (b & 1) {
            floodfill4(x, y, colors[fills], getpixel(x, y));
            fills++;
            while (b & 1)
                getmouse(&x, &y, &b); /* wait for the release */
        }
    }
    getch();
    closegraph();
}
