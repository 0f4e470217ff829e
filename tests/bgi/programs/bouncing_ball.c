/* A bouncing ball with gravity and a little energy lost at each bounce; it runs until a key is
   pressed (kbhit), as lab animations do. Drawn on alternating pages: setactivepage draws the
   next frame while setvisualpage shows the last one. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void main()
{
    int gd = DETECT, gm, page = 0, trail = 0;
    float x = 40, y = 60, vx = 4, vy = 0, g = 0.6;
    int tx[40], ty[40], i;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    while (!kbhit()) {
        setactivepage(page);
        cleardevice();
        setcolor(WHITE);
        line(0, 441, 639, 441);
        for (i = 0; i < trail; i++)
            putpixel(tx[i], ty[i], DARKGRAY);
        setcolor(YELLOW);
        setfillstyle(SOLID_FILL, LIGHTRED);
        fillellipse((int)x, (int)y, 20, 20);
        setvisualpage(page);
        page = 1 - page;

        if (trail < 40) {
            tx[trail] = (int)x;
            ty[trail] = (int)y;
            trail++;
        } else {
            for (i = 1; i < 40; i++) {
                tx[i - 1] = tx[i];
                ty[i - 1] = ty[i];
            }
            tx[39] = (int)x;
            ty[39] = (int)y;
        }
        vy += g;
        x += vx;
        y += vy;
        if (y > 420) { /* bounce off the floor */
            y = 420;
            vy = -vy * 0.85;
        }
        if (x > 619 || x < 20) vx = -vx;
        delay(30);
    }
    getch();
    closegraph();
}
