/* An analog clock from gettime (dos.h): hour, minute and second hands redrawn every second
   until a key is pressed; the dial with 12 marks and numbers. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <math.h>
#include <stdio.h>

int cx = 320, cy = 240;

void hand(double turns, int length, int color, int thickness)
{
    double a = turns * 2 * M_PI - M_PI / 2;
    setcolor(color);
    setlinestyle(SOLID_LINE, 0, thickness);
    line(cx, cy, cx + (int)(length * cos(a)), cy + (int)(length * sin(a)));
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
}

void dial(void)
{
    int i;
    char n[3];
    setcolor(WHITE);
    circle(cx, cy, 200);
    circle(cx, cy, 196);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    for (i = 1; i <= 12; i++) {
        double a = i * M_PI / 6 - M_PI / 2;
        sprintf(n, "%d", i);
        outtextxy(cx + (int)(170 * cos(a)), cy + (int)(170 * sin(a)), n);
        line(cx + (int)(188 * cos(a)), cy + (int)(188 * sin(a)), cx + (int)(196 * cos(a)),
             cy + (int)(196 * sin(a)));
    }
}

void main()
{
    int gd = DETECT, gm;
    struct time t;
    char text[20];
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    while (!kbhit()) {
        gettime(&t);
        cleardevice();
        dial();
        hand((t.ti_hour % 12 + t.ti_min / 60.0) / 12.0, 110, LIGHTGREEN, THICK_WIDTH);
        hand((t.ti_min + t.ti_sec / 60.0) / 60.0, 160, LIGHTCYAN, THICK_WIDTH);
        hand(t.ti_sec / 60.0, 180, LIGHTRED, NORM_WIDTH);
        setfillstyle(SOLID_FILL, YELLOW);
        fillellipse(cx, cy, 6, 6);
        sprintf(text, "%02d:%02d:%02d", t.ti_hour, t.ti_min, t.ti_sec);
        settextjustify(LEFT_TEXT, TOP_TEXT);
        setcolor(WHITE);
        outtextxy(10, 10, text);
        delay(1000);
    }
    getch();
    closegraph();
}
