/* A BGI program that animates with a named segment instead of clearing and redrawing: the
 * road is drawn once, the car is recorded once into segment 1, and each frame only moves the
 * segment; the library redraws the page from the display file. */
#include <graphics.h>

int main(void) {
    int gd = DETECT, gm, x;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    setcolor(WHITE);
    line(0, 400, 639, 400); /* the road, drawn once */

    dfbgi_create_segment(1); /* the car, recorded once */
    setfillstyle(SOLID_FILL, RED);
    bar(20, 360, 120, 390);
    setfillstyle(SOLID_FILL, DARKGRAY);
    fillellipse(45, 390, 10, 10);
    fillellipse(95, 390, 10, 10);
    dfbgi_close_segment();

    for (x = 0; x <= 500 && !kbhit(); x += 5) {
        dfbgi_set_segment_translation(1, x, 0);
        delay(20);
    }
    closegraph();
    return 0;
}
