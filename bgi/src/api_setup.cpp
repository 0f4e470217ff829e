// Entry points: initialising and closing graphics, drivers and modes, errors, the WinBGIm
// window calls.
#include "api.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

using df::bgi::state;

struct ModeInfo {
    int width;
    int height;
};

struct DriverInfo {
    const char* name; // getdrivername: the .BGI file Borland would load
    const char* label;
    int low_mode;
    int high_mode;
};

// Driver numbers 1 … 10 (CGA … PC3270).
constexpr std::array<DriverInfo, 10> drivers{{
    {"CGA", "CGA", 0, 4},
    {"CGA", "MCGA", 0, 5},
    {"EGAVGA", "EGA", 0, 1},
    {"EGAVGA", "EGA64", 0, 1},
    {"EGAVGA", "EGAMONO", 3, 3},
    {"IBM8514", "IBM8514", 0, 1},
    {"HERC", "HERCMONO", 0, 0},
    {"ATT", "ATT400", 0, 5},
    {"EGAVGA", "VGA", 0, 2},
    {"PC3270", "PC3270", 0, 0},
}};

const DriverInfo* driver_info(int driver) {
    if (driver < 1 || driver > 10) {
        return nullptr;
    }
    return &drivers[static_cast<std::size_t>(driver - 1)];
}

// The resolution of a mode; nothing for a mode the driver does not have.
std::optional<ModeInfo> mode_info(int driver, int mode) {
    switch (driver) {
    case CGA:
        return mode >= 0 && mode <= 3 ? ModeInfo{320, 200}
               : mode == 4            ? std::optional(ModeInfo{640, 200})
                                      : std::nullopt;
    case MCGA:
        return mode >= 0 && mode <= 3 ? ModeInfo{320, 200}
               : mode == 4            ? std::optional(ModeInfo{640, 200})
               : mode == 5            ? std::optional(ModeInfo{640, 480})
                                      : std::nullopt;
    case EGA:
        return mode == 0   ? ModeInfo{640, 200}
               : mode == 1 ? std::optional(ModeInfo{640, 350})
                           : std::nullopt;
    case EGA64:
        return mode == 0   ? ModeInfo{640, 200}
               : mode == 1 ? std::optional(ModeInfo{640, 350})
                           : std::nullopt;
    case EGAMONO:
        return mode == 3 ? std::optional(ModeInfo{640, 350}) : std::nullopt;
    case IBM8514:
        return mode == 0   ? ModeInfo{640, 480}
               : mode == 1 ? std::optional(ModeInfo{1024, 768})
                           : std::nullopt;
    case HERCMONO:
        return mode == 0 ? std::optional(ModeInfo{720, 348}) : std::nullopt;
    case ATT400:
        return mode >= 0 && mode <= 3   ? ModeInfo{320, 200}
               : mode == 4 || mode == 5 ? std::optional(ModeInfo{640, 400})
                                        : std::nullopt;
    case VGA:
        return mode == 0        ? ModeInfo{640, 200}
               : mode == 1      ? std::optional(ModeInfo{640, 350})
               : mode == 2      ? std::optional(ModeInfo{640, 480})
               : mode == VGAMAX ? std::optional(ModeInfo{1024, 768})
                                : std::nullopt;
    case PC3270:
        return mode == 0 ? std::optional(ModeInfo{720, 350}) : std::nullopt;
    default:
        return std::nullopt;
    }
}

char* text_buffer(const std::string& text) {
    static char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
    return buffer;
}

void open_graphics(int driver, int mode, int width, int height, const char* title, int left,
                   int top) {
    state().open(driver, mode, width, height, title == nullptr ? "BGI" : title, left, top);
}

} // namespace

DFBGI_WEAK void initgraph(int* graphdriver, int* graphmode, const char*) {
    int driver = graphdriver != nullptr ? *graphdriver : DETECT;
    int mode = graphmode != nullptr ? *graphmode : VGAHI;
    if (driver == DETECT) {
        driver = VGA;
        mode = VGAHI;
    }
    const auto info = mode_info(driver, mode);
    if (!driver_info(driver)) {
        state().result = grInvalidDriver;
        if (graphdriver != nullptr) {
            *graphdriver = grInvalidDriver;
        }
        return;
    }
    if (!info) {
        state().result = grInvalidMode;
        if (graphdriver != nullptr) {
            *graphdriver = grInvalidMode;
        }
        return;
    }
    if (graphdriver != nullptr) {
        *graphdriver = driver;
    }
    if (graphmode != nullptr) {
        *graphmode = mode;
    }
    open_graphics(driver, mode, info->width, info->height, "BGI", -1, -1);
}

