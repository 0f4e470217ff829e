// Controller: the viewer without SDL. It owns the animation and the double-buffered frame,
// turns input events into actions and actions into changes of the display file (visibility,
// highlighting), of the view (zoom, pan, size, clipping) and of playback, and draws each
// picture: bring the display file to the frame's time, render, draw the overlays into the back
// buffer, swap. The SDL shell and the headless writer both go through draw(), so a window
// and a PNG file show the very same pixels.
#pragma once

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>
#include <df/renderer.hpp>
#include <df/view.hpp>
#include <df/viewer/actions.hpp>
#include <df/viewer/animation.hpp>
#include <df/viewer/clock.hpp>
#include <df/viewer/input.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace df::viewer {

// How far (in device pixels) from the pointer a primitive may be and still be picked.
inline constexpr double pick_aperture = 4.0;

// How long a status message stays up, in nanoseconds of the shell's clock.
inline constexpr Nanoseconds message_lifetime = 3'000'000'000;

enum class Playback : unsigned char { Paused, Playing };

class Controller {
public:
    // Playback starts at frame 0, playing when the animation has an update callback. The
    // frame has the scene's size (view.width x view.height). The display file is drawn by a
    // df::Renderer with these options (threads; incremental redraw).
    explicit Controller(Animation animation, RenderOptions render = {});

    // The program's handler gets the event first; unless it took it, the event is mapped to
    // one of the viewer's actions.
    void handle(const InputEvent& event);
    void handle(const Action& action);

    // The shell's clock. While playing, the frame shown follows it (late frames are skipped,
    // never accumulated). Also expires status messages.
    void tick(Nanoseconds now);
    // When the next frame is due, while playing; none when paused or for a still picture.
    std::optional<Nanoseconds> next_deadline() const;
    // The shell showed a picture at `now` (for the fps figure of the stats overlay).
    void presented(Nanoseconds now);

    // Shows frame `frame` (wrapped into one loop when the animation has a duration; clamped at
    // 0 otherwise). Playback goes on from there.
    void seek(std::int64_t frame);

    // Something changed since the last draw(): the frame, the view, an overlay, the file.
    bool needs_redraw() const;
    // Draws the current picture into the back buffer, swaps, and returns the front buffer.
    const Framebuffer& draw();
    const Frame& frame() const { return frame_; }

    const Animation& animation() const { return animation_; }
    DisplayFile& file() { return animation_.file; }
    const DisplayFile& file() const { return animation_.file; }
    // The view the picture is drawn with: the frame's size, the window after zoom and pan, the
    // scene's viewport scaled to the frame (aspect ratio kept), the clipping switch.
    View view() const;
    // World coordinates of a device point under view().
    Point device_to_world(Point device) const;

    Playback playback() const { return playback_; }
    std::int64_t frame_index() const { return frame_index_; }
    // Frames in one loop; none when the animation has no duration.
    std::optional<std::int64_t> loop_frames() const { return loop_frames_; }
    double time() const { return static_cast<double>(frame_index_) / clock_.fps(); }
    bool quit_requested() const { return quit_; }
    const Overlays& overlays() const { return overlays_; }
    Clipping clipping() const { return clipping_; }
    std::optional<PickResult> picked() const { return picked_; }
    // What the last picture cost the renderer (full or incremental, pixels, threads).
    const RenderStats& render_stats() const { return renderer_.last_stats(); }
    // The current status message ("picked segment 3 …", "wrote dfview-0001.png"), or empty.
    const std::string& message() const { return message_; }
    // Segments whose visibility the user forced with 1 … 9, and to what.
    const std::map<SegmentName, Visibility>& visibility_overrides() const { return overrides_; }
    // How long the last draw() took, in milliseconds, and the presented frames per second.
    double draw_milliseconds() const { return draw_milliseconds_; }
    double presented_fps() const;

    // Where `s` writes screenshots (dfview-0001.png, dfview-0002.png … never overwriting).
    void set_screenshot_directory(std::string directory) {
        screenshot_directory_ = std::move(directory);
    }
    // The path of the last screenshot written, if any.
    const std::optional<std::string>& last_screenshot() const { return last_screenshot_; }

private:
    void apply(const action::TogglePause&);
    void apply(const action::StepForward&);
    void apply(const action::StepBack&);
    void apply(const action::Restart&);
    void apply(const action::ToggleStats&);
    void apply(const action::ToggleTable&);
    void apply(const action::ToggleHelp&);
    void apply(const action::ToggleVisibility&);
    void apply(const action::Pick&);
    void apply(const action::Zoom&);
    void apply(const action::Pan&);
    void apply(const action::ResetView&);
    void apply(const action::ToggleClipping&);
    void apply(const action::Screenshot&);
    void apply(const action::Quit&);
    void apply(const action::Resize&);

    void say(std::string message);
    void unpick();
    void bring_file_to_frame();
    void fit_viewport();
    std::int64_t wrapped(std::int64_t frame) const;

    Animation animation_;
    // Draws the display file (on several threads; incrementally when few segments changed) into
    // its own double buffer; the picture is then copied into frame_'s back buffer, where the
    // overlays go, so that they never disturb the renderer's damage tracking.
    Renderer renderer_;
    Frame frame_;
    InputMapper mapper_;
    FrameClock clock_;
    std::optional<std::int64_t> loop_frames_;

    Playback playback_ = Playback::Paused;
    std::int64_t frame_index_ = 0;
    std::optional<std::int64_t> applied_frame_; // the frame the file was last updated to
    bool reanchor_ = true;                      // the clock restarts at the next tick
    std::int64_t clock_frame_ = 0;              // the clock's frame, not wrapped into a loop
    Nanoseconds now_ = 0;

    Box window_;   // world window after zoom and pan
    Box viewport_; // device viewport in the current frame
    Clipping clipping_ = Clipping::On;
    Overlays overlays_;

    std::optional<PickResult> picked_;
    Highlighting picked_was_ = Highlighting::Off; // its highlighting before it was picked
    std::map<SegmentName, Visibility> overrides_;
    std::map<SegmentName, Visibility> overridden_was_;

    std::string message_;
    Nanoseconds message_until_ = 0;
    bool message_expires_ = false;

    bool dirty_ = true;
    std::uint64_t drawn_revision_ = 0;
    double draw_milliseconds_ = 0.0;
    std::vector<Nanoseconds> presents_; // the last second's presentation times

    std::string screenshot_directory_ = ".";
    std::optional<std::string> last_screenshot_;
    bool quit_ = false;
};

} // namespace df::viewer
