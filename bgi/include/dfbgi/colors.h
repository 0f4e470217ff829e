/* The 16 colours of BGI and of conio's text mode: one enum for graphics.h and conio.h, either
   of which may come first (Borland guarded it with __COLORS in both). */
#ifndef DFBGI_COLORS_H
#define DFBGI_COLORS_H

#ifndef __COLORS
#define __COLORS
enum COLORS {
    BLACK,
    BLUE,
    GREEN,
    CYAN,
    RED,
    MAGENTA,
    BROWN,
    LIGHTGRAY,
    DARKGRAY,
    LIGHTBLUE,
    LIGHTGREEN,
    LIGHTCYAN,
    LIGHTRED,
    LIGHTMAGENTA,
    YELLOW,
    WHITE
};
#endif

#endif
