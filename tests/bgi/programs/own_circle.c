/* A program that defines its own circle() and line() (a common lab exercise: "write your own
   circle function") next to graphics.h: it must link, and its functions must be the ones used,
   while the library's other functions (putpixel, outtextxy) still come from the library. */
#include <graphics.h>
#include <conio.h>

/* the student's own circle: polar steps, plotted with putpixel */
void circle(int xc, int yc, int r)
{
    int x = 0, y = r, p = 1 - r;
    while (x <= y) {
        putpixel(xc + x, yc - y, LIGHTGREEN); putpixel(xc - x, yc - y, LIGHTGREEN);
        putpixel(xc + x, yc + y, LIGHTGREEN); putpixel(xc - x, yc + y, LIGHTGREEN);
        putpixel(xc + y, yc - x, LIGHTGREEN); putpixel(xc - y, yc - x, LIGHTGREEN);
        putpixel(xc + y, yc + x, LIGHTGREEN); putpixel(xc - y, yc + x, LIGHTGREEN);
        if (p < 0)
            p += 2 * x + 3;
        else {
            p += 2 * (x - y) + 5;
            y--;
        }
        x++;
    }
}

/* and its own line: a dotted one, to tell it from the library's */
void line(int x1, int y1, int x2, int y2)
{
    int i, n = abs(x2 - x1) > abs(y2 - y1) ? abs(x2 - x1) : abs(y2 - y1);
    for (i = 0; i <= n; i += 4)
        putpixel(x1 + (x2 - x1) * i / n, y1 + (y2 - y1) * i / n, YELLOW);
}

int random(int n)
{
    return n / 2; /* not random at all: the student's own */
}

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    circle(320, 240, 150);
    circle(320, 240, random(100));
    line(100, 100, 540, 380);
    line(100, 380, 540, 100);
    setcolor(WHITE);
    rectangle(160, 80, 480, 400); /* the library's rectangle, not the dotted line above */
    outtextxy(10, 10, "own circle(), line() and random() beside graphics.h");
    getch();
    closegraph();
}
