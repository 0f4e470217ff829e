/* Scan-line polygon fill with an edge table and an active edge list: the polygon's vertices are
   read from the keyboard (standard input), its edges drawn, then filled line by line. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <dos.h>

#define MAXV 20

struct edge {
    int ymin, ymax;
    float x, dxdy; /* x at ymin, inverse slope */
};

int n, px[MAXV + 1], py[MAXV + 1];
struct edge et[MAXV];
int ne = 0;

void buildedges(void)
{
    int i;
    for (i = 0; i < n; i++) {
        int x1 = px[i], y1 = py[i], x2 = px[i + 1], y2 = py[i + 1];
        if (y1 == y2)
            continue; /* horizontal edges add nothing */
        if (y1 > y2) {
            int t = x1; x1 = x2; x2 = t;
            t = y1; y1 = y2; y2 = t;
        }
        et[ne].ymin = y1;
        et[ne].ymax = y2;
        et[ne].x = x1;
        et[ne].dxdy = (float)(x2 - x1) / (y2 - y1);
        ne++;
    }
}

void scanfill(int color)
{
    int y, i, j, k, ymin = 10000, ymax = -1;
    float xs[MAXV], t;
    for (i = 0; i < ne; i++) {
        if (et[i].ymin < ymin) ymin = et[i].ymin;
        if (et[i].ymax > ymax) ymax = et[i].ymax;
    }
    for (y = ymin; y < ymax; y++) {
        k = 0;
        /* active edges: ymin <= y < ymax (the upper end belongs to the next edge) */
        for (i = 0; i < ne; i++)
            if (y >= et[i].ymin && y < et[i].ymax)
                xs[k++] = et[i].x + (y - et[i].ymin) * et[i].dxdy;
        for (i = 0; i < k - 1; i++) /* sort the intersections */
            for (j = 0; j < k - 1 - i; j++)
                if (xs[j] > xs[j + 1]) {
                    t = xs[j]; xs[j] = xs[j + 1]; xs[j + 1] = t;
                }
        setcolor(color);
        for (i = 0; i + 1 < k; i += 2)
            line((int)(xs[i] + 0.5), y, (int)(xs[i + 1] - 0.5), y);
        if (y % 8 == 0)
            delay(5);
    }
}

void main()
{
    int gd = DETECT, gm, i;

    printf("Enter the number of vertices: ");
    scanf("%d", &n);
    for (i = 0; i < n; i++) {
        printf("Enter vertex %d (x y): ", i + 1);
        scanf("%d %d", &px[i], &py[i]);
    }
    px[n] = px[0];
    py[n] = py[0];
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    buildedges();
    scanfill(LIGHTBLUE);
    setcolor(WHITE);
    for (i = 0; i < n; i++)
        line(px[i], py[i], px[i + 1], py[i + 1]);
    outtextxy(10, 10, "Scan-line fill with an edge table");
    getch();
    closegraph();
}
