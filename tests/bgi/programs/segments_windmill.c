/* A windmill whose sails turn without being redrawn: the sails are a named display-file
   segment (dfbgi_create_segment, from dfbgi/runtime.h, which graphics.h includes) turned with
   dfbgi_set_segment_rotation each frame, over a tower drawn once in segment 0. */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <dos.h>

#define SAILS 1

void main()
{
    int gd = DETECT, gm, k, i, angle;
    int tower[] = { 290, 440, 350, 440, 330, 200, 310, 200, 290, 440 };
    /* one sail pointing up from the hub (320, 200): a frame beside its spar */
    double sx[4] = { 4, 30, 30, 4 }, sy[4] = { -25, -25, -130, -130 };
    int p[8];

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(LIGHTGRAY);
    setfillstyle(SOLID_FILL, BROWN);
    fillpoly(5, tower);
    setcolor(GREEN);
    line(0, 440, 639, 440);

    dfbgi_create_segment(SAILS);
    setcolor(WHITE);
    setfillstyle(SOLID_FILL, LIGHTGRAY);
    for (k = 0; k < 4; k++) {
        double a = k * M_PI / 2;
        for (i = 0; i < 4; i++) {
            p[2 * i] = 320 + (int)floor(sx[i] * cos(a) - sy[i] * sin(a) + 0.5);
            p[2 * i + 1] = 200 + (int)floor(sx[i] * sin(a) + sy[i] * cos(a) + 0.5);
        }
        fillpoly(4, p);
        line(320, 200, 320 + (int)floor(130 * sin(a) + 0.5), 200 - (int)floor(130 * cos(a) + 0.5));
    }
    setfillstyle(SOLID_FILL, RED);
    fillellipse(320, 200, 8, 8);
    dfbgi_close_segment();

    for (angle = 0; angle <= 300; angle += 15) {
        dfbgi_set_segment_rotation(SAILS, angle, 320, 200);
        delay(50);
    }
    setcolor(YELLOW);
    outtextxy(10, 10, "A named segment turned about the hub: 300 degrees");
    getch();
    closegraph();
}
