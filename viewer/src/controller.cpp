// Controller: actions → changes of playback, view, overlays and the display file; draw().
#include <df/viewer/controller.hpp>

#include "overlay.hpp"

#include <df/png.hpp>
#include <df/viewing.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace df::viewer {

namespace {

constexpr Color overlay_text_color = colors::white;
constexpr Color status_text_color = colors::yellow;

int positive_or(int value, int fallback) {
    return value > 0 ? value : fallback;
}

} // namespace

Controller::Controller(Animation animation, RenderOptions render)
    : animation_(std::move(animation)), renderer_(render), clock_(animation_.fps) {
    View& base = animation_.view;
    base.width = positive_or(base.width, 800);
    base.height = positive_or(base.height, 600);
    frame_.resize(base.width, base.height);
    if (animation_.duration && std::isfinite(*animation_.duration) && *animation_.duration > 0) {
        loop_frames_ = std::max<std::int64_t>(1, std::llround(*animation_.duration * clock_.fps()));
    }
    playback_ = animation_.update ? Playback::Playing : Playback::Paused;
    window_ = base.window_or_frame();
    viewport_ = base.viewport_or_frame();
    clipping_ = base.clipping;
    overlays_ = animation_.overlays;
}

void Controller::handle(const InputEvent& event) {
    using Type = InputEvent::Type;
    if (event.type != Type::Resize && event.type != Type::Quit && animation_.on_event) {
        const View shown = view();
        EventContext context{animation_.file, shown, device_to_world(event.position), time(),
                             frame_index_};
        if (animation_.on_event(event, context) == EventResult::Handled) {
            if (event.type == Type::MouseDown) {
                mapper_.cancel_press();
            }
            dirty_ = true;
            return;
        }
    }
    if (const auto action = mapper_.map(event)) {
        handle(*action);
    }
}

void Controller::handle(const Action& action) {
    std::visit([this](const auto& a) { apply(a); }, action);
}

void Controller::tick(Nanoseconds now) {
    now_ = now;
    if (message_expires_ && now >= message_until_) {
        message_.clear();
        message_expires_ = false;
        dirty_ = true;
    }
    if (playback_ != Playback::Playing) {
        return;
    }
    if (reanchor_) {
        clock_.anchor(now, frame_index_);
        reanchor_ = false;
        clock_frame_ = frame_index_;
    }
    const std::int64_t due = clock_.frame_due(now);
    if (due != clock_frame_) {
        // Frames are counted on the clock without wrapping, so a loop never disturbs pacing.
        clock_frame_ = due;
        const std::int64_t shown = wrapped(due);
        if (shown != frame_index_) {
            frame_index_ = shown;
            dirty_ = true;
        }
    }
}

std::optional<Nanoseconds> Controller::next_deadline() const {
    if (playback_ != Playback::Playing) {
        if (message_expires_) {
            return message_until_;
        }
        return std::nullopt;
    }
    if (reanchor_) {
        return now_;
    }
    Nanoseconds next = clock_.deadline(clock_frame_ + 1);
    if (message_expires_) {
        next = std::min(next, message_until_);
    }
    return next;
}

void Controller::presented(Nanoseconds now) {
    presents_.push_back(now);
    const Nanoseconds second = 1'000'000'000;
    const auto old = std::find_if(presents_.begin(), presents_.end(),
                                  [&](Nanoseconds t) { return now - t < second; });
    presents_.erase(presents_.begin(), old);
}

double Controller::presented_fps() const {
    if (presents_.size() < 2) {
        return 0.0;
    }
    const double span = static_cast<double>(presents_.back() - presents_.front()) * 1e-9;
    return span > 0.0 ? static_cast<double>(presents_.size() - 1) / span : 0.0;
}

std::int64_t Controller::wrapped(std::int64_t frame) const {
    if (loop_frames_) {
        const std::int64_t n = *loop_frames_;
        const std::int64_t r = frame % n;
        return r < 0 ? r + n : r;
    }
    return std::max<std::int64_t>(0, frame);
}

void Controller::seek(std::int64_t frame) {
    const std::int64_t shown = wrapped(frame);
    if (shown != frame_index_) {
        frame_index_ = shown;
        dirty_ = true;
    }
    reanchor_ = true;
}

bool Controller::needs_redraw() const {
    return dirty_ || applied_frame_ != frame_index_ ||
           animation_.file.revision() != drawn_revision_;
}

View Controller::view() const {
    View shown = animation_.view;
    shown.width = frame_.width();
    shown.height = frame_.height();
    shown.window = window_;
    shown.viewport = viewport_;
    shown.clipping = clipping_;
    return shown;
}

Point Controller::device_to_world(Point device) const {
    const auto map = window_to_viewport(window_, viewport_);
    if (!map) {
        return device;
    }
    const auto inverse = map->inverse();
    return inverse ? inverse->apply(device) : device;
}

