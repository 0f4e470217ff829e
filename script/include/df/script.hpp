// The `.dfs` display-file script (../../shared/spec/dfs.md): loading a script into a Scene (a
// display file, its view, the frame sequence and the keyframe timeline) with every error
// reported as FILE:LINE:COL, saving a display file and view as a script that loads back equal,
// and saving a file atomically.
#pragma once

#include <df/display_file.hpp>
#include <df/keyframes.hpp>
#include <df/view.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace df {

// One error of a script, at a 1-based line and column (columns count UTF-8 code points).
struct Diagnostic {
    std::string file;
    int line = 0;
    int column = 0;
    std::string message;

    // "FILE:LINE:COL: error: MESSAGE"
    std::string text() const;
    friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

// At most this many errors are reported; then one more, "too many errors", and loading stops.
inline constexpr std::size_t max_diagnostics = 20;

// A script with errors: every diagnostic, in line order. what() is their text, one a line.
class ScriptError : public std::runtime_error {
public:
    explicit ScriptError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

// Where a `frame` command stood, and when its frame is shown (index / fps).
struct FrameMark {
    int line = 0;
    double time = 0.0;
    friend bool operator==(const FrameMark&, const FrameMark&) = default;
};

// One frame of a scene's frame sequence, handed to Scene::for_each_frame. The references are
// valid during the call only.
struct FrameView {
    std::size_t index = 0;
    std::size_t count = 0;
    double time = 0.0;
    const DisplayFile& file;
    const View& view;
};

namespace script_detail {
struct Program; // the parsed commands, kept to replay the frame sequence
}

// What a script produces. `file` and `view` are the state at the end of the script (after its
// deletes and renames, before any keyframe is applied); the frame sequence is replayed from the
// parsed script when asked for rather than kept as copies.
struct Scene {
    DisplayFile file;
    View view;
    Timeline timeline;
    std::vector<FrameMark> frames; // one per `frame` command
    double fps = 30.0;
    std::optional<double> duration_set; // from a `duration` command
    std::shared_ptr<const script_detail::Program> program;

    // `duration` if given, else the later of the last keyframe and the last frame's time.
    double duration() const;
    // Frames or keyframes.
    bool animated() const { return !frames.empty() || !timeline.empty(); }
    // The `frame` commands if there are any; else, with keyframes, one frame every 1/fps from 0
    // up to and including the duration; else 1 (the final state).
    std::size_t frame_count() const;
    double frame_time(std::size_t index) const;
    // The display file shown at time t: with `frame` commands the frame at index floor(t·fps)
    // (clamped), else the final display file; the timeline applied at t in both cases.
    DisplayFile state_at(double t) const;
    // The end of the animation: the display file with the timeline applied at duration().
    DisplayFile final_state() const;
    // Calls visit with each of the frame_count() frames in order, in one pass over the script.
    void for_each_frame(const std::function<void(const FrameView&)>& visit) const;
};

// The resources a script may ask for. Passing one is an error of the script (a diagnostic),
// not an out-of-memory kill or a hang; raise them for big scenes. Parsing keeps every command,
// so a script costs up to about 20 times its size in memory.
constexpr Limits script_display_file_limits() {
    Limits limits;
    limits.max_segments = std::size_t{1} << 16;
    return limits;
}

struct ScriptLimits {
    std::size_t max_bytes = std::size_t{16} << 20;    // the script's text (16 MiB)
    std::size_t max_keyframes = std::size_t{1} << 16; // `key` and `keyvisible` commands
    // `frame` commands, or the frames a keyframed animation plays (duration · fps + 1): what
    // dfrender writes. 100000 frames is 55 minutes at 30 fps.
    std::size_t max_frames = 100000;
    // The scene's display file: instructions, vertices, text, widths, segments. Scripts get
    // fewer segments than programs (65536, not 2^20): a script of create/delete lines costs
    // O(segments) per delete, and this keeps the worst 16 MiB script to seconds, not hours.
    Limits display_file = script_display_file_limits();
};

// Parses and runs a script into a fresh scene. Throws ScriptError with every diagnostic (and
// nothing is produced) if the script has any error. file_name is used in the diagnostics only.
Scene load_scene(std::string_view text, std::string_view file_name = "<script>",
                 const ScriptLimits& limits = {});

// The same without the exception: the scene, or nothing with the diagnostics filled in.
std::optional<Scene> try_load_scene(std::string_view text, std::string_view file_name,
                                    std::vector<Diagnostic>& diagnostics,
                                    const ScriptLimits& limits = {});

// Reads and loads a file ("-" is standard input, named "<stdin>"). A file that cannot be read,
// or is larger than limits.max_bytes (checked before it is read), is reported as a ScriptError
// with one diagnostic at line 0.
Scene load_scene_file(const std::string& path, const ScriptLimits& limits = {});

// The display file and view as a script: the view (size, background, window, viewport, clip),
// then every named segment in store order (create, its instructions, close, its attributes
// that differ from the defaults, the transformation as an exact matrix), then segment 0's
// instructions, then the open segment if one is (left open). Loading it gives an equal
// DisplayFile and View.
std::string save_scene(const DisplayFile& file, const View& view);

// save_scene of the final display file and view, followed by fps, duration and the keyframes
// (the frame sequence is not kept: what is saved is the state at the end of the script).
std::string save_scene(const Scene& scene);

// The steps of an atomic save, injectable so that tests can make each one fail. Each throws
// std::system_error on failure.
class FileSystem {
public:
    virtual ~FileSystem() = default;
    // Creates a new file that does not exist yet (O_CREAT | O_EXCL); returns its descriptor.
    virtual int create_new(const std::string& path) = 0;
    virtual void write(int descriptor, std::string_view data) = 0;
    virtual void sync(int descriptor) = 0;
    virtual void close(int descriptor) = 0;
    virtual void rename(const std::string& from, const std::string& to) = 0;
    virtual void remove(const std::string& path) = 0; // never throws
    virtual void sync_directory(const std::string& directory) = 0;
    // The file a save of `path` replaces: path itself, or, when it is a symbolic link, the
    // file it finally points to (a relative link read from the link's folder; at most 40
    // links). A dangling link gives the missing target, which the save then creates.
    // The defaults of these three are POSIX (lstat, readlink, stat, fchmod).
    virtual std::string resolve_links(const std::string& path);
    // The permission bits (07777) of an existing file, or nothing when there is none.
    virtual std::optional<unsigned> mode_of(const std::string& path);
    virtual void set_mode(int descriptor, unsigned mode);
};

// The POSIX implementation (open, write, fsync, close, rename, unlink).
FileSystem& posix_file_system();

// Writes contents to a new temporary file in path's folder, fsyncs it, renames it over path
// and fsyncs the folder. If any step before the rename fails, path is left as it was, the
// temporary is removed, and the error is thrown (std::system_error). A failure to sync the
// folder after the rename is thrown too, with the new file already in place.
// A symbolic link is written through: the file it points to is replaced (the temporary is made
// next to that file) and the link stays. The replaced file's permission bits are kept (set on
// the temporary before anything is written to it); a new file gets 0666 less the umask. The
// owner is not kept (only root could): the new file belongs to the writer.
void write_file_atomically(const std::string& path, std::string_view contents,
                           FileSystem& file_system = posix_file_system());

// write_file_atomically(path, save_scene(file, view)).
void save_scene_file(const std::string& path, const DisplayFile& file, const View& view,
                     FileSystem& file_system = posix_file_system());

} // namespace df
