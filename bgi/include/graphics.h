/* graphics.h: the Borland (Turbo C 2.0 / Borland C++ 3.1) BGI graphics API on the display file,
 * with the common WinBGIm / libgraph extensions, for C (C99 and later) and C++. See docs/bgi.md
 * for every function and how it differs from Borland's. */
#ifndef DFBGI_GRAPHICS_H
#define DFBGI_GRAPHICS_H

/* glibc's stdlib.h declares long random(void); Borland's is int random(int). It is included
 * first so that the macro below can rename Borland's (see random further down). */
#include <limits.h>
#include <stdlib.h>

#include <dfbgi/runtime.h>

#include <dfbgi/keywords.h>

#ifdef __cplusplus
#include <sstream>
extern "C" {
#endif

/* ---- error codes (graphresult) ------------------------------------------------------------ */
enum graphics_errors {
    grOk = 0,
    grNoInitGraph = -1,
    grNotDetected = -2,
    grFileNotFound = -3,
    grInvalidDriver = -4,
    grNoLoadMem = -5,
    grNoScanMem = -6,
    grNoFloodMem = -7,
    grFontNotFound = -8,
    grNoFontMem = -9,
    grInvalidMode = -10,
    grError = -11,
    grIOerror = -12,
    grInvalidFont = -13,
    grInvalidFontNum = -14,
    grInvalidDeviceNum = -15,
    grInvalidVersion = -18
};

/* ---- drivers and modes -------------------------------------------------------------------- */
enum graphics_drivers {
    DETECT = 0,
    CGA = 1,
    MCGA = 2,
    EGA = 3,
    EGA64 = 4,
    EGAMONO = 5,
    IBM8514 = 6,
    HERCMONO = 7,
    ATT400 = 8,
    VGA = 9,
    PC3270 = 10,
    CURRENT_DRIVER = -1
};

enum graphics_modes {
    CGAC0 = 0,
    CGAC1 = 1,
    CGAC2 = 2,
    CGAC3 = 3,
    CGAHI = 4,
    MCGAC0 = 0,
    MCGAC1 = 1,
    MCGAC2 = 2,
    MCGAC3 = 3,
    MCGAMED = 4,
    MCGAHI = 5,
    EGALO = 0,
    EGAHI = 1,
    EGA64LO = 0,
    EGA64HI = 1,
    EGAMONOHI = 3,
    HERCMONOHI = 0,
    ATT400C0 = 0,
    ATT400C1 = 1,
    ATT400C2 = 2,
    ATT400C3 = 3,
    ATT400MED = 4,
    ATT400HI = 5,
    VGALO = 0,
    VGAMED = 1,
    VGAHI = 2,
    PC3270HI = 0,
    IBM8514LO = 0,
    IBM8514HI = 1
};

/* libgraph's "largest mode" for the VGA driver: here 1024x768 with 16 colours (not Borland). */
#define VGAMAX 3

/* ---- colours ------------------------------------------------------------------------------ */
#include <dfbgi/colors.h>

enum CGA_COLORS {
    CGA_LIGHTGREEN = 1,
    CGA_LIGHTRED = 2,
    CGA_YELLOW = 3,
    CGA_LIGHTCYAN = 1,
    CGA_LIGHTMAGENTA = 2,
    CGA_WHITE = 3,
    CGA_GREEN = 1,
    CGA_RED = 2,
    CGA_BROWN = 3,
    CGA_CYAN = 1,
    CGA_MAGENTA = 2,
    CGA_LIGHTGRAY = 3
};

enum EGA_COLORS {
    EGA_BLACK = 0,
    EGA_BLUE = 1,
    EGA_GREEN = 2,
    EGA_CYAN = 3,
    EGA_RED = 4,
    EGA_MAGENTA = 5,
    EGA_LIGHTGRAY = 7,
    EGA_BROWN = 20,
    EGA_DARKGRAY = 56,
    EGA_LIGHTBLUE = 57,
    EGA_LIGHTGREEN = 58,
    EGA_LIGHTCYAN = 59,
    EGA_LIGHTRED = 60,
    EGA_LIGHTMAGENTA = 61,
    EGA_YELLOW = 62,
    EGA_WHITE = 63
};

#define MAXCOLORS 15

/* WinBGIm RGB colours: COLOR(r, g, b) is 0x03000000 | b << 16 | g << 8 | r (a Windows COLORREF
 * with a flag), usable wherever a colour index is. */
#ifdef __cplusplus
#define DFBGI_UINT_(v) static_cast<unsigned>(v)
#define DFBGI_INT_(v) static_cast<int>(v)
#else
#define DFBGI_UINT_(v) ((unsigned)(v))
#define DFBGI_INT_(v) ((int)(v))
#endif
#define COLOR(r, g, b)                                                                             \
    DFBGI_INT_(0x03000000u | ((DFBGI_UINT_(b) & 0xFFu) << 16) | ((DFBGI_UINT_(g) & 0xFFu) << 8) |  \
               (DFBGI_UINT_(r) & 0xFFu))
#ifndef RGB
#define RGB(r, g, b) COLOR(r, g, b)
#endif
#define IS_BGI_COLOR(v) (((v) >= 0) && ((v) < 16))
#define IS_RGB_COLOR(v) ((DFBGI_UINT_(v) & 0x03000000u) == 0x03000000u)
#define RED_VALUE(v) DFBGI_INT_(DFBGI_UINT_(converttorgb(v)) & 0xFFu)
#define GREEN_VALUE(v) DFBGI_INT_((DFBGI_UINT_(converttorgb(v)) >> 8) & 0xFFu)
#define BLUE_VALUE(v) DFBGI_INT_((DFBGI_UINT_(converttorgb(v)) >> 16) & 0xFFu)

/* ---- line styles and widths --------------------------------------------------------------- */
enum line_styles {
    SOLID_LINE = 0,
    DOTTED_LINE = 1,
    CENTER_LINE = 2,
    DASHED_LINE = 3,
    USERBIT_LINE = 4
};
enum line_widths { NORM_WIDTH = 1, THICK_WIDTH = 3 };

/* ---- fonts, directions, justification ----------------------------------------------------- */
enum font_names {
    DEFAULT_FONT = 0,
    TRIPLEX_FONT = 1,
    SMALL_FONT = 2,
    SANS_SERIF_FONT = 3,
    GOTHIC_FONT = 4,
    SCRIPT_FONT = 5,
    SIMPLEX_FONT = 6,
    TRIPLEX_SCR_FONT = 7,
    COMPLEX_FONT = 8,
    EUROPEAN_FONT = 9,
    BOLD_FONT = 10
};
#define HORIZ_DIR 0
#define VERT_DIR 1
#define USER_CHAR_SIZE 0

enum text_just { LEFT_TEXT = 0, CENTER_TEXT = 1, RIGHT_TEXT = 2, BOTTOM_TEXT = 0, TOP_TEXT = 2 };

/* ---- fill patterns, write modes ----------------------------------------------------------- */
enum fill_patterns {
    EMPTY_FILL,
    SOLID_FILL,
    LINE_FILL,
    LTSLASH_FILL,
    SLASH_FILL,
    BKSLASH_FILL,
    LTBKSLASH_FILL,
    HATCH_FILL,
    XHATCH_FILL,
    INTERLEAVE_FILL,
    WIDE_DOT_FILL,
    CLOSE_DOT_FILL,
    USER_FILL
};

enum putimage_ops { COPY_PUT, XOR_PUT, OR_PUT, AND_PUT, NOT_PUT };

/* ---- types -------------------------------------------------------------------------------- */
struct palettetype {
    unsigned char size;
    signed char colors[MAXCOLORS + 1];
};

struct linesettingstype {
    int linestyle;
    unsigned upattern;
    int thickness;
};

struct textsettingstype {
    int font;
    int direction;
    int charsize;
    int horiz;
    int vert;
};

struct fillsettingstype {
    int pattern;
    int color;
};

struct pointtype {
    int x, y;
};

struct viewporttype {
    int left, top, right, bottom;
    int clip;
};

struct arccoordstype {
    int x, y;
    int xstart, ystart, xend, yend;
};

/* ---- the Borland functions ---------------------------------------------------------------- */
void far arc(int x, int y, int stangle, int endangle, int radius);
void far bar(int left, int top, int right, int bottom);
void far bar3d(int left, int top, int right, int bottom, int depth, int topflag);
void far circle(int x, int y, int radius);
void far cleardevice(void);
void far clearviewport(void);
void far detectgraph(int far* graphdriver, int far* graphmode);
void far drawpoly(int numpoints, const int far* polypoints);
void far ellipse(int x, int y, int stangle, int endangle, int xradius, int yradius);
void far fillellipse(int x, int y, int xradius, int yradius);
void far fillpoly(int numpoints, const int far* polypoints);
void far floodfill(int x, int y, int border);
void far getarccoords(struct arccoordstype far* arccoords);
void far getaspectratio(int far* xasp, int far* yasp);
int far getbkcolor(void);
int far getcolor(void);
struct palettetype* far getdefaultpalette(void);
char* far getdrivername(void);
void far getfillpattern(char far* pattern);
void far getfillsettings(struct fillsettingstype far* fillinfo);
int far getgraphmode(void);
void far getimage(int left, int top, int right, int bottom, void far* bitmap);
void far getlinesettings(struct linesettingstype far* lineinfo);
int far getmaxcolor(void);
int far getmaxmode(void);
int far getmaxx(void);
int far getmaxy(void);
char* far getmodename(int mode_number);
void far getmoderange(int graphdriver, int far* lomode, int far* himode);
unsigned far getpixel(int x, int y);
void far getpalette(struct palettetype far* palette);
int far getpalettesize(void);
void far gettextsettings(struct textsettingstype far* texttypeinfo);
void far getviewsettings(struct viewporttype far* viewport);
int far getx(void);
int far gety(void);
void far graphdefaults(void);
char* far grapherrormsg(int errorcode);
void far _graphfreemem(void far* ptr, unsigned size);
void far* far _graphgetmem(unsigned size);
int far graphresult(void);
unsigned far imagesize(int left, int top, int right, int bottom);
void far initgraph(int far* graphdriver, int far* graphmode, const char far* pathtodriver);
int far installuserdriver(const char far* name, int huge (*detect)(void));
int far installuserfont(const char far* name);
void far line(int x1, int y1, int x2, int y2);
void far linerel(int dx, int dy);
void far lineto(int x, int y);
void far moverel(int dx, int dy);
void far moveto(int x, int y);
void far outtext(const char far* textstring);
void far outtextxy(int x, int y, const char far* textstring);
void far pieslice(int x, int y, int stangle, int endangle, int radius);
void far putimage(int left, int top, const void far* bitmap, int op);
void far putpixel(int x, int y, int color);
void far rectangle(int left, int top, int right, int bottom);
int registerbgidriver(void (*driver)(void));
int far registerfarbgidriver(void far* driver);
int registerbgifont(void (*font)(void));
int far registerfarbgifont(void far* font);
void far restorecrtmode(void);
void far sector(int x, int y, int stangle, int endangle, int xradius, int yradius);
void far setactivepage(int page);
void far setallpalette(const struct palettetype far* palette);
void far setaspectratio(int xasp, int yasp);
void far setbkcolor(int color);
void far setcolor(int color);
void far setfillpattern(const char far* upattern, int color);
void far setfillstyle(int pattern, int color);
unsigned far setgraphbufsize(unsigned bufsize);
void far setgraphmode(int mode);
void far setlinestyle(int linestyle, unsigned upattern, int thickness);
void far setpalette(int colornum, int color);
void far setrgbpalette(int colornum, int red, int green, int blue);
void far settextjustify(int horiz, int vert);
void far settextstyle(int font, int direction, int charsize);
void far setusercharsize(int multx, int divx, int multy, int divy);
void far setviewport(int left, int top, int right, int bottom, int clip);
void far setvisualpage(int page);
void far setwritemode(int mode);
int far textheight(const char far* textstring);
int far textwidth(const char far* textstring);

/* The linked-in drivers and fonts of BGIOBJ, for registerbgidriver / registerbgifont (accepted
 * and ignored: every driver and font is built in). */
void CGA_driver(void);
void EGAVGA_driver(void);
void IBM8514_driver(void);
void Herc_driver(void);
void ATT_driver(void);
void PC3270_driver(void);
void triplex_font(void);
void small_font(void);
void sansserif_font(void);
void gothic_font(void);
extern int CGA_driver_far[];
extern int EGAVGA_driver_far[];
extern int IBM8514_driver_far[];
extern int Herc_driver_far[];
extern int ATT_driver_far[];
extern int PC3270_driver_far[];
extern int triplex_font_far[];
extern int small_font_far[];
extern int sansserif_font_far[];
extern int gothic_font_far[];

/* ---- conio / dos functions lab programs call without including conio.h or dos.h ---------- */
int getch(void);
int kbhit(void);
void delay(unsigned ms);
/* Borland's int random(int n) (0 … n-1) clashes with glibc's long random(void), so random is a
 * macro for dfbgi_random; a program that defines its own random(int) defines dfbgi_random
 * instead, which overrides the library's (weak) one. The macro is variadic so that other
 * functions named random (random(a, b) in a C++ library) still compile, under the new name.
 * randomize() seeds it from the time. */
#ifndef random
#define random(...) dfbgi_random(__VA_ARGS__)
#endif
#ifndef randomize
#define randomize() dfbgi_randomize()
#endif

/* ---- WinBGIm / libgraph extensions -------------------------------------------------------- */
#define CURRENT_WINDOW -1
#define ALL_WINDOWS -2
#define NO_CURRENT_WINDOW -3

/* Mouse event kinds (the Windows message numbers WinBGIm uses). */
#ifndef WM_MOUSEMOVE
#define WM_MOUSEMOVE 0x0200
#define WM_LBUTTONDOWN 0x0201
#define WM_LBUTTONUP 0x0202
#define WM_LBUTTONDBLCLK 0x0203
#define WM_RBUTTONDOWN 0x0204
#define WM_RBUTTONUP 0x0205
#define WM_RBUTTONDBLCLK 0x0206
#define WM_MBUTTONDOWN 0x0207
#define WM_MBUTTONUP 0x0208
#define WM_MBUTTONDBLCLK 0x0209
#endif

/* The second byte getch returns after a 0 for an extended key (DOS scan codes). */
#define KEY_HOME 71
#define KEY_UP 72
#define KEY_PGUP 73
#define KEY_LEFT 75
#define KEY_CENTER 76
#define KEY_RIGHT 77
#define KEY_END 79
#define KEY_DOWN 80
#define KEY_PGDN 81
#define KEY_INSERT 82
#define KEY_DELETE 83
#define KEY_F1 59
#define KEY_F2 60
#define KEY_F3 61
#define KEY_F4 62
#define KEY_F5 63
#define KEY_F6 64
#define KEY_F7 65
#define KEY_F8 66
#define KEY_F9 67
#define KEY_F10 68

#ifdef __cplusplus
int initwindow(int width, int height, const char* title = "Windows BGI", int left = 0, int top = 0,
               int dbflag = 0, int closeflag = 1);
void closegraph(int window = ALL_WINDOWS);
#else
int initwindow(int width, int height, const char* title, int left, int top, int dbflag,
               int closeflag);
void closegraph(void);
#endif
int getcurrentwindow(void);
void setcurrentwindow(int window);
int getwindowwidth(void);
int getwindowheight(void);
int getmaxwidth(void);
int getmaxheight(void);
int getactivepage(void);
int getvisualpage(void);
void swapbuffers(void);
int converttorgb(int color);
int getdisplaycolor(int color);

int ismouseclick(int kind);
void clearmouseclick(int kind);
/* C: getmouseclick(kind, &x, &y); C++ also getmouseclick(kind, x, y) as in WinBGIm. The
 * position of the oldest click of that kind (-1, -1 when there is none), which is removed. */
void getmouseclick(int kind, int* x, int* y);
void setmousequeuestatus(int kind, int status);
int mousex(void);
int mousey(void);
/* The handler is called with the event's position for every event of that kind (a null
 * handler unregisters), whether or not the kind is queued (setmousequeuestatus). */
void registermousehandler(int kind, void (*handler)(int x, int y));

/* Refreshing off: drawing shows only at refreshallbgi / refreshbgi (and closegraph); delay,
 * kbhit, getch and the steady refresh no longer present. refreshbgi presents the whole page. */
void setrefreshingbgi(int value);
int getrefreshingbgi(void);
void refreshallbgi(void);
void refreshbgi(int left, int top, int right, int bottom);
/* The program's window keeps its size here: isresizeevent is always 0. */
int isresizeevent(void);
void clearresizeevent(void);

/* Image files. writeimagefile saves the rectangle (viewport-relative, INT_MAX: to the screen's
 * edge) of the active page (active != 0) or the visual page as a 24-bit BMP file, or a PNG
 * file when the name ends in .png. readimagefile draws a BMP (1, 4, 8, 24, 32 bits,
 * uncompressed) or PNG file scaled into the rectangle (INT_MAX: at the image's own size),
 * clipped like putimage; a pixel showing exactly a palette colour becomes that colour index.
 * printimage prints nothing (there is no printer; it says so once on stderr). The window
 * handle of WinBGIm is a void* and ignored. */
#ifdef __cplusplus
void showerrorbox(const char* message = 0);
void writeimagefile(const char* filename = 0, int left = 0, int top = 0, int right = INT_MAX,
                    int bottom = INT_MAX, int active = 1, void* hwnd = 0);
void readimagefile(const char* filename = 0, int left = 0, int top = 0, int right = INT_MAX,
                   int bottom = INT_MAX);
void printimage(const char* title = 0, double width_inches = 7, double border_left_inches = 0.75,
                double border_top_inches = 0.75, int left = 0, int top = 0, int right = INT_MAX,
                int bottom = INT_MAX, int active = 1, void* hwnd = 0);
#else
/* WinBGIm's message box: the message on stderr. */
void showerrorbox(const char* message);
void writeimagefile(const char* filename, int left, int top, int right, int bottom, int active,
                    void* hwnd);
void readimagefile(const char* filename, int left, int top, int right, int bottom);
void printimage(const char* title, double width_inches, double border_left_inches,
                double border_top_inches, int left, int top, int right, int bottom, int active,
                void* hwnd);
#endif

#ifdef __cplusplus
} /* extern "C" */

inline void getmouseclick(int kind, int& x, int& y) {
    dfbgi_getmouseclick(kind, &x, &y);
}

/* WinBGIm's text stream: write to bgiout, then outstream() draws it at the current position or
 * outstreamxy(x, y) at (x, y), and empties it. */
extern std::ostringstream bgiout;
void outstream(void);
void outstreamxy(int x, int y);
/* The same with another stream than bgiout (WinBGIm's optional argument). */
void outstream(std::ostringstream& out);
void outstreamxy(int x, int y, std::ostringstream& out);
#endif

#endif /* DFBGI_GRAPHICS_H */
