/* Bezier curves from the Bernstein polynomials: a cubic through four control points and a
   quintic through six, with their control polygons; points plotted for t in steps of 0.001. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

long fact(int n)
{
    return n <= 1 ? 1 : n * fact(n - 1);
}

void bezier(int n, int px[], int py[], int color)
{
    double t, x, y, b;
    int i;
    for (t = 0; t <= 1.0; t += 0.001) {
        x = 0;
        y = 0;
        for (i = 0; i < n; i++) {
            b = fact(n - 1) / (double)(fact(i) * fact(n - 1 - i)) * pow(t, i) *
                pow(1 - t, n - 1 - i);
            x += b * px[i];
            y += b * py[i];
        }
        putpixel((int)floor(x + 0.5), (int)floor(y + 0.5), color);
    }
}

void polygon(int n, int px[], int py[])
{
    int i;
    setcolor(DARKGRAY);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    for (i = 0; i + 1 < n; i++)
        line(px[i], py[i], px[i + 1], py[i + 1]);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(LIGHTRED);
    for (i = 0; i < n; i++)
        circle(px[i], py[i], 3);
}

void main()
{
    int gd = DETECT, gm;
    int cx[4] = { 40, 120, 260, 300 }, cy[4] = { 400, 60, 80, 380 };
    int qx[6] = { 340, 360, 460, 520, 560, 620 }, qy[6] = { 420, 100, 440, 60, 300, 200 };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    polygon(4, cx, cy);
    bezier(4, cx, cy, YELLOW);
    polygon(6, qx, qy);
    bezier(6, qx, qy, LIGHTGREEN);
    setcolor(WHITE);
    outtextxy(10, 10, "Bezier curves: cubic and quintic");
    getch();
    closegraph();
}
