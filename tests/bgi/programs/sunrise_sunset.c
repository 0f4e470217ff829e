/* Sunrise and sunset: the sun climbs along an arc over the hills and sinks again while the sky
   changes colour (black, blue, light blue and back); the run ends as the sun is setting. */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <dos.h>

void scene(int sx, int sy, int sky, int sun)
{
    int hills[] = { 0, 479, 0, 360, 120, 300, 260, 370, 400, 280, 560, 350, 639, 320, 639, 479,
                    0, 479 };
    setbkcolor(sky);
    cleardevice();
    setcolor(DARKGRAY); /* the sun's path */
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    ellipse(320, 400, 0, 180, 260, 320);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(sun);
    setfillstyle(SOLID_FILL, sun);
    fillellipse(sx, sy, 30, 30);
    setcolor(GREEN);
    setfillstyle(SOLID_FILL, GREEN);
    fillpoly(9, hills);
}

void main()
{
    int gd = DETECT, gm, deg, x, y, sky, sun;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (deg = 0; deg <= 156; deg += 3) {
        x = 320 - (int)(260 * cos(deg * M_PI / 180));
        y = 400 - (int)(320 * sin(deg * M_PI / 180));
        if (deg < 20 || deg > 160) {
            sky = BLACK; sun = RED;
        } else if (deg < 50 || deg > 130) {
            sky = BLUE; sun = LIGHTRED;
        } else {
            sky = LIGHTBLUE; sun = YELLOW;
        }
        scene(x, y, sky, sun);
        delay(40);
    }
    setcolor(WHITE);
    outtextxy(10, 10, "Sunrise and sunset");
    getch();
    closegraph();
}
