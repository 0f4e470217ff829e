/* Boundary fill (4-connected, iterative: an 8-connected fill would leak through the diagonal
   steps of the 8-connected outlines) seeded from a cursor moved with the arrow keys: ENTER
   fills the region around the cursor up to the boundary colour, ESC ends. */
#include <graphics.h>
#include <conio.h>
#include <stdlib.h>

#define ESC 27
#define ENTER 13

typedef struct { short x, y; } seed;

void boundaryfill4(int x, int y, int fill, int boundary)
{
    seed *stack = (seed *)malloc(sizeof(seed) * 640L * 480L);
    long top = 0;
    int c, k;
    static int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
    stack[top].x = x; stack[top].y = y; top++;
    while (top > 0) {
        top--;
        x = stack[top].x;
        y = stack[top].y;
        c = getpixel(x, y);
        if (c == boundary || c == fill)
            continue;
        putpixel(x, y, fill);
        for (k = 0; k < 4; k++)
            if (x + dx[k] >= 0 && x + dx[k] <= getmaxx() && y + dy[k] >= 0 &&
                y + dy[k] <= getmaxy() && top < 640L * 480L) {
                stack[top].x = x + dx[k];
                stack[top].y = y + dy[k];
                top++;
            }
    }
    free(stack);
}

void cursor(int x, int y)
{
    setwritemode(XOR_PUT);
    setcolor(WHITE);
    line(x - 5, y, x + 5, y);
    line(x, y - 5, x, y + 5);
    setwritemode(COPY_PUT);
}

void main()
{
    int gd = DETECT, gm, key, x = 320, y = 240, n = 0;
    int star[] = { 320, 60, 360, 180, 490, 180, 385, 255, 425, 380, 320, 300,
                   215, 380, 255, 255, 150, 180, 280, 180, 320, 60 };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(LIGHTRED);
    drawpoly(11, star);
    circle(320, 240, 45);
    rectangle(20, 20, 120, 120);
    cursor(x, y);
    for (;;) {
        key = getch();
        if (key == ESC)
            break;
        cursor(x, y); /* erase (XOR) */
        if (key == 0) {
            key = getch();
            if (key == 72) y -= 10;      /* up */
            else if (key == 80) y += 10; /* down */
            else if (key == 75) x -= 10; /* left */
            else if (key == 77) x += 10; /* right */
        } else if (key == ENTER) {
            boundaryfill4(x, y, 1 + n % 14, LIGHTRED);
            n++;
        }
        cursor(x, y);
    }
    cursor(x, y);
    outtextxy(10, 460, "boundary fill (4-connected) from the keyboard cursor");
    getch();
    closegraph();
}
