/* Window to viewport transformation: a house in world coordinates (a window 0..100 x 0..100,
   y up) mapped into three viewports of different sizes and aspect; setviewport clips each. */
#include <graphics.h>
#include <conio.h>

float wxmin = 0, wymin = 0, wxmax = 100, wymax = 100;
int vxmin, vymin, vxmax, vymax;

void map(float xw, float yw, int *xv, int *yv)
{
    float sx = (vxmax - vxmin) / (wxmax - wxmin);
    float sy = (vymax - vymin) / (wymax - wymin);
    *xv = (int)(vxmin + (xw - wxmin) * sx + 0.5);
    *yv = (int)(vymax - (yw - wymin) * sy + 0.5); /* world y up, screen y down */
}

void wline(float x1, float y1, float x2, float y2)
{
    int a, b, c, d;
    map(x1, y1, &a, &b);
    map(x2, y2, &c, &d);
    line(a, b, c, d);
}

void house(void)
{
    setcolor(YELLOW);
    wline(20, 10, 80, 10); wline(80, 10, 80, 60); wline(80, 60, 20, 60); wline(20, 60, 20, 10);
    setcolor(LIGHTRED);
    wline(10, 55, 50, 95); wline(50, 95, 90, 55); wline(10, 55, 90, 55);
    setcolor(LIGHTCYAN);
    wline(40, 10, 40, 40); wline(40, 40, 60, 40); wline(60, 40, 60, 10);
    /* a chimney partly outside the window: the viewport clips it */
    setcolor(WHITE);
    wline(70, 80, 70, 110); wline(70, 110, 80, 110); wline(80, 110, 80, 70);
}

void viewport(int x1, int y1, int x2, int y2)
{
    vxmin = x1; vymin = y1; vxmax = x2; vymax = y2;
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    setcolor(DARKGRAY);
    rectangle(x1 - 1, y1 - 1, x2 + 1, y2 + 1);
    setviewport(x1, y1, x2, y2, 1);
    vxmax -= vxmin; vymax -= vymin; vxmin = 0; vymin = 0; /* viewport-relative from here */
    house();
}

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    viewport(20, 40, 220, 240);
    viewport(260, 40, 620, 200);
    viewport(300, 260, 400, 460);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    setcolor(WHITE);
    outtextxy(20, 20, "One window, three viewports");
    getch();
    closegraph();
}
