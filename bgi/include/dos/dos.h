/* dos.h for old DOS programs: delay, sleep, sound, the clock and the calendar, far pointers,
   int86 with the INT 33h mouse calls, itoa. */
#ifndef DFBGI_DOS_DOS_H
#define DFBGI_DOS_DOS_H

#include <dfbgi/keywords.h>

/* The C library declares sleep() and getdate() with other types: they come first, under their
   own names, and ours are reached through the macros below. */
#include <unistd.h>
#define getdate dfbgi_libc_getdate_
#include <time.h>
#undef getdate
/* itoa, ltoa and ultoa, as Borland's dos.h users expect, come with the stdlib.h shim. */
#include <stdlib.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The same prototype as graphics.h's (implemented by the BGI runtime): presents, then waits on
   the program's clock. */
void delay(unsigned ms);
/* sleep(seconds) waits on the program's clock (virtual in headless runs). */
unsigned dfbgi_sleep(unsigned seconds);
#define sleep(seconds) dfbgi_sleep(seconds)
/* The PC speaker is silent. */
void sound(unsigned frequency);
void nosound(void);

struct time {
    unsigned char ti_min;
    unsigned char ti_hour;
    unsigned char ti_hund;
    unsigned char ti_sec;
};
struct date {
    int da_year;
    char da_day;
    char da_mon;
};
/* The local time; in headless runs a fixed 10:10:00 on 15 April 1992 advanced by the program's
   clock, so that runs are repeatable. */
void gettime(struct time* now);
void dfbgi_getdate(struct date* today);
#define getdate(today) dfbgi_getdate(today)
void settime(const struct time* now);
void setdate(const struct date* today);

struct WORDREGS {
    unsigned short ax, bx, cx, dx, si, di, cflag, flags;
};
struct BYTEREGS {
    unsigned char al, ah, bl, bh, cl, ch, dl, dh;
};
union REGS {
    struct WORDREGS x;
    struct BYTEREGS h;
};
struct SREGS {
    unsigned short es, cs, ss, ds;
};
/* Emulated: INT 33h (mouse) functions 0 1 2 3 4 5 6 7 8, INT 16h (keyboard) 0 1 2, INT 10h
   functions 0 (set video mode: ignored) and 0Fh. Any other call sets cflag and writes a notice
   on stderr once. In a headless run each scripted click (DFBGI_MOUSE) is seen by function 3 as
   one poll with the button down and the next with it up, and a poll with no button down lets
   the program clock run 1 ms (so that waiting for a click that never comes ends at a cap). */
int int86(int interrupt_number, union REGS* in, union REGS* out);
int int86x(int interrupt_number, union REGS* in, union REGS* out, struct SREGS* segments);
void segread(struct SREGS* segments);

/* MK_FP, FP_SEG, peek and poke are not provided: there is no video memory at 0xA000 to write
   to, and a link error naming them is clearer than a crash. */

/* Interrupts cannot be disabled. */
void disable(void);
void enable(void);

#ifdef __cplusplus
}
#endif

#endif
