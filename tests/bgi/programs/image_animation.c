/* Animation with getimage / putimage: a smiley is drawn once, saved with getimage into a
   buffer from imagesize, and moved over a background with putimage in XOR_PUT (draw, then
   draw again to erase) along a diagonal; COPY_PUT stamps the last copies. */
#include <graphics.h>
#include <conio.h>
#include <stdlib.h>
#include <dos.h>

void main()
{
    int gd = DETECT, gm, x, y, i;
    void *face;
    unsigned size;

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(YELLOW);
    setfillstyle(SOLID_FILL, YELLOW);
    fillellipse(50, 50, 30, 30);
    setcolor(BLACK);
    setfillstyle(SOLID_FILL, BLACK);
    fillellipse(40, 42, 4, 6);
    fillellipse(60, 42, 4, 6);
    arc(50, 52, 200, 340, 16);
    size = imagesize(20, 20, 80, 80);
    face = malloc(size);
    getimage(20, 20, 80, 80, face);
    putimage(20, 20, face, XOR_PUT); /* erase the original */

    for (i = 0; i < 20; i++) { /* a background to move over */
        setcolor(i % 6 + 1);
        line(0, i * 24, 639, i * 24);
    }
    x = 20;
    y = 20;
    for (i = 0; i < 60; i++) {
        putimage(x, y, face, XOR_PUT);
        delay(30);
        putimage(x, y, face, XOR_PUT);
        x += 8;
        y += 5;
    }
    for (i = 0; i < 5; i++)
        putimage(100 + i * 90, 380, face, COPY_PUT);
    putimage(x, y, face, OR_PUT);
    free(face);
    getch();
    closegraph();
}
