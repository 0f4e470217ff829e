// The BGI library's state (one per process): the runtime (settings, clock, input, window) and
// the graphics (display file, pages, palette, the BGI attributes and viewport), and the
// internal operations every public entry point is built from. Public BGI names are never called
// from here: the entry points (api_*.cpp) call these.
#pragma once

#include "input.hpp"
#include "window.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>
#include <df/view.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace df::bgi {

// A kbhit or ismouseclick that finds nothing lets this pass on a headless run's clock.
inline constexpr std::uint64_t poll_ms = 10;

// ---- colours ----------------------------------------------------------------------------------
// A page holds logical colours, not what they look like: palette index i is 0xFF00000i, a
// WinBGIm RGB colour is 0xFFrrggbb (with (0, 0, b < 16) stored as (1, 0, b) so that it cannot be
// taken for an index). Presenting maps indices through the palette, so setpalette changes how
// existing pixels look, as on VGA.
using Logical = std::uint32_t;
inline constexpr Logical logical_index_base = 0xFF000000u;
inline constexpr std::uint32_t rgb_flag = 0x03000000u; // WinBGIm's COLOR(r, g, b) flag

Logical logical_color(int bgi_color);
int bgi_color_of(Logical logical);
constexpr bool is_index(Logical logical) {
    return (logical & 0x00FFFFFFu) < 16;
}
// The ARGB colour of a 6-bit EGA colour number (rgbRGB: bits 0-2 two thirds, 3-5 one third).
std::uint32_t ega_rgb(int ega);
// Combines a source pixel into a destination pixel (XOR_PUT, OR_PUT, AND_PUT, NOT_PUT,
// COPY_PUT), on indices as VGA does when both are indices, on the displayed RGB otherwise.
enum class PutOp : std::uint8_t { Copy, Xor, Or, And, Not };
Logical combine(Logical destination, Logical source, PutOp op,
                const std::array<std::uint32_t, 16>& display);

// ---- settings ---------------------------------------------------------------------------------
struct Settings {
    bool headless = false;
    std::string output;           // DFBGI_OUTPUT
    std::string frames;           // DFBGI_FRAMES (a %d, %0Nd pattern)
    std::uint64_t max_frames = 0; // 0: none
    std::uint64_t max_ms = 0;     // 0: none
};
// The settings from the environment (headless defaults: 10000 frames, 600000 ms); exits with a
// message and status 2 on a malformed variable.
Settings settings_from_environment();

// The frame file name for frame number n of a DFBGI_FRAMES pattern.
std::string frame_path(const std::string& pattern, std::uint64_t n);

struct Viewport {
    int left = 0;
    int top = 0;
    int right = 0;
    int bottom = 0;
    bool clip = true;
};

struct ArcCoords {
    int x = 0, y = 0, xstart = 0, ystart = 0, xend = 0, yend = 0;
};

class State {
public:
    // ---- lifecycle --------------------------------------------------------------------------
    // Opens graphics of width x height (driver and mode as reported); result() tells.
    void open(int driver, int mode, int width, int height, const std::string& title, int left,
              int top);
    void close();
    bool is_open() const { return open_; }
    void defaults(); // graphdefaults

    int result = 0; // graphresult (read and reset by the entry point)
    int driver = 9;
    int mode = 2;
    int width = 640;
    int height = 480;