void Controller::bring_file_to_frame() {
    DisplayFile& file = animation_.file;
    if (animation_.update && applied_frame_ != frame_index_) {
        animation_.update(file, time());
    }
    applied_frame_ = frame_index_;
    // The user's choices hold over whatever the update did (it may have rebuilt a segment).
    for (const auto& [name, visibility] : overrides_) {
        const auto row = file.segment(name);
        if (row && row->attributes.visibility != visibility) {
            file.set_visibility(name, visibility);
        }
    }
    if (picked_) {
        const auto row = file.segment(picked_->segment);
        if (!row) {
            picked_.reset();
        } else if (row->attributes.highlighting != Highlighting::On) {
            file.set_highlighting(picked_->segment, Highlighting::On);
        }
    }
}

const Framebuffer& Controller::draw() {
    const auto started = std::chrono::steady_clock::now();
    bring_file_to_frame();
    Framebuffer& back = frame_.back();
    back = renderer_.render_frame(animation_.file, view());

    if (overlays_.table) {
        const std::size_t rows =
            static_cast<std::size_t>(std::max(1, back.height() / overlay_line_height - 4));
        const auto lines = segment_table_lines(animation_.file, rows);
        draw_text_box(back, lines, Corner::TopLeft, overlay_text_color);
    }
    if (overlays_.stats) {
        std::vector<std::string> lines;
        const std::string loop = loop_frames_ ? fmt::format("/{}", *loop_frames_) : std::string{};
        lines.push_back(fmt::format("frame {}{}  t {:.2f} s  {}", frame_index_, loop, time(),
                                    playback_ == Playback::Playing ? "playing" : "paused"));
        lines.push_back(fmt::format("frame time {:.2f} ms  fps {:.1f} (target {:.4g})",
                                    draw_milliseconds_, presented_fps(), clock_.fps()));
        const RenderStats& stats = renderer_.last_stats();
        lines.push_back(fmt::format("{}x{}  clip {}  {} redraw, {} threads", back.width(),
                                    back.height(), clipping_ == Clipping::On ? "on" : "off",
                                    stats.full ? "full" : "incremental", stats.threads));
        if (!stats.full) {
            // What the incremental frame cost, and whether the display file's journal named
            // the changed segments (else every row was compared).
            lines.push_back(fmt::format(
                "damage {} rects, {} px, {} segments{}", stats.damaged_rects, stats.damaged_pixels,
                stats.segments_drawn, stats.from_journal ? ", from the journal" : ""));
        }
        draw_text_box(back, lines, Corner::TopRight, overlay_text_color);
    }
    if (overlays_.help) {
        std::vector<std::string> lines;
        lines.push_back("controls (? hides this)");
        for (const Control& control : viewer_controls()) {
            lines.push_back(fmt::format("{:>8}  {}", control.keys, control.effect));
        }
        for (const Control& control : animation_.controls) {
            lines.push_back(fmt::format("{:>8}  {}", control.keys, control.effect));
        }
        draw_text_box(back, lines, Corner::BottomLeft, overlay_text_color);
    }
    std::vector<std::string> status;
    if (picked_) {
        status.push_back(
            fmt::format("picked: segment {} (pick id {})", picked_->segment, picked_->pick_id));
    }
    if (!message_.empty()) {
        status.push_back(message_);
    }
    if (!status.empty()) {
        draw_text_box(back, status, Corner::BottomRight, status_text_color);
    }

    frame_.swap();
    dirty_ = false;
    drawn_revision_ = animation_.file.revision();
    draw_milliseconds_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    return frame_.front();
}

void Controller::say(std::string message) {
    message_ = std::move(message);
    message_until_ = now_ + message_lifetime;
    message_expires_ = true;
    dirty_ = true;
}

void Controller::apply(const action::TogglePause&) {
    if (!animation_.update) {
        say("a still picture: nothing to play");
        return;
    }
    playback_ = playback_ == Playback::Playing ? Playback::Paused : Playback::Playing;
    reanchor_ = true;
    dirty_ = true;
}

void Controller::apply(const action::StepForward&) {
    playback_ = Playback::Paused;
    seek(frame_index_ + 1);
}

void Controller::apply(const action::StepBack&) {
    playback_ = Playback::Paused;
    seek(frame_index_ - 1);
}

void Controller::apply(const action::Restart&) {
    seek(0);
}

void Controller::apply(const action::ToggleStats&) {
    overlays_.stats = !overlays_.stats;
    dirty_ = true;
}

void Controller::apply(const action::ToggleTable&) {
    overlays_.table = !overlays_.table;
    dirty_ = true;
}

void Controller::apply(const action::ToggleHelp&) {
    overlays_.help = !overlays_.help;
    dirty_ = true;
}

void Controller::apply(const action::ToggleVisibility& toggle) {
    const SegmentName name = toggle.segment;
    DisplayFile& file = animation_.file;
    const auto row = is_valid_name(name) ? file.segment(name) : std::nullopt;
    if (!row) {
        say(fmt::format("no segment {}", name));
        return;
    }
    if (const auto forced = overrides_.find(name); forced != overrides_.end()) {
        // Back to the animation's own visibility: what it was, then the frame again.
        overrides_.erase(forced);
        file.set_visibility(name, overridden_was_[name]);
        overridden_was_.erase(name);
        applied_frame_.reset();
        const auto now_row = file.segment(name);
        say(fmt::format(
            "segment {} {}", name,
            now_row && now_row->attributes.visibility == Visibility::Visible ? "shown" : "hidden"));
        return;
    }
    const Visibility was = row->attributes.visibility;
    const Visibility flipped =
        was == Visibility::Visible ? Visibility::Invisible : Visibility::Visible;
    overridden_was_[name] = was;
    overrides_[name] = flipped;
    file.set_visibility(name, flipped);
    say(fmt::format("segment {} {}", name, flipped == Visibility::Visible ? "shown" : "hidden"));
}

