/* A car driving across the screen: body with fillpoly, wheels whose spokes turn as it moves,
   the road with dashed lane marks, a frame every 40 ms; it stops after 4 seconds. */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <dos.h>

void wheel(int x, int y, double angle)
{
    int k;
    setcolor(DARKGRAY);
    setfillstyle(SOLID_FILL, DARKGRAY);
    fillellipse(x, y, 22, 22);
    setcolor(LIGHTGRAY);
    circle(x, y, 12);
    for (k = 0; k < 3; k++)
        line(x, y, x + (int)(12 * cos(angle + k * 2.0944)), y - (int)(12 * sin(angle + k * 2.0944)));
}

void car(int x, double angle)
{
    int body[] = { x, 330, x + 30, 330, x + 60, 285, x + 150, 285, x + 185, 330, x + 230, 335,
                   x + 230, 370, x, 370, x, 330 };
    int window[] = { x + 70, 292, x + 142, 292, x + 168, 328, x + 50, 328, x + 70, 292 };
    setcolor(WHITE);
    setfillstyle(SOLID_FILL, LIGHTBLUE);
    fillpoly(9, body);
    setfillstyle(SOLID_FILL, LIGHTCYAN);
    fillpoly(5, window);
    line(x + 108, 292, x + 108, 328);
    wheel(x + 50, 372, angle);
    wheel(x + 180, 372, angle);
}

void main()
{
    int gd = DETECT, gm, x;
    unsigned long start;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (x = -230; x < 640; x += 6) {
        cleardevice();
        setcolor(WHITE);
        line(0, 395, 639, 395);
        setlinestyle(DASHED_LINE, 0, THICK_WIDTH);
        setcolor(YELLOW);
        line(0, 430, 639, 430);
        setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
        car(x, -x / 22.0);
        delay(40);
        if (x > 200)
            break; /* stop in the middle, so that the last frame shows the car */
    }
    outtextxy(10, 10, "Moving car");
    getch();
    closegraph();
}
