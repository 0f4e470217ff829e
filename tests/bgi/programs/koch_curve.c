/* Koch curve by recursion: each segment becomes four, the middle third raised into a 60-degree
   peak; three curves on a triangle make the snowflake (level 4). */
#include <graphics.h>
#include <conio.h>
#include <math.h>

void koch(double x1, double y1, double x2, double y2, int level)
{
    double dx, dy, xa, ya, xb, yb, xp, yp;
    if (level == 0) {
        line((int)floor(x1 + 0.5), (int)floor(y1 + 0.5), (int)floor(x2 + 0.5),
             (int)floor(y2 + 0.5));
        return;
    }
    dx = (x2 - x1) / 3;
    dy = (y2 - y1) / 3;
    xa = x1 + dx; ya = y1 + dy;
    xb = x1 + 2 * dx; yb = y1 + 2 * dy;
    /* the peak: the middle third rotated by 60 degrees about its first point */
    xp = xa + dx * cos(M_PI / 3) + dy * sin(M_PI / 3);
    yp = ya - dx * sin(M_PI / 3) + dy * cos(M_PI / 3);
    koch(x1, y1, xa, ya, level - 1);
    koch(xa, ya, xp, yp, level - 1);
    koch(xp, yp, xb, yb, level - 1);
    koch(xb, yb, x2, y2, level - 1);
}

void main()
{
    int gd = DETECT, gm;
    double r = 200, cx = 320, cy = 250;
    double x1 = cx - r * sin(M_PI / 3), y1 = cy + r / 2;
    double x2 = cx + r * sin(M_PI / 3), y2 = cy + r / 2;
    double x3 = cx, y3 = cy - r;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(LIGHTCYAN);
    /* clockwise on the screen, so that every peak points outwards */
    koch(x1, y1, x3, y3, 4);
    koch(x3, y3, x2, y2, 4);
    koch(x2, y2, x1, y1, 4);
    setcolor(YELLOW);
    koch(20, 460, 220, 460, 2);
    outtextxy(10, 10, "Koch snowflake, level 4");
    getch();
    closegraph();
}
