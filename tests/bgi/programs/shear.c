/* X shear and Y shear of a rectangle, with shear factors read from the keyboard:
   x' = x + shx * y, y' = y + shy * x (relative to the rectangle's lower-left corner). */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void quad(float x[4], float y[4], int color)
{
    int i;
    setcolor(color);
    for (i = 0; i < 4; i++)
        line((int)(x[i] + 0.5), (int)(y[i] + 0.5), (int)(x[(i + 1) % 4] + 0.5),
             (int)(y[(i + 1) % 4] + 0.5));
}

void main()
{
    int gd = DETECT, gm, i;
    float shx, shy;
    /* in drawing coordinates (y up) relative to the corner (0, 0) */
    float ox[4] = { 0, 120, 120, 0 }, oy[4] = { 0, 0, 80, 80 };
    float x[4], y[4];

    printf("Enter shx and shy: ");
    scanf("%f %f", &shx, &shy);
    initgraph(&gd, &gm, "C:\\TC\\BGI");

    for (i = 0; i < 4; i++) { x[i] = 60 + ox[i]; y[i] = 200 - oy[i]; }
    quad(x, y, WHITE);
    outtextxy(60, 220, "original");

    for (i = 0; i < 4; i++) { x[i] = 260 + ox[i] + shx * oy[i]; y[i] = 200 - oy[i]; }
    quad(x, y, LIGHTGREEN);
    outtextxy(260, 220, "x shear");

    for (i = 0; i < 4; i++) { x[i] = 60 + ox[i]; y[i] = 440 - (oy[i] + shy * ox[i]); }
    quad(x, y, LIGHTCYAN);
    outtextxy(60, 460, "y shear");

    for (i = 0; i < 4; i++) {
        x[i] = 360 + ox[i] + shx * oy[i];
        y[i] = 440 - (oy[i] + shy * ox[i]);
    }
    quad(x, y, YELLOW);
    outtextxy(360, 460, "both");
    getch();
    closegraph();
}
