/* A lab program that defines its own circle and random (as students do): it must still link
 * against the bgi library, and its own functions must be the ones called. */
#include <graphics.h>

static int circles = 0;

void circle(int x, int y, int radius) {
    (void)x;
    (void)y;
    (void)radius;
    ++circles;
}

int random(int n) {
    return n - 1;
}

int main(void) {
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    circle(100, 100, 50);
    line(0, 0, 10, 10);
    if (circles != 1 || random(10) != 9 || getpixel(5, 5) != WHITE) {
        return 1;
    }
    closegraph();
    return 0;
}
