/* A pie chart with pieslice in different fill styles and a legend, the slices' angles from
   the shares of each part. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

void main()
{
    int gd = DETECT, gm, i, start = 0, end, total = 0;
    int share[5] = { 35, 25, 20, 12, 8 };
    char *names[5] = { "Rent", "Food", "Travel", "Books", "Other" };
    double mid;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (i = 0; i < 5; i++)
        total += share[i];
    for (i = 0; i < 5; i++) {
        end = start + (int)(360.0 * share[i] / total + 0.5);
        if (i == 4) end = 360;
        setcolor(WHITE);
        setfillstyle(i + 1, i + 9);
        pieslice(240, 240, start, end, 170);
        mid = (start + end) / 2.0 * M_PI / 180;
        settextjustify(CENTER_TEXT, CENTER_TEXT);
        outtextxy(240 + (int)(110 * cos(mid)), 240 - (int)(110 * sin(mid)), names[i]);
        setfillstyle(i + 1, i + 9);
        bar(460, 120 + i * 40, 490, 145 + i * 40);
        rectangle(460, 120 + i * 40, 490, 145 + i * 40);
        settextjustify(LEFT_TEXT, CENTER_TEXT);
        outtextxy(500, 132 + i * 40, names[i]);
        start = end;
    }
    getch();
    closegraph();
}
