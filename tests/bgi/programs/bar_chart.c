/* A bar chart of marks with bar3d, axis ticks and labels placed with outtextxy, textwidth and
   settextjustify; the values are read from the keyboard. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
    int gd = DETECT, gm, i, n, v[8], x, top;
    char label[8][12], text[16];

    printf("How many subjects? ");
    scanf("%d", &n);
    for (i = 0; i < n; i++) {
        printf("Subject name and marks: ");
        scanf("%11s %d", label[i], &v[i]);
    }
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(WHITE);
    line(80, 420, 600, 420); /* x axis */
    line(80, 420, 80, 60);   /* y axis */
    settextjustify(RIGHT_TEXT, CENTER_TEXT);
    for (i = 0; i <= 100; i += 20) {
        line(75, 420 - i * 3, 80, 420 - i * 3);
        sprintf(text, "%d", i);
        outtextxy(70, 420 - i * 3, text);
    }
    settextjustify(CENTER_TEXT, TOP_TEXT);
    for (i = 0; i < n; i++) {
        x = 110 + i * 80;
        top = 420 - v[i] * 3;
        setfillstyle(i % 2 ? HATCH_FILL : SOLID_FILL, i + 1);
        bar3d(x, top, x + 40, 420, 10, 1);
        outtextxy(x + 20, 428, label[i]);
        sprintf(text, "%d", v[i]);
        outtextxy(x + 20, top - 24, text);
    }
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(340, 20, "MARKS");
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    outtextxy(30, 240, "marks out of 100");
    getch();
    closegraph();
}
