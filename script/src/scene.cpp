// The script's executor (each command one call of the DisplayFile API), loading a Scene with
// all its diagnostics, and the Scene's frame sequence and timeline queries.
#include "program.hpp"

#include <df/error.hpp>
#include <df/script.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

namespace df {

namespace script_detail {
namespace {

// Plays commands into a display file and view. In Replay mode (the frame sequence of a scene
// that has loaded without error) the timeline commands are skipped: the scene holds them.
enum class Mode : std::uint8_t { Load, Replay };

struct KeyUse {
    SegmentName name = 0;
    Position position;
};

class Executor {
public:
    Executor(Mode mode, const ScriptLimits& limits)
        : file(limits.display_file), mode_(mode), limits_(limits) {}

    DisplayFile file;
    View view;
    Timeline timeline;
    std::vector<FrameMark> frames;
    double fps = 30.0;
    std::optional<double> duration;
    std::vector<KeyUse> keys;
    std::set<SegmentName> named; // every name a segment had at some point

    // Called at each `frame` command with the frame's index.
    std::function<void(std::size_t)> on_frame;

    void execute(const Command& c);
    const ScriptLimits& limits() const { return limits_; }

private:
    Mode mode_;
    ScriptLimits limits_;
    df::Ease ease_ = df::Ease::Linear;
    void check_keyframe_limit() const;

