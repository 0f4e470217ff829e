/* 2D scaling about a fixed point with a homogeneous 3x3 matrix: T(xf, yf) S(sx, sy)
   T(-xf, -yf), applied to a triangle (the original in white, the scaled copies in colour). */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

float obj[3][3] = { { 260, 300, 1 }, { 380, 300, 1 }, { 320, 200, 1 } };

void multiply(float a[3][3], float b[3][3], float c[3][3])
{
    int i, j, k;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            c[i][j] = 0;
            for (k = 0; k < 3; k++)
                c[i][j] += a[i][k] * b[k][j];
        }
}

void draw(float p[3][3], int color)
{
    int i;
    setcolor(color);
    for (i = 0; i < 3; i++)
        line((int)(p[i][0] + 0.5), (int)(p[i][1] + 0.5), (int)(p[(i + 1) % 3][0] + 0.5),
             (int)(p[(i + 1) % 3][1] + 0.5));
}

void scale_about(float sx, float sy, float xf, float yf, int color)
{
    /* row vectors: p' = p M, M = T(-f) S T(f) */
    float m[3][3] = { { sx, 0, 0 }, { 0, sy, 0 }, { xf - sx * xf, yf - sy * yf, 1 } };
    float r[3][3];
    multiply(obj, m, r);
    draw(r, color);
}

void main()
{
    int gd = DETECT, gm;
    float sx, sy;

    printf("Enter the scaling factors sx sy: ");
    scanf("%f %f", &sx, &sy);
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    draw(obj, WHITE);
    putpixel(320, 300, YELLOW);
    circle(320, 300, 3);
    scale_about(sx, sy, 320, 300, LIGHTGREEN);
    scale_about(sx * sx, sy * sy, 320, 300, LIGHTCYAN);
    scale_about(0.5, 0.5, 320, 300, LIGHTRED);
    outtextxy(10, 10, "Scaling about the fixed point (320, 300)");
    getch();
    closegraph();
}
