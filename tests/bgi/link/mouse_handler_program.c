/* WinBGIm's mouse handlers from C, headless: the scripted clicks (DFBGI_MOUSE) reach the
 * handler one click a delay while the program's loop runs; each click draws a circle, and the
 * picture is saved with writeimagefile. Prints what the handler saw. */
#include <graphics.h>
#include <stdio.h>

static int clicks = 0;
static int loops = 0;

static void on_click(int x, int y) {
    ++clicks;
    printf("click %d at %d,%d after %d loops\n", clicks, x, y, loops);
    circle(x, y, 5);
}

int main(void) {
    initwindow(200, 100, "handlers", 0, 0, 0, 1);
    registermousehandler(WM_LBUTTONDOWN, on_click);
    while (clicks < 3) {
        ++loops;
        delay(10);
    }
    writeimagefile("bgi_mouse_handler.bmp", 0, 0, getmaxx(), getmaxy(), 1, NULL);
    printf("saved, graphresult %d\n", graphresult());
    closegraph();
    return 0;
}
