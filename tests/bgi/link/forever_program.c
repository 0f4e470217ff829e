/* A program that never ends by itself: an animation loop (argument "animate"), a wait for a
 * key (argument "key") or a busy loop polling for a click (argument "click"). Headless, a cap
 * or the end of the scripted keys ends it. */
#include <graphics.h>
#include <string.h>

int main(int argc, char** argv) {
    int gd = DETECT, gm, x = 0;
    initgraph(&gd, &gm, "");
    if (argc > 1 && strcmp(argv[1], "key") == 0) {
        setcolor(YELLOW);
        circle(320, 240, 100);
        while (getch() != 27) {
            circle(320, 240, 50);
        }
        closegraph();
        return 0;
    }
    if (argc > 1 && strcmp(argv[1], "click") == 0) {
        setcolor(LIGHTGREEN);
        rectangle(100, 100, 540, 380);
        while (!ismouseclick(WM_LBUTTONDOWN)) {
        }
        closegraph();
        return 0;
    }
    for (;;) {
        cleardevice();
        setfillstyle(SOLID_FILL, RED);
        fillellipse(x % 640, 240, 20, 20);
        x += 5;
        delay(40);
    }
}