DFBGI_WEAK void detectgraph(int* graphdriver, int* graphmode) {
    if (graphdriver != nullptr) {
        *graphdriver = VGA;
    }
    if (graphmode != nullptr) {
        *graphmode = VGAHI;
    }
}

DFBGI_WEAK int initwindow(int width, int height, const char* title, int left, int top, int, int) {
    if (width <= 0 || height <= 0) {
        state().result = grInvalidMode;
        return -1;
    }
    open_graphics(VGA, VGAHI, width, height, title, left, top);
    return 0;
}

DFBGI_WEAK void closegraph(int) {
    state().close();
}

DFBGI_WEAK int graphresult(void) {
    const int result = state().result;
    state().result = grOk;
    return result;
}

DFBGI_WEAK char* grapherrormsg(int errorcode) {
    switch (errorcode) {
    case grOk:
        return text_buffer("No error");
    case grNoInitGraph:
        return text_buffer("(BGI) graphics not installed (use initgraph)");
    case grNotDetected:
        return text_buffer("Graphics hardware not detected");
    case grFileNotFound:
        return text_buffer("Device driver file not found");
    case grInvalidDriver:
        return text_buffer("Invalid device driver file");
    case grNoLoadMem:
        return text_buffer("Not enough memory to load driver");
    case grNoScanMem:
        return text_buffer("Out of memory in scan fill");
    case grNoFloodMem:
        return text_buffer("Out of memory in flood fill");
    case grFontNotFound:
        return text_buffer("Font file not found");
    case grNoFontMem:
        return text_buffer("Not enough memory to load font");
    case grInvalidMode:
        return text_buffer("Invalid graphics mode for selected driver");
    case grError:
        return text_buffer("Graphics error");
    case grIOerror:
        return text_buffer("Graphics I/O error");
    case grInvalidFont:
        return text_buffer("Invalid font file");
    case grInvalidFontNum:
        return text_buffer("Invalid font number");
    case grInvalidDeviceNum:
        return text_buffer("Invalid device number");
    case grInvalidVersion:
        return text_buffer("Invalid version number");
    default:
        return text_buffer("Graphics error (" + std::to_string(errorcode) + ")");
    }
}

DFBGI_WEAK int getmaxx(void) {
    return state().width - 1;
}
DFBGI_WEAK int getmaxy(void) {
    return state().height - 1;
}
DFBGI_WEAK int getmaxcolor(void) {
    return 15;
}
DFBGI_WEAK int getgraphmode(void) {
    if (!df::bgi::require_open()) {
        return grNoInitGraph;
    }
    return state().mode;
}
DFBGI_WEAK int getmaxmode(void) {
    const DriverInfo* info = driver_info(state().driver);
    return info != nullptr ? info->high_mode : 0;
}

DFBGI_WEAK char* getdrivername(void) {
    const DriverInfo* info = driver_info(state().driver);
    return text_buffer(info != nullptr ? info->name : "EGAVGA");
}

DFBGI_WEAK char* getmodename(int mode_number) {
    const DriverInfo* info = driver_info(state().driver);
    const auto mode = mode_info(state().driver, mode_number);
    if (info == nullptr || !mode) {
        return text_buffer("Invalid mode");
    }
    return text_buffer(std::to_string(mode->width) + " x " + std::to_string(mode->height) + " " +
                       info->label);
}

DFBGI_WEAK void getmoderange(int graphdriver, int* lomode, int* himode) {
    const DriverInfo* info =
        driver_info(graphdriver == CURRENT_DRIVER ? state().driver : graphdriver);
    if (lomode != nullptr) {
        *lomode = info != nullptr ? info->low_mode : -1;
    }
    if (himode != nullptr) {
        *himode = info != nullptr ? info->high_mode : -1;
    }
    if (info == nullptr) {
        state().result = grInvalidDriver;
    }
}

DFBGI_WEAK void setgraphmode(int mode) {
    const auto info = mode_info(state().driver, mode);
    if (!info) {
        state().result = grInvalidMode;
        return;
    }
    open_graphics(state().driver, mode, info->width, info->height, "BGI", -1, -1);
}

