// Running an animation: in an SDL2 window (paced at the animation's fps, vsync), or headless
// (PNG frames written to a directory), chosen by RunOptions or by the command-line flags every
// example shares (--headless --frames N -o DIR).
#pragma once

#include <df/framebuffer.hpp>
#include <df/viewer/animation.hpp>
#include <df/viewer/controller.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace df::viewer {

enum class Mode : unsigned char { Window, Headless };

// After --frames N in a window: close, or keep showing frame N−1 until the user quits.
enum class AfterLastFrame : unsigned char { Quit, Hold };

// The exit status when no window can be opened (no display).
inline constexpr int exit_no_display = 3;

struct RunOptions {
    Mode mode = Mode::Window;
    // Headless: how many frames to write (none: one loop, or 1 for an animation without a
    // duration or a still picture). Window: stop after this many frames (none: run until quit).
    std::optional<std::int64_t> frames;
    std::string output_directory = "frames"; // headless: frame_0000.png, frame_0001.png …
    std::string screenshot_directory = ".";  // where `s` writes
    AfterLastFrame after_last_frame = AfterLastFrame::Quit;
    // The program's name in messages ("dfview", "clock" …).
    std::string program_name = "dfview";
    // Threads that draw each frame (0: the cores available).
    unsigned threads = 0;
    // Window: called after each picture is presented, with the frame index and the pixels read
    // back from the renderer (SDL_RenderReadPixels). For tests; reading back costs time.
    std::function<void(std::int64_t frame, const Framebuffer& shown)> on_present;
    // Window: called once with the window's native id (an X11 Window on X11) when it is open.
    std::function<void(std::uint64_t native_window)> on_open;
};

// The name of headless frame k in the output directory: frame_0000.png …
std::string frame_file_name(std::int64_t frame);

// Writes frames 0 … frames−1 as the window would show them (same size, same view, the
// overlays the animation starts with) into directory (created if needed); returns the paths.
// Throws df::PngError when a file cannot be written.
std::vector<std::string> write_frames(Controller& controller, std::int64_t frames,
                                      const std::string& directory);

// Plays the controller's animation in a resizable SDL2 window until the user quits (or
// options.frames have been shown). Returns 0, or exit_no_display after printing one line that
// names the headless command when no display can be opened.
int run_window(Controller& controller, const RunOptions& options);

// Headless or window, as options say. Errors (a display-file error thrown by update, a PNG
// that cannot be written) are printed as one line; the return value is the exit status.
int run(Animation animation, const RunOptions& options);

// The flags every example shares: --headless, --frames N, -o DIR, --hold, --screenshots DIR,
// and --help, which lists them with the viewer's controls and the animation's own.
// RunOptions to run with, or the exit status when the program should stop now (after --help,
// or a usage error, which is printed).
std::variant<RunOptions, int> parse_command_line(int argc, const char* const* argv,
                                                 const Animation& animation,
                                                 const std::string& description);

// parse_command_line, then run: the whole main() of an example.
int run(int argc, const char* const* argv, Animation animation, const std::string& description);

// The controls as text for --help: the viewer's, then the animation's own.
std::string controls_text(const Animation& animation);

} // namespace df::viewer
