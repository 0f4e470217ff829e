/* Bresenham's circle algorithm (decision parameter d = 3 - 2r): a target of rings, each ring
   drawn octant by octant with a short delay, as the lab shows the symmetry. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void drawpoints(int xc, int yc, int x, int y, int color)
{
    putpixel(xc + x, yc + y, color);
    putpixel(xc - x, yc + y, color);
    putpixel(xc + x, yc - y, color);
    putpixel(xc - x, yc - y, color);
    putpixel(xc + y, yc + x, color);
    putpixel(xc - y, yc + x, color);
    putpixel(xc + y, yc - x, color);
    putpixel(xc - y, yc - x, color);
}

void brescircle(int xc, int yc, int r, int color)
{
    int x = 0, y = r, d = 3 - 2 * r;
    while (x <= y) {
        drawpoints(xc, yc, x, y, color);
        if (d < 0)
            d = d + 4 * x + 6;
        else {
            d = d + 4 * (x - y) + 10;
            y--;
        }
        x++;
    }
}

int main(void)
{
    int gd = DETECT, gm, r;
    initgraph(&gd, &gm, "");
    for (r = 10; r <= 220; r += 10) {
        brescircle(getmaxx() / 2, getmaxy() / 2, r, (r / 10) % 2 ? LIGHTRED : WHITE);
        delay(20);
    }
    setfillstyle(SOLID_FILL, YELLOW);
    floodfill(getmaxx() / 2, getmaxy() / 2, LIGHTRED);
    getch();
    closegraph();
    return 0;
}