// The window stays (there is no text screen to return to); setgraphmode starts afresh.
DFBGI_WEAK void restorecrtmode(void) {
    df::bgi::state().present();
}

DFBGI_WEAK void graphdefaults(void) {
    if (!df::bgi::require_open()) {
        return;
    }
    state().flush();
    state().defaults();
}

DFBGI_WEAK void getaspectratio(int* xasp, int* yasp) {
    if (xasp != nullptr) {
        *xasp = state().aspect_x;
    }
    if (yasp != nullptr) {
        *yasp = state().aspect_y;
    }
}

DFBGI_WEAK void setaspectratio(int xasp, int yasp) {
    if (xasp <= 0 || yasp <= 0) {
        state().result = grError;
        return;
    }
    state().aspect_x = xasp;
    state().aspect_y = yasp;
}

// Drivers and fonts are built in: these are accepted and do nothing.
DFBGI_WEAK int installuserdriver(const char*, int (*)(void)) {
    return grOk;
}
DFBGI_WEAK int installuserfont(const char*) {
    return DEFAULT_FONT;
}
DFBGI_WEAK int registerbgidriver(void (*)(void)) {
    return VGA;
}
DFBGI_WEAK int registerfarbgidriver(void*) {
    return VGA;
}
DFBGI_WEAK int registerbgifont(void (*)(void)) {
    return TRIPLEX_FONT;
}
DFBGI_WEAK int registerfarbgifont(void*) {
    return TRIPLEX_FONT;
}
DFBGI_WEAK unsigned setgraphbufsize(unsigned) {
    return 4096;
}
DFBGI_WEAK void* _graphgetmem(unsigned size) {
    return std::malloc(size);
}
DFBGI_WEAK void _graphfreemem(void* ptr, unsigned) {
    std::free(ptr);
}

DFBGI_WEAK void CGA_driver(void) {}
DFBGI_WEAK void EGAVGA_driver(void) {}
DFBGI_WEAK void IBM8514_driver(void) {}
DFBGI_WEAK void Herc_driver(void) {}
DFBGI_WEAK void ATT_driver(void) {}
DFBGI_WEAK void PC3270_driver(void) {}
DFBGI_WEAK void triplex_font(void) {}
DFBGI_WEAK void small_font(void) {}
DFBGI_WEAK void sansserif_font(void) {}
DFBGI_WEAK void gothic_font(void) {}
DFBGI_WEAK int CGA_driver_far[1];
DFBGI_WEAK int EGAVGA_driver_far[1];
DFBGI_WEAK int IBM8514_driver_far[1];
DFBGI_WEAK int Herc_driver_far[1];
DFBGI_WEAK int ATT_driver_far[1];
DFBGI_WEAK int PC3270_driver_far[1];
DFBGI_WEAK int triplex_font_far[1];
DFBGI_WEAK int small_font_far[1];
DFBGI_WEAK int sansserif_font_far[1];
DFBGI_WEAK int gothic_font_far[1];

// ---- WinBGIm: one window -----------------------------------------------------------------------
DFBGI_WEAK int getcurrentwindow(void) {
    return state().is_open() ? 0 : NO_CURRENT_WINDOW;
}
DFBGI_WEAK void setcurrentwindow(int) {}
DFBGI_WEAK int getwindowwidth(void) {
    return state().width;
}
DFBGI_WEAK int getwindowheight(void) {
    return state().height;
}
DFBGI_WEAK int getmaxwidth(void) {
    return 1920;
}
DFBGI_WEAK int getmaxheight(void) {
    return 1080;
}

// ---- WinBGIm: refreshing, resizing, the error box ---------------------------------------------
DFBGI_WEAK void setrefreshingbgi(int value) {
    state().refreshing = value != 0;
}
DFBGI_WEAK int getrefreshingbgi(void) {
    return state().refreshing ? 1 : 0;
}
DFBGI_WEAK void refreshallbgi(void) {
    state().present();
}
DFBGI_WEAK void refreshbgi(int, int, int, int) {
    state().present();
}
DFBGI_WEAK int isresizeevent(void) {
    return 0;
}
DFBGI_WEAK void clearresizeevent(void) {}
DFBGI_WEAK void showerrorbox(const char* message) {
    std::fprintf(stderr, "dfbgi: %s\n", message != nullptr ? message : "error");
}
