/* 3D transformations of a house-shaped solid: translation, scaling and rotation about the x,
   y and z axes, each shown in an oblique parallel projection. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

#define N 10
double P[N][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 }, { 1, 3, 0 },
                   { 0, 0, 2 }, { 2, 0, 2 }, { 2, 2, 2 }, { 0, 2, 2 }, { 1, 3, 2 } };
int E[18][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 3, 4 }, { 4, 2 },
                 { 5, 6 }, { 6, 7 }, { 7, 8 }, { 8, 5 }, { 8, 9 }, { 9, 7 },
                 { 0, 5 }, { 1, 6 }, { 2, 7 }, { 3, 8 }, { 4, 9 }, { 0, 0 } };

void show(double q[N][3], int ox, int oy, int color, char *name)
{
    int i, x[N], y[N];
    for (i = 0; i < N; i++) { /* oblique: depth drawn up and to the right */
        x[i] = ox + (int)floor(22 * (q[i][0] + 0.6 * q[i][2]) + 0.5);
        y[i] = oy - (int)floor(22 * (q[i][1] + 0.4 * q[i][2]) + 0.5);
    }
    setcolor(color);
    for (i = 0; i < 17; i++)
        line(x[E[i][0]], y[E[i][0]], x[E[i][1]], y[E[i][1]]);
    setcolor(WHITE);
    outtextxy(ox - 40, oy + 30, name);
}

void rotate(double q[N][3], int axis, double deg)
{
    int i, a = (axis + 1) % 3, b = (axis + 2) % 3;
    double r = deg * M_PI / 180, u, v;
    for (i = 0; i < N; i++) {
        u = q[i][a] - 1; /* about the solid's own axis through (1, 1, 1) */
        v = q[i][b] - 1;
        q[i][a] = 1 + u * cos(r) - v * sin(r);
        q[i][b] = 1 + u * sin(r) + v * cos(r);
    }
}

void copy(double to[N][3])
{
    int i, j;
    for (i = 0; i < N; i++)
        for (j = 0; j < 3; j++)
            to[i][j] = P[i][j];
}

void main()
{
    int gd = DETECT, gm, i;
    double q[N][3];
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    copy(q);
    show(q, 100, 180, LIGHTGRAY, "original");
    copy(q);
    for (i = 0; i < N; i++) { q[i][0] += 1.5; q[i][1] += 1; }
    show(q, 280, 180, LIGHTGREEN, "translated");
    copy(q);
    for (i = 0; i < N; i++) { q[i][0] *= 1.5; q[i][1] *= 1.5; q[i][2] *= 1.5; }
    show(q, 480, 180, YELLOW, "scaled 1.5");
    copy(q); rotate(q, 0, 40); show(q, 100, 400, LIGHTCYAN, "about x");
    copy(q); rotate(q, 1, 40); show(q, 300, 400, LIGHTMAGENTA, "about y");
    copy(q); rotate(q, 2, 40); show(q, 500, 400, LIGHTRED, "about z");
    getch();
    closegraph();
}
