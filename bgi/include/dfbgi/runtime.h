/* dfbgi/runtime.h: the BGI runtime's own C interface, for the DOS shims (conio.h, dos.h …), the
 * dfbgi driver, and BGI programs that want our display-file segments. graphics.h includes it.
 * Every function here works before initgraph too (it then answers as if there were no window). */
#ifndef DFBGI_RUNTIME_H
#define DFBGI_RUNTIME_H

#ifdef __cplusplus
extern "C" {
#endif

/* ---- for the shims and the driver --------------------------------------------------------- */

/* The mouse position in BGI coordinates of the graphics window (not viewport-relative) and the
 * buttons held (bit 0 left, bit 1 right, bit 2 middle). Returns 0 (and sets 0, 0, 0) when there
 * is no graphics window. In a headless run the position and buttons are those of the last
 * scripted click (DFBGI_MOUSE) that getmouseclick, ismouseclick or dfbgi_next_click reached. */
int dfbgi_mouse_state(int* x, int* y, int* buttons);

/* 1 in a headless run (DFBGI_HEADLESS=1 at initgraph / initwindow), else 0. */
int dfbgi_is_headless(void);

/* Presents what has been drawn now (the visual page); counts a frame against DFBGI_MAX_FRAMES. */
void dfbgi_present(void);

/* The program's clock in milliseconds since initgraph (or since the first call). Virtual in a
 * headless run: it advances only with delay and with the waits of getch and kbhit, so a
 * headless run never sleeps. */
unsigned long dfbgi_now_ms(void);

/* getch, kbhit, delay, random under names a user program cannot override: what the shims'
 * getche, sleep … should call. getch returns a key from the graphics window's queue (extended
 * keys as 0 and then the scan code), waiting for one and presenting first; kbhit presents and
 * says whether a key is waiting; delay presents and waits (in a headless run it only advances
 * the virtual clock). Without a graphics window getch and kbhit read the terminal (stdin). */
int dfbgi_getch(void);
int dfbgi_kbhit(void);
void dfbgi_delay(unsigned ms);
/* 0 … n-1 (0 for n <= 0), from the library's own generator. */
int dfbgi_random(int n);
void dfbgi_randomize(void);
/* Puts a key back at the front of the queue (ungetch); returns it. */
int dfbgi_ungetch(int key);

/* The next mouse click of the script or the window, oldest first, whatever its kind: returns 1
 * and sets x, y (BGI window coordinates) and button (1 left, 2 right, 4 middle), or 0 when
 * there is none now (INT 33h function 5 and 6 are built on it). */
int dfbgi_next_click(int* x, int* y, int* button);

/* getmouseclick under a name a user program cannot override (graphics.h's C++ overload). */
void dfbgi_getmouseclick(int kind, int* x, int* y);

/* Ends the program as a cap does: writes DFBGI_OUTPUT (and the last frame), prints nothing,
 * and exits with status. */
void dfbgi_exit(int status);

/* ---- our display-file segments, for BGI programs ------------------------------------------ */
/* Between dfbgi_create_segment(n) and dfbgi_close_segment(), BGI drawing calls record into the
 * named segment n (1 … 2147483647) instead of the unnamed segment 0. A named segment stays in
 * the display file: changing it later (transform, visibility, priority, delete) redraws the
 * active page from the display file, so a program can animate by moving segments instead of
 * clearing and redrawing. Closing a segment empties segment 0 (the seeds' rule); what segment 0
 * drew stays on the page until the next redraw. Each returns 0 on success, or on misuse
 * -(1 + the df::ErrorCode's number), e.g. -1 SegmentStillOpen, -6 NoSuchSegment (and
 * graphresult() is then grError). */
int dfbgi_create_segment(int name);
int dfbgi_close_segment(void);
int dfbgi_delete_segment(int name);
int dfbgi_rename_segment(int old_name, int new_name);
int dfbgi_set_segment_visibility(int name, int visible);
int dfbgi_set_segment_priority(int name, double priority);
/* The segment's image transformation in BGI screen coordinates:
 * x' = a x + b y + c, y' = d x + e y + f (y down, as BGI's). */
int dfbgi_set_segment_transform(int name, double a, double b, double c, double d, double e,
                                double f);
/* Shorthands for dfbgi_set_segment_transform: a translation; a rotation by degrees
 * (counter-clockwise on the screen, as BGI's angles) about (cx, cy); a scaling about (cx, cy). */
int dfbgi_set_segment_translation(int name, double dx, double dy);
int dfbgi_set_segment_rotation(int name, double degrees, double cx, double cy);
int dfbgi_set_segment_scaling(int name, double sx, double sy, double cx, double cy);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* DFBGI_RUNTIME_H */
