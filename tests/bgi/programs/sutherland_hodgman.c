/* Sutherland-Hodgman polygon clipping: the polygon is clipped against each edge of the window
   in turn (left, right, bottom, top); the original in grey, the clipped polygon filled. */
#include <graphics.h>
#include <conio.h>

#define MAX 40

float wx1 = 200, wy1 = 120, wx2 = 460, wy2 = 360;

int inside(float x, float y, int edge)
{
    switch (edge) {
    case 0: return x >= wx1;
    case 1: return x <= wx2;
    case 2: return y >= wy1;
    default: return y <= wy2;
    }
}

void intersect(float x1, float y1, float x2, float y2, int edge, float *x, float *y)
{
    if (edge < 2) {
        *x = edge == 0 ? wx1 : wx2;
        *y = y1 + (y2 - y1) * (*x - x1) / (x2 - x1);
    } else {
        *y = edge == 2 ? wy1 : wy2;
        *x = x1 + (x2 - x1) * (*y - y1) / (y2 - y1);
    }
}

int clipedge(float *inx, float *iny, int n, float *outx, float *outy, int edge)
{
    int i, m = 0;
    float sx = inx[n - 1], sy = iny[n - 1], ix, iy;
    for (i = 0; i < n; i++) {
        float px = inx[i], py = iny[i];
        if (inside(px, py, edge)) {
            if (!inside(sx, sy, edge)) { /* entering: the intersection, then the vertex */
                intersect(sx, sy, px, py, edge, &ix, &iy);
                outx[m] = ix; outy[m++] = iy;
            }
            outx[m] = px; outy[m++] = py;
        } else if (inside(sx, sy, edge)) { /* leaving: the intersection only */
            intersect(sx, sy, px, py, edge, &ix, &iy);
            outx[m] = ix; outy[m++] = iy;
        }
        sx = px; sy = py;
    }
    return m;
}

void main()
{
    int gd = DETECT, gm, i, n = 7, edge;
    float x[MAX] = { 120, 330, 560, 420, 520, 260, 300 };
    float y[MAX] = { 200, 40, 180, 260, 420, 440, 300 };
    float tx[MAX], ty[MAX];
    int poly[2 * MAX + 2];

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(DARKGRAY);
    for (i = 0; i < n; i++)
        line((int)x[i], (int)y[i], (int)x[(i + 1) % n], (int)y[(i + 1) % n]);
    setcolor(WHITE);
    rectangle((int)wx1, (int)wy1, (int)wx2, (int)wy2);
    getch();
    for (edge = 0; edge < 4; edge++) {
        n = clipedge(x, y, n, tx, ty, edge);
        for (i = 0; i < n; i++) {
            x[i] = tx[i];
            y[i] = ty[i];
        }
    }
    for (i = 0; i < n; i++) {
        poly[2 * i] = (int)(x[i] + 0.5);
        poly[2 * i + 1] = (int)(y[i] + 0.5);
    }
    poly[2 * n] = poly[0];
    poly[2 * n + 1] = poly[1];
    setcolor(YELLOW);
    setfillstyle(SOLID_FILL, GREEN);
    fillpoly(n, poly);
    outtextxy(10, 10, "Sutherland-Hodgman polygon clipping");
    getch();
    closegraph();
}
