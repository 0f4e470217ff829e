/* The midpoint circle algorithm with 8-way symmetry: concentric circles and an olympic logo.
   Lab exercise: "Accept radius and centre from the user ... plot using octant symmetry". */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void plot8(int xc, int yc, int x, int y, int c)
{
    putpixel(xc + x, yc + y, c); putpixel(xc - x, yc + y, c);
    putpixel(xc + x, yc - y, c); putpixel(xc - x, yc - y, c);
    putpixel(xc + y, yc + x, c); putpixel(xc - y, yc + x, c);
    putpixel(xc + y, yc - x, c); putpixel(xc - y, yc - x, c);
}

void midcircle(int xc, int yc, int r, int c)
{
    int x = 0, y = r;
    int p = 1 - r;
    plot8(xc, yc, x, y, c);
    while (x < y) {
        x++;
        if (p < 0)
            p += 2 * x + 1;
        else {
            y--;
            p += 2 * (x - y) + 1;
        }
        plot8(xc, yc, x, y, c);
    }
}

void main()
{
    int gd = DETECT, gm, r, xc, yc;

    printf("Enter centre x, y and radius: ");
    scanf("%d %d %d", &xc, &yc, &r);
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (; r > 0; r -= 15)
        midcircle(xc, yc, r, r / 15 % 15 + 1);
    midcircle(400, 300, 40, BLUE);
    midcircle(490, 300, 40, WHITE);
    midcircle(580, 300, 40, RED);
    midcircle(445, 340, 40, YELLOW);
    midcircle(535, 340, 40, GREEN);
    outtextxy(10, 460, "Midpoint circle, 8-way symmetry");
    getch();
    closegraph();
}
