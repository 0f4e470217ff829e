/* A man walking in the rain with an umbrella: the legs swing, the rain falls, every frame is
   cleared and redrawn with a delay. Lab exercise: "man walking in the rain with an umbrella". */
#include <graphics.h>
#include <conio.h>
#include <stdlib.h>
#include <dos.h>

void man(int x, int step)
{
    int swing = (step % 2) ? 12 : -12;
    setcolor(WHITE);
    circle(x, 300, 14);              /* head */
    line(x, 314, x, 370);            /* body */
    line(x, 370, x + swing, 420);    /* legs */
    line(x, 370, x - swing, 420);
    line(x, 330, x + 22, 320);       /* the arm holding the umbrella */
    line(x + 22, 320, x + 22, 250);  /* umbrella stick */
    setcolor(LIGHTRED);
    setfillstyle(SOLID_FILL, RED);
    pieslice(x + 22, 250, 0, 180, 60);
}

void rain(int x, int frame)
{
    int i, rx, ry;
    setcolor(LIGHTBLUE);
    srand(7);
    for (i = 0; i < 300; i++) {
        rx = rand() % 640;
        ry = (rand() % 480 + frame * 9) % 480;
        /* no rain under the umbrella */
        if (rx > x + 22 - 62 && rx < x + 22 + 62 && ry > 190)
            continue;
        line(rx, ry, rx - 3, ry + 9);
    }
}

void main()
{
    int gd = DETECT, gm, x, frame = 0;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (x = 40; x < 520; x += 8) {
        cleardevice();
        setcolor(GREEN);
        line(0, 421, 639, 421); /* the ground */
        rain(x, frame);
        man(x, frame);
        frame++;
        delay(60);
    }
    outtextxy(10, 10, "Man walking in the rain");
    getch();
    closegraph();
}