    // A create that failed while nothing was open: the close that ends it is expected and
    // silently matched, so that one error is not reported twice.
    bool phantom_open_ = false;
};

void Executor::check_keyframe_limit() const {
    if (keys.size() >= limits_.max_keyframes) {
        throw Error(ErrorCode::LimitExceeded,
                    fmt::format("more than {} keyframes (ScriptLimits::max_keyframes)",
                                limits_.max_keyframes));
    }
}

std::vector<Point> points(const std::vector<double>& n) {
    std::vector<Point> out;
    out.reserve(n.size() / 2);
    for (std::size_t i = 0; i + 1 < n.size(); i += 2) {
        out.push_back({n[i], n[i + 1]});
    }
    return out;
}

void Executor::execute(const Command& c) {
    using K = CommandKind;
    DisplayFile& f = file;
    const std::vector<double>& n = c.numbers;
    const auto on = [&](std::uint8_t choice) {
        return choice != 0;
    };
    switch (c.kind) {
    case K::Invalid:
        // Keep the segment structure of a line that did not parse, to spare follow-on errors.
        if (c.intended == K::Create && !f.open_segment()) {
            phantom_open_ = true;
        } else if (c.intended == K::Close) {
            if (f.open_segment()) {
                f.close_segment();
            }
            phantom_open_ = false;
        }
        return;
    case K::Header:
        return;
    case K::Size:
        view.width = static_cast<int>(c.name);
        view.height = static_cast<int>(c.other);
        return;
    case K::Background:
        view.background = c.color;
        return;
    case K::Window:
        view.window = Box{n[0], n[1], n[2], n[3]};
        return;
    case K::Viewport:
        view.viewport = Box{n[0], n[1], n[2], n[3]};
        return;
    case K::Clip:
        view.clipping = on(c.choice) ? Clipping::On : Clipping::Off;
        return;
    case K::Create:
        try {
            f.create_segment(c.name);
        } catch (const Error&) {
            if (!f.open_segment()) {
                phantom_open_ = true;
            }
            throw;
        }
        phantom_open_ = false;
        named.insert(c.name);
        return;
    case K::Close:
        if (phantom_open_ && !f.open_segment()) {
            phantom_open_ = false;
            return;
        }
        f.close_segment();
        return;
    case K::Delete:
        f.delete_segment(c.name);
        return;
    case K::Rename:
        f.rename_segment(c.name, c.other);
        named.insert(c.other);
        return;
    case K::Visible:
        f.set_visibility(c.name, on(c.choice) ? Visibility::Visible : Visibility::Invisible);
        return;
    case K::Highlight:
        f.set_highlighting(c.name, on(c.choice) ? Highlighting::On : Highlighting::Off);
        return;
    case K::Priority:
        f.set_priority(c.name, n[0]);
        return;
    case K::Detectable:
        f.set_detectability(c.name,
                            on(c.choice) ? Detectability::Detectable : Detectability::Undetectable);
        return;
    case K::Transform:
        f.set_transform(c.name, compose(c.ops));
        return;
    case K::NewFrame:
        f.new_frame();
        return;
    case K::Color:
        f.set_color(c.color);
        return;
    case K::LineStyle:
        f.set_line_style(static_cast<df::LineStyle>(c.choice),
                         static_cast<std::uint16_t>(c.pattern));
        return;
    case K::LineWidth:
        f.set_line_width(static_cast<std::uint32_t>(c.name));
        return;
    case K::Fill:
        f.set_fill(static_cast<FillStyle>(c.choice), c.color, c.pattern);
        return;
    case K::LineAlgo:
        f.set_line_algorithm(static_cast<LineAlgorithm>(c.choice));
        return;
    case K::TextSize:
        f.set_text_size(static_cast<std::uint32_t>(c.name));
        return;
    case K::TextDir:
        f.set_text_direction(static_cast<TextDirection>(c.choice));
        return;
    case K::Marker:
        f.set_marker(static_cast<MarkerType>(c.choice));
        return;
    case K::PickId:
        f.set_pick_id(static_cast<std::int32_t>(c.name));
        return;
    case K::Move:
        f.move({n[0], n[1]});
        return;
    case K::Line:
        f.line({n[0], n[1]});
        return;
    case K::Point:
        f.point({n[0], n[1]});
        return;
    case K::Polyline:
        f.polyline(points(n));
        return;
    case K::Polygon:
        f.polygon(points(n));
        return;
    case K::Rect:
        f.rect({n[0], n[1]}, {n[2], n[3]});
        return;
    case K::Bar:
        f.bar({n[0], n[1]}, {n[2], n[3]});
        return;
    case K::Circle:
        f.circle({n[0], n[1]}, n[2]);
        return;
    case K::FillCircle:
        f.fill_circle({n[0], n[1]}, n[2]);
        return;
    case K::Ellipse:
        f.ellipse({n[0], n[1]}, n[2], n[3]);
        return;
    case K::FillEllipse:
        f.fill_ellipse({n[0], n[1]}, n[2], n[3]);
        return;
    case K::Arc:
        f.arc({n[0], n[1]}, n[2], n[3], n[4]);
        return;
    case K::EllArc:
        f.elliptical_arc({n[0], n[1]}, n[2], n[3], n[4], n[5]);
        return;
    case K::PieSlice:
        f.pie_slice({n[0], n[1]}, n[2], n[3], n[4]);
        return;
    case K::Sector:
        f.sector({n[0], n[1]}, n[2], n[3], n[4], n[5]);
        return;
    case K::Bezier:
        f.bezier(points(n));
        return;
    case K::BSpline:
        f.bspline(static_cast<std::uint32_t>(c.name), points(n));
        return;
    case K::Hermite:
        f.hermite({n[0], n[1]}, {n[2], n[3]}, {n[4], n[5]}, {n[6], n[7]});
        return;
    case K::Text:
        f.text({n[0], n[1]}, c.text);
        return;
    case K::Mark:
        f.mark({n[0], n[1]});
        return;
    case K::FloodFill:
        f.flood_fill({n[0], n[1]});
        return;
    case K::BoundaryFill:
        f.boundary_fill({n[0], n[1]}, c.color);
        return;
    case K::Frame:
        if (frames.size() >= limits_.max_frames) {
            throw Error(
                ErrorCode::LimitExceeded,
                fmt::format("more than {} frames (ScriptLimits::max_frames)", limits_.max_frames));
        }
        frames.push_back(FrameMark{c.position.line, 0.0});
        if (on_frame) {
            on_frame(frames.size() - 1);
        }
        return;
    case K::Fps:
        fps = n[0];
        return;
    case K::Duration:
        duration = n[0];
        return;
    case K::Ease:
        ease_ = static_cast<df::Ease>(c.choice);
        return;
    case K::Key:
        if (mode_ == Mode::Load) {
            check_keyframe_limit();
            timeline.add_key(c.name, n[0], c.ops, ease_);
            keys.push_back({c.name, c.position});
        }
        return;
    case K::KeyVisible:
        if (mode_ == Mode::Load) {
            check_keyframe_limit();
            timeline.add_visibility(c.name, n[0],
                                    on(c.choice) ? Visibility::Visible : Visibility::Invisible);
            keys.push_back({c.name, c.position});
        }
        return;
    }
}

// Thrown by a frame callback to end a replay early.
struct StopReplay {};

// Replays the program, calling visit(index, executor) at each frame; stops after frame `last`.
template <class Visit>
void replay(const Program& program, std::size_t last, Visit&& visit) {
    Executor executor(Mode::Replay, program.limits);
    executor.on_frame = [&](std::size_t index) {
        visit(index, executor);
        if (index >= last) {
            throw StopReplay{};
        }
    };
    try {
        for (const Command& command : program.commands) {
            try {
                executor.execute(command);
            } catch (const Error&) {
                // Cannot happen for a script that loaded; a replay keeps going regardless.
            }
        }
    } catch (const StopReplay&) {
    }
}

void sort_and_limit(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
    if (diagnostics.size() > max_diagnostics) {
        Diagnostic last = diagnostics[max_diagnostics];
        diagnostics.resize(max_diagnostics);
        last.message =
            fmt::format("too many errors (only the first {} are shown)", max_diagnostics);
        diagnostics.push_back(std::move(last));
    }
}

} // namespace
} // namespace script_detail

using script_detail::Command;
using script_detail::CommandKind;
using script_detail::Executor;
using script_detail::Mode;

std::string Diagnostic::text() const {
    if (line <= 0) {
        return fmt::format("{}: error: {}", file, message);
    }
    return fmt::format("{}:{}:{}: error: {}", file, line, column, message);
}

namespace {

std::string too_large(const ScriptLimits& limits) {
    return fmt::format("the script is larger than {} bytes (ScriptLimits::max_bytes)",
                       limits.max_bytes);
}

std::string join_diagnostics(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics) {
        if (!out.empty()) {
            out += '\n';
        }
        out += d.text();
    }
    return out;
}

} // namespace

