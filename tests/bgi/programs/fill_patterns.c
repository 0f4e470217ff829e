/* The BGI fill patterns: bar and floodfill with each of the 12 predefined styles and a user
   pattern (setfillpattern), labelled with their names. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, style, x, y;
    char pattern[8] = { 0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81 };
    char *names[] = { "EMPTY", "SOLID", "LINE", "LTSLASH", "SLASH", "BKSLASH", "LTBKSLASH",
                      "HATCH", "XHATCH", "INTERLEAVE", "WIDE_DOT", "CLOSE_DOT", "USER" };

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    settextjustify(CENTER_TEXT, TOP_TEXT);
    for (style = 0; style <= USER_FILL; style++) {
        x = 20 + (style % 5) * 124;
        y = 20 + (style / 5) * 150;
        setcolor(WHITE);
        if (style == USER_FILL)
            setfillpattern(pattern, LIGHTMAGENTA);
        else
            setfillstyle(style, style % 2 ? LIGHTCYAN : YELLOW);
        if (style % 2) {
            rectangle(x, y, x + 100, y + 100);
            floodfill(x + 50, y + 50, WHITE);
        } else
            bar3d(x, y, x + 100, y + 100, 0, 0);
        outtextxy(x + 50, y + 110, names[style]);
    }
    getch();
    closegraph();
}
