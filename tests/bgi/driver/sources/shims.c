/* The DOS shims' behaviour, printed: itoa and friends, the Borland string functions, setmem and
   movmem, bioskey's scan codes, the headless clock and calendar, sleep, and INT 33h with the
   scripted clicks. Run headless with keys "a{ESC}{F1}" and clicks "10,20,1;30,40,2;50,60,1". */
#include <graphics.h>
#include <conio.h>
#include <dos.h>
#include <bios.h>
#include <mem.h>
#include <alloc.h>
#include <stdio.h>
#include <string.h>
#include <values.h>

int main(void)
{
    int gd = DETECT, gm;
    char text[40], copy[40];
    struct time t;
    struct date d;
    union REGS r;

    printf("itoa %s", itoa(-255, text, 10));
    printf(" %s", itoa(255, text, 16));
    printf(" %s\n", ltoa(-1L, text, 10));
    printf("itoa16 %s ultoa %s\n", itoa(-1, text, 16), ultoa(4294967295UL, copy, 2) + 28);
    strcpy(text, "Hello");
    printf("strupr %s", strupr(text));
    printf(" strrev %s stricmp %d\n", strrev(strlwr(text)), stricmp("ABC", "abc"));
    setmem(text, 5, 'x');
    text[5] = 0;
    movmem(text, text + 1, 4);
    printf("setmem/movmem %s maxint %d coreleft %lu\n", text, MAXINT, coreleft());

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    printf("bioskey %04x", bioskey(0));
    printf(" %04x", bioskey(0));
    printf(" %04x\n", bioskey(0));
    gettime(&t);
    getdate(&d);
    printf("time %02d:%02d:%02d.%02d date %d-%02d-%02d\n", t.ti_hour, t.ti_min, t.ti_sec,
           t.ti_hund, d.da_year, d.da_mon, d.da_day);
    sleep(2);
    delay(250);
    gettime(&t);
    printf("after sleep(2), delay(250): %02d:%02d:%02d.%02d\n", t.ti_hour, t.ti_min, t.ti_sec,
           t.ti_hund);

    r.x.ax = 0;
    int86(0x33, &r, &r);
    printf("mouse reset ax=%04x buttons=%d\n", r.x.ax, r.x.bx);
    r.x.ax = 3;
    int86(0x33, &r, &r);
    printf("poll b=%d at %d,%d\n", r.x.bx, r.x.cx, r.x.dx);
    r.x.ax = 3;
    int86(0x33, &r, &r);
    printf("poll b=%d at %d,%d\n", r.x.bx, r.x.cx, r.x.dx);
    r.x.ax = 5; /* presses of the left button not yet reported */
    r.x.bx = 0;
    int86(0x33, &r, &r);
    printf("left presses %d, last at %d,%d\n", r.x.bx, r.x.cx, r.x.dx);
    r.x.ax = 7; /* x range 0..25: positions are clamped */
    r.x.cx = 0;
    r.x.dx = 25;
    int86(0x33, &r, &r);
    r.x.ax = 3;
    int86(0x33, &r, &r);
    printf("poll b=%d at %d,%d\n", r.x.bx, r.x.cx, r.x.dx);
    r.x.ax = 0x0C; /* install a handler: not emulated */
    int86(0x33, &r, &r);
    printf("function 0Ch cflag=%d\n", r.x.cflag);
    closegraph();
    return 0;
}