ScriptError::ScriptError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

std::optional<Scene> try_load_scene(std::string_view text, std::string_view file_name,
                                    std::vector<Diagnostic>& diagnostics,
                                    const ScriptLimits& limits) {
    diagnostics.clear();
    if (text.size() > limits.max_bytes) {
        diagnostics.push_back(Diagnostic{std::string(file_name), 0, 0, too_large(limits)});
        return std::nullopt;
    }
    auto program = std::make_shared<script_detail::Program>(
        script_detail::parse_program(text, file_name, diagnostics));
    program->limits = limits;
    const bool parse_errors = !diagnostics.empty();
    Executor executor(Mode::Load, limits);
    if (diagnostics.size() <= max_diagnostics) {
        for (const Command& command : program->commands) {
            try {
                executor.execute(command);
            } catch (const Error& error) {
                diagnostics.push_back(Diagnostic{program->file_name, command.position.line,
                                                 command.position.column, error.what()});
                if (diagnostics.size() > max_diagnostics) {
                    break;
                }
            }
        }
        // A keyframe names a segment that the script never had (skipped after parse errors,
        // where the segment may be on a line that did not parse).
        if (!parse_errors) {
            for (const script_detail::KeyUse& key : executor.keys) {
                if (!executor.named.contains(key.name)) {
                    diagnostics.push_back(Diagnostic{program->file_name, key.position.line,
                                                     key.position.column,
                                                     "Segment does not exist"});
                }
            }
        }
    }
    // A keyframed animation (without `frame` commands) plays duration · fps + 1 frames.
    if (diagnostics.empty() && executor.frames.empty() && !executor.keys.empty()) {
        const double duration =
            executor.duration ? *executor.duration : executor.timeline.end_time();
        const double frames = std::floor(duration * executor.fps + 1e-9) + 1;
        if (!(frames <= static_cast<double>(limits.max_frames))) {
            const script_detail::Position at = executor.keys.back().position;
            diagnostics.push_back(Diagnostic{
                program->file_name, at.line, at.column,
                fmt::format("the animation plays {} frames ({} s at {} fps), more than {} "
                            "(ScriptLimits::max_frames)",
                            frames, duration, executor.fps, limits.max_frames)});
        }
    }
    if (!diagnostics.empty()) {
        script_detail::sort_and_limit(diagnostics);
        return std::nullopt;
    }
    Scene scene;
    scene.file = std::move(executor.file);
    scene.view = executor.view;
    scene.timeline = std::move(executor.timeline);
    scene.frames = std::move(executor.frames);
    scene.fps = executor.fps;
    scene.duration_set = executor.duration;
    for (std::size_t i = 0; i < scene.frames.size(); ++i) {
        scene.frames[i].time = static_cast<double>(i) / scene.fps;
    }
    if (!scene.frames.empty()) {
        // Only a frame sequence needs the commands again.
        scene.program = std::move(program);
    }
    return scene;
}

