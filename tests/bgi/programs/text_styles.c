/* Text in the BGI: settextstyle (font, direction, size), settextjustify in all nine
   combinations around a cross, textwidth and textheight to box a title. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, h, v, size, x, y;
    char *title = "Computer Graphics Lab";

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 3);
    x = (getmaxx() - textwidth(title)) / 2;
    setcolor(YELLOW);
    outtextxy(x, 20, title);
    setcolor(LIGHTRED);
    rectangle(x - 6, 14, x + textwidth(title) + 6, 26 + textheight(title));

    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    for (h = 0; h < 3; h++)
        for (v = 0; v < 3; v++) {
            x = 110 + h * 200;
            y = 120 + v * 60;
            setcolor(DARKGRAY);
            line(x - 30, y, x + 30, y);
            line(x, y - 15, x, y + 15);
            setcolor(LIGHTCYAN);
            settextjustify(h, v == 0 ? BOTTOM_TEXT : (v == 1 ? CENTER_TEXT : TOP_TEXT));
            outtextxy(x, y, "Justify");
        }
    settextjustify(LEFT_TEXT, TOP_TEXT);
    for (size = 1; size <= 4; size++) {
        setcolor(size + 9);
        settextstyle(DEFAULT_FONT, HORIZ_DIR, size);
        outtextxy(40, 300 + (size * (size + 1) / 2 - 1) * 10, "Size");
    }
    settextstyle(DEFAULT_FONT, VERT_DIR, 2);
    setcolor(WHITE);
    outtextxy(600, 300, "VERT_DIR");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    moveto(300, 440);
    outtext("outtext moves ");
    outtext("the current position");
    getch();
    closegraph();
}
