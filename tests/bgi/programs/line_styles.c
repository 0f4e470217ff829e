/* The BGI's own line styles and thicknesses: setlinestyle with SOLID_LINE, DOTTED_LINE,
   CENTER_LINE, DASHED_LINE and a USERBIT_LINE pattern, in NORM_WIDTH and THICK_WIDTH. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, style, y;
    char *names[] = { "SOLID_LINE", "DOTTED_LINE", "CENTER_LINE", "DASHED_LINE", "USERBIT_LINE" };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    settextjustify(LEFT_TEXT, CENTER_TEXT);
    for (style = 0; style < 5; style++) {
        y = 60 + style * 80;
        setcolor(WHITE);
        outtextxy(20, y, names[style]);
        setcolor(LIGHTCYAN);
        setlinestyle(style, 0xF0F0 ^ 0x0C30, NORM_WIDTH);
        line(180, y - 15, 620, y - 15);
        setcolor(YELLOW);
        setlinestyle(style, 0xF0F0 ^ 0x0C30, THICK_WIDTH);
        line(180, y + 15, 620, y + 15);
    }
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    setcolor(LIGHTRED);
    rectangle(5, 5, 634, 474);
    getch();
    closegraph();
}