void Controller::unpick() {
    if (picked_) {
        if (animation_.file.contains(picked_->segment)) {
            animation_.file.set_highlighting(picked_->segment, picked_was_);
        }
        picked_.reset();
        dirty_ = true;
    }
}

void Controller::apply(const action::Pick& pick_at) {
    bring_file_to_frame();
    const auto hit = pick(animation_.file, view(), pick_at.at, pick_aperture);
    if (picked_ && hit && picked_->segment == hit->segment) {
        picked_ = hit;
        dirty_ = true;
        return;
    }
    unpick();
    if (!hit) {
        say("nothing to pick there");
        return;
    }
    const auto row = animation_.file.segment(hit->segment);
    picked_was_ = row ? row->attributes.highlighting : Highlighting::Off;
    picked_ = hit;
    animation_.file.set_highlighting(hit->segment, Highlighting::On);
    dirty_ = true;
}

void Controller::apply(const action::Zoom& zoom) {
    if (!(zoom.factor > 0.0) || !std::isfinite(zoom.factor)) {
        return;
    }
    const Point q = device_to_world(zoom.at);
    Box zoomed{q.x + (window_.xmin - q.x) / zoom.factor, q.y + (window_.ymin - q.y) / zoom.factor,
               q.x + (window_.xmax - q.x) / zoom.factor, q.y + (window_.ymax - q.y) / zoom.factor};
    // A window must keep a usable size either way.
    const double width = std::abs(zoomed.xmax - zoomed.xmin);
    const double height = std::abs(zoomed.ymax - zoomed.ymin);
    if (!(width > 1e-9 && height > 1e-9 && width < 1e12 && height < 1e12) ||
        !window_to_viewport(zoomed, viewport_)) {
        return;
    }
    window_ = zoomed;
    dirty_ = true;
}

void Controller::apply(const action::Pan& pan) {
    const double viewport_width = viewport_.xmax - viewport_.xmin;
    const double viewport_height = viewport_.ymax - viewport_.ymin;
    if (viewport_width == 0.0 || viewport_height == 0.0) {
        return;
    }
    const double dx = pan.delta.x * (window_.xmax - window_.xmin) / viewport_width;
    const double dy = pan.delta.y * (window_.ymax - window_.ymin) / viewport_height;
    if (!std::isfinite(dx) || !std::isfinite(dy)) {
        return;
    }
    window_ = {window_.xmin - dx, window_.ymin - dy, window_.xmax - dx, window_.ymax - dy};
    dirty_ = true;
}

void Controller::apply(const action::ResetView&) {
    window_ = animation_.view.window_or_frame();
    dirty_ = true;
}

void Controller::apply(const action::ToggleClipping&) {
    clipping_ = clipping_ == Clipping::On ? Clipping::Off : Clipping::On;
    say(clipping_ == Clipping::On ? "clipping on" : "clipping off");
}

void Controller::apply(const action::Screenshot&) {
    namespace fs = std::filesystem;
    std::error_code error;
    fs::create_directories(screenshot_directory_, error);
    for (int n = 1; n < 100000; ++n) {
        const fs::path path = fs::path(screenshot_directory_) / fmt::format("dfview-{:04}.png", n);
        if (fs::exists(path, error)) {
            continue;
        }
        try {
            write_png(path.string(), frame_.front());
            last_screenshot_ = path.string();
            say("wrote " + path.string());
        } catch (const PngError& failure) {
            say(std::string("screenshot failed: ") + failure.what());
        }
        return;
    }
    say("screenshot failed: no free file name");
}

void Controller::apply(const action::Quit&) {
    quit_ = true;
}

void Controller::apply(const action::Resize& resize) {
    if (resize.width <= 0 || resize.height <= 0) {
        return;
    }
    if (resize.width == frame_.width() && resize.height == frame_.height()) {
        return;
    }
    frame_.resize(resize.width, resize.height);
    fit_viewport();
    dirty_ = true;
}

void Controller::fit_viewport() {
    // The scene's viewport scaled uniformly to the new frame and centred: the picture keeps its
    // aspect ratio, and the bands beside it show the background.
    const View& base = animation_.view;
    const Box scene = base.viewport_or_frame();
    const double w0 = base.width;
    const double h0 = base.height;
    const double w = frame_.width();
    const double h = frame_.height();
    const double s = std::min(w / w0, h / h0);
    const double ox = (w - s * w0) / 2.0;
    const double oy = (h - s * h0) / 2.0;
    viewport_ = {ox + s * scene.xmin, oy + s * scene.ymin, ox + s * scene.xmax,
                 oy + s * scene.ymax};
}

} // namespace df::viewer
