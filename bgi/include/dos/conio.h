/* conio.h for old DOS programs: keys from the graphics window's key queue, text on the terminal. */
#ifndef DFBGI_DOS_CONIO_H
#define DFBGI_DOS_CONIO_H

#ifdef __cplusplus
extern "C" {
#endif

/* The 16 text colours are graphics.h's. */
#include <dfbgi/colors.h>
#ifndef BLINK
#define BLINK 128
#endif

/* textmode() modes and _setcursortype() shapes; accepted and ignored. */
enum text_modes { LASTMODE = -1, BW40 = 0, C40, BW80, C80, MONO = 7, C4350 = 64 };
#define _NOCURSOR 0
#define _SOLIDCURSOR 1
#define _NORMALCURSOR 2

/* Keys: the same prototypes as graphics.h's (implemented by the BGI runtime). */
int getch(void);
int kbhit(void);
/* getch() that also echoes the key on the terminal. */
int getche(void);

/* The terminal: ANSI sequences when standard output is a terminal, plain text otherwise.
   Positions are 1-based as under DOS (column 1..80, row 1..25). */
void clrscr(void);
void clreol(void);
void delline(void);
void insline(void);
void gotoxy(int x, int y);
int wherex(void);
int wherey(void);
void textcolor(int color);
void textbackground(int color);
void textattr(int attribute);
void highvideo(void);
void lowvideo(void);
void normvideo(void);
void textmode(int mode);
void _setcursortype(int shape);
void window(int left, int top, int right, int bottom);
int putch(int c);
int cputs(const char* text);
int cprintf(const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
/* buffer[0] holds the longest line wanted; the line read (echoed) is at buffer + 2, its length
   at buffer[1]. */
char* cgets(char* buffer);
int cscanf(const char* format, ...)
#if defined(__GNUC__)
    __attribute__((format(scanf, 1, 2)))
#endif
    ;

#ifdef __cplusplus
}
#endif

#endif
