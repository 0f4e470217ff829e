/* The midpoint ellipse algorithm, region 1 then region 2, with 4-way symmetry: ellipses of
   growing eccentricity. Lab exercise: "Bresenham's ellipse drawing algorithm". */
#include <graphics.h>
#include <conio.h>

void plot4(int xc, int yc, int x, int y, int c)
{
    putpixel(xc + x, yc + y, c);
    putpixel(xc - x, yc + y, c);
    putpixel(xc + x, yc - y, c);
    putpixel(xc - x, yc - y, c);
}

void midellipse(int xc, int yc, long rx, long ry, int c)
{
    long x = 0, y = ry;
    long rx2 = rx * rx, ry2 = ry * ry;
    long px = 0, py = 2 * rx2 * y;
    long p;

    /* region 1: slope > -1 */
    p = ry2 - rx2 * ry + rx2 / 4;
    plot4(xc, yc, (int)x, (int)y, c);
    while (px < py) {
        x++;
        px += 2 * ry2;
        if (p < 0)
            p += ry2 + px;
        else {
            y--;
            py -= 2 * rx2;
            p += ry2 + px - py;
        }
        plot4(xc, yc, (int)x, (int)y, c);
    }
    /* region 2 */
    p = (long)(ry2 * (x + 0.5) * (x + 0.5) + rx2 * (y - 1) * (y - 1) - rx2 * ry2);
    while (y > 0) {
        y--;
        py -= 2 * rx2;
        if (p > 0)
            p += rx2 - py;
        else {
            x++;
            px += 2 * ry2;
            p += rx2 - py + px;
        }
        plot4(xc, yc, (int)x, (int)y, c);
    }
}

void main()
{
    int gd = DETECT, gm, i;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (i = 0; i < 6; i++)
        midellipse(320, 240, 300 - i * 40, 40 + i * 36, i + 9);
    midellipse(320, 240, 20, 20, WHITE);
    outtextxy(8, 8, "Midpoint ellipse: regions 1 and 2");
    getch();
    closegraph();
}