    // ---- BGI attributes (as the program set them) --------------------------------------------
    int color = 15;
    int background = 0;
    int line_style = 0;
    unsigned line_pattern = 0xFFFF;
    int thickness = 1;
    int fill_style = 1;
    int fill_color = 15;
    std::array<unsigned char, 8> fill_pattern{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    int font = 0;
    int direction = 0;
    int char_size = 1;
    int user_mult_x = 1, user_div_x = 1, user_mult_y = 1, user_div_y = 1;
    int justify_horizontal = 0;
    int justify_vertical = 2;
    int write_mode = 0;
    int aspect_x = 10000, aspect_y = 10000;
    Viewport viewport;
    int cp_x = 0, cp_y = 0; // viewport-relative
    ArcCoords arc;
    std::array<signed char, 16> palette{};       // EGA colour numbers
    std::optional<std::uint32_t> background_rgb; // setbkcolor(COLOR(r, g, b))
    std::array<std::uint32_t, 64> dac{};         // what each EGA colour number looks like
    int active_page = 0;
    int visual_page = 0;

    // ---- geometry ------------------------------------------------------------------------------
    // The world point of the viewport-relative BGI pixel (x, y): its centre, absolute.
    Point world(double x, double y) const {
        return {viewport.left + x + 0.5, viewport.top + y + 0.5};
    }
    View view() const;        // the current viewport's window, viewport and clipping
    View screen_view() const; // the whole screen
    int text_scale() const;
    int text_width(const char* text) const;
    int text_height(const char* text) const;

    // ---- recording ----------------------------------------------------------------------------
    enum class Attributes : std::uint8_t { Line, Fill, Text, Color };
    // Records a primitive into the receiving segment with the attributes it needs; with a write
    // mode other than COPY_PUT (lines only) the primitive is drawn through a scratch layer and
    // combined into the page instead. bounds: absolute BGI pixels the primitive may touch.
    void record(Attributes attributes, const std::function<void(DisplayFile&)>& primitive);
    void record_with_write_mode(int x0, int y0, int x1, int y1,
                                const std::function<void(DisplayFile&)>& primitive);
    void record_pixel(int x, int y, int bgi_color); // the fast path of putpixel

    // ---- pages ---------------------------------------------------------------------------------
    // Draws what was recorded since the last flush onto the active page.
    void flush();
    Framebuffer& page() { return pages_[static_cast<std::size_t>(active_page)]; }
    Logical pixel(int absolute_x, int absolute_y); // flushes; 0 outside the screen
    // Raster operations (putimage, XOR lines, part of the screen cleared) act on the page
    // directly: begin flushes, end notes the change.
    void raster_begin() { flush(); }
    void raster_end();
    void clear_device();
    void clear_viewport();
    // Raster operations that instructions can express are recorded instead while they matter to
    // a redraw: clearviewport while named segments exist, putimage COPY_PUT into an open named
    // segment (not into segment 0, which a program may fill with sprites frame after frame).
    bool records_raster() const { return receiving_ != unnamed_segment || has_named_segments(); }
    bool receiving_named_segment() const { return receiving_ != unnamed_segment; }
    void set_active_page(int page);
    void set_visual_page(int page);
    void set_viewport(const Viewport& v);
    // Redraws the active page from the display file (after a named segment changed).
    void redraw();
    void changed() { ++changes_; }

    // ---- named segments ------------------------------------------------------------------------
    // Runs a segment operation on the display file (0, or -(1 + ErrorCode) when it throws) and
    // redraws the active page from the display file when asked.
    enum class Redraw : std::uint8_t { No, Yes };
    int segment_call(const std::function<void(DisplayFile&)>& operation, Redraw redraws);
    int create_segment(SegmentName name);

    // ---- presenting, time, input ---------------------------------------------------------------
    void present();
    // The presents of delay, kbhit, getch, ismouseclick and the steady refresh: none while
    // refreshing is off (WinBGIm's setrefreshingbgi(false); refreshallbgi presents).
    void present_automatically() {
        if (refreshing) {
            present();
        }
    }
    bool refreshing = true;
    std::uint64_t frames_presented() const { return frames_; }
    // WinBGIm's registermousehandler: a handler per event kind (WM_MOUSEMOVE … WM_MBUTTONDBLCLK),
    // called from pump() with the event's position.
    using MouseHandler = void (*)(int, int);
    std::array<MouseHandler, 10> mouse_handlers{};
    void present_if_due(); // the steady refresh between presents
    void after_draw() {
        if ((++draw_calls_ & 1023u) == 0) {
            present_if_due();
        }
    }
    std::uint64_t now_ms();
    void advance_ms(std::uint64_t ms); // headless: the virtual clock; window: sleeps, pumps
    int getch();
    int kbhit();
    void delay(unsigned ms);
    void pump(); // window events into the queues
    [[noreturn]] void end_run(int status, const std::string& notice);
    void write_output();
    InputQueue input;
    PointerState pointer;
    const Settings& settings() const { return settings_; }
    bool headless() const;
    // The headless mouse: the next scripted click shown pressed once, then released.
    PointerState mouse_state();

    DisplayFile file;

    // What page p looks like (its logical colours through the palette), flushed first.
    Framebuffer displayed_page(int p);

    void apply_attributes(DisplayFile& target, Attributes attributes) const;
    std::array<std::uint32_t, 16> display_colors() const;

private:
    void read_settings();
    bool has_named_segments() const;
    void display(const Framebuffer& logical, Framebuffer& out) const;
    void call_mouse_handlers();

    bool open_ = false;
    bool settings_read_ = false;
    Settings settings_;
    std::unique_ptr<Window> window_;
    std::array<Framebuffer, 2> pages_;
    std::array<std::optional<Framebuffer>, 2> base_; // what segment 0 held before a bake
    SegmentName receiving_ = unnamed_segment;
    std::size_t drawn_ = 0;
    PlaybackState playback_;
    DisplayFile scratch_file_;
    Framebuffer scratch_;
    Framebuffer shown_;
    std::uint64_t changes_ = 1;
    std::uint64_t presented_changes_ = 0;
    std::uint64_t frames_ = 0;
    std::uint64_t virtual_ms_ = 0;
    std::uint64_t start_ns_ = 0;
    std::uint64_t last_present_ns_ = 0;
    unsigned draw_calls_ = 0;
    bool mouse_pressed_shown_ = false;
    std::optional<Click> mouse_click_;
    bool output_written_ = false;
    bool calling_handlers_ = false;
};

// The one state of the process (never destroyed, so that exit handlers may use it).
State& state();

// Sets result to grNoInitGraph and returns false when graphics is not open.
bool require_open();

} // namespace df::bgi
