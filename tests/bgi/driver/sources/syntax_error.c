#include <graphics.h>

void main()
{
    int gd = DETECT, gm
    initgraph(&gd, &gm, "");
}