Scene load_scene(std::string_view text, std::string_view file_name, const ScriptLimits& limits) {
    std::vector<Diagnostic> diagnostics;
    auto scene = try_load_scene(text, file_name, diagnostics, limits);
    if (!scene) {
        throw ScriptError(std::move(diagnostics));
    }
    return std::move(*scene);
}

Scene load_scene_file(const std::string& path, const ScriptLimits& limits) {
    std::string name = path == "-" ? std::string("<stdin>") : path;
    std::ifstream file;
    if (path != "-") {
        file.open(path, std::ios::binary);
        if (!file) {
            throw ScriptError(
                {Diagnostic{name, 0, 0, fmt::format("cannot open: {}", std::strerror(errno))}});
        }
    }
    std::istream& in = path == "-" ? std::cin : file;
    // Read at most one byte more than the limit, so that a 10 GB file costs nothing.
    std::string text;
    std::array<char, 1 << 16> chunk;
    while (in && text.size() <= limits.max_bytes) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) {
        throw ScriptError({Diagnostic{
            name, 0, 0, path == "-" ? "cannot read standard input" : "cannot read the file"}});
    }
    if (text.size() > limits.max_bytes) {
        throw ScriptError({Diagnostic{name, 0, 0, too_large(limits)}});
    }
    return load_scene(text, name, limits);
}

// ---- Scene ----------------------------------------------------------------------------------

double Scene::duration() const {
    if (duration_set) {
        return *duration_set;
    }
    double end = timeline.end_time();
    if (!frames.empty()) {
        end = std::max(end, frames.back().time);
    }
    return end;
}

std::size_t Scene::frame_count() const {
    if (!frames.empty()) {
        return frames.size();
    }
    if (!timeline.empty()) {
        // Frames at 0, 1/fps, … up to and including the duration (a little slack so that a
        // duration that is a whole number of frames keeps its last one despite rounding).
        const double frames_in = std::floor(duration() * fps + 1e-9);
        return static_cast<std::size_t>(std::min(frames_in, 1e7)) + 1;
    }
    return 1;
}

double Scene::frame_time(std::size_t index) const {
    if (!frames.empty()) {
        return frames[std::min(index, frames.size() - 1)].time;
    }
    return static_cast<double>(index) / fps;
}

DisplayFile Scene::state_at(double t) const {
    DisplayFile out;
    if (!frames.empty() && program) {
        const double position = std::floor(t * fps + 1e-9);
        const std::size_t index =
            position <= 0.0 ? 0
                            : static_cast<std::size_t>(
                                  std::min(position, static_cast<double>(frames.size() - 1)));
        script_detail::replay(*program, index, [&](std::size_t i, const Executor& executor) {
            if (i == index) {
                out = executor.file;
            }
        });
    } else {
        out = file;
    }
    timeline.apply(t, out);
    return out;
}

DisplayFile Scene::final_state() const {
    DisplayFile out = file;
    timeline.apply(duration(), out);
    return out;
}

void Scene::for_each_frame(const std::function<void(const FrameView&)>& visit) const {
    const std::size_t count = frame_count();
    if (!frames.empty() && program) {
        script_detail::replay(*program, count - 1, [&](std::size_t i, const Executor& executor) {
            const double t = frames[i].time;
            if (timeline.empty()) {
                visit(FrameView{i, count, t, executor.file, executor.view});
                return;
            }
            DisplayFile at = executor.file;
            timeline.apply(t, at);
            visit(FrameView{i, count, t, at, executor.view});
        });
        return;
    }
    if (timeline.empty()) {
        visit(FrameView{0, 1, 0.0, file, view});
        return;
    }
    DisplayFile at = file;
    for (std::size_t i = 0; i < count; ++i) {
        const double t = frame_time(i);
        timeline.apply(t, at);
        visit(FrameView{i, count, t, at, view});
    }
}

} // namespace df
