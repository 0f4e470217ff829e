/* Cohen-Sutherland line clipping: region codes, trivial accept and reject, clipping against a
   window; the lines before clipping on the left, the clipped lines in a viewport on the right
   (setviewport, coordinates relative to it). */
#include <graphics.h>
#include <conio.h>

#define INSIDE 0
#define LEFT 1
#define RIGHT 2
#define BOTTOM 4
#define TOP 8

int xmin = 60, ymin = 120, xmax = 260, ymax = 320;

int code(int x, int y)
{
    int c = INSIDE;
    if (x < xmin) c |= LEFT;
    else if (x > xmax) c |= RIGHT;
    if (y < ymin) c |= TOP; /* screen y grows downwards */
    else if (y > ymax) c |= BOTTOM;
    return c;
}

/* returns 1 and the clipped end points when part of the line is inside */
int clip(float *x1, float *y1, float *x2, float *y2)
{
    int c1 = code(*x1, *y1), c2 = code(*x2, *y2), c;
    float x, y;
    for (;;) {
        if (!(c1 | c2)) return 1;
        if (c1 & c2) return 0;
        c = c1 ? c1 : c2;
        if (c & TOP) {
            x = *x1 + (*x2 - *x1) * (ymin - *y1) / (*y2 - *y1);
            y = ymin;
        } else if (c & BOTTOM) {
            x = *x1 + (*x2 - *x1) * (ymax - *y1) / (*y2 - *y1);
            y = ymax;
        } else if (c & RIGHT) {
            y = *y1 + (*y2 - *y1) * (xmax - *x1) / (*x2 - *x1);
            x = xmax;
        } else {
            y = *y1 + (*y2 - *y1) * (xmin - *x1) / (*x2 - *x1);
            x = xmin;
        }
        if (c == c1) {
            *x1 = x; *y1 = y; c1 = code((int)x, (int)y);
        } else {
            *x2 = x; *y2 = y; c2 = code((int)x, (int)y);
        }
    }
}

void main()
{
    int gd = DETECT, gm, i;
    int lines[7][4] = { { 20, 200, 300, 240 }, { 100, 60, 200, 380 }, { 120, 150, 200, 280 },
                        { 10, 10, 100, 100 }, { 280, 100, 20, 350 }, { 0, 340, 310, 340 },
                        { 230, 90, 300, 200 } };
    float x1, y1, x2, y2;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    outtextxy(20, 20, "Before clipping");
    outtextxy(340, 20, "After clipping (viewport)");
    setcolor(WHITE);
    rectangle(xmin, ymin, xmax, ymax);
    for (i = 0; i < 7; i++) {
        setcolor(i + 9);
        line(lines[i][0], lines[i][1], lines[i][2], lines[i][3]);
    }
    getch();

    /* the right half is a viewport: the same window, moved 320 pixels right */
    setviewport(320, 0, 639, 479, 1);
    setcolor(WHITE);
    rectangle(xmin, ymin, xmax, ymax);
    for (i = 0; i < 7; i++) {
        x1 = lines[i][0]; y1 = lines[i][1]; x2 = lines[i][2]; y2 = lines[i][3];
        if (clip(&x1, &y1, &x2, &y2)) {
            setcolor(i + 9);
            line((int)(x1 + 0.5), (int)(y1 + 0.5), (int)(x2 + 0.5), (int)(y2 + 0.5));
        }
    }
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    setcolor(DARKGRAY);
    line(319, 0, 319, 479);
    getch();
    closegraph();
}
