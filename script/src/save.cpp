// Saving a display file and view as a script that loads back equal, and the atomic file write
// (temporary file, fsync, rename, fsync of the folder) behind injectable file-system steps.
#include "program.hpp"

#include <df/names.hpp>
#include <df/print.hpp>
#include <df/script.hpp>

#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace df {

namespace {

bool valid_utf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = script_detail::utf8_sequence(s, i);
        if (n == 0) {
            return false;
        }
        i += n;
    }
    return true;
}

// quote_text, but with the bytes of invalid UTF-8 written as \xHH too, so that any byte string
// survives a script (which must be valid UTF-8).
std::string quote_any_text(std::string_view text) {
    if (valid_utf8(text)) {
        return quote_text(text);
    }
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = script_detail::utf8_sequence(text, i);
        if (n == 0 || n == 1) {
            const std::string one = quote_text(text.substr(i, 1));
            if (n == 0) {
                out += fmt::format("\\x{:02x}", static_cast<unsigned char>(text[i]));
            } else {
                out += one.substr(1, one.size() - 2);
            }
            ++i;
            continue;
        }
        out += text.substr(i, n);
        i += n;
    }
    out += '"';
    return out;
}

void write_instructions(std::string& out, const DisplayFile& file, const Segment& row) {
    const SegmentView view = file.view(row);
    for (const Instruction& instruction : view.instructions) {
        out += opcode_name(instruction);
        out += ' ';
        if (const auto* text = std::get_if<op::Text>(&instruction)) {
            out += format_number(text->at.x) + " " + format_number(text->at.y) + " " +
                   quote_any_text(view.chars(text->chars));
        } else {
            out += format_operands(view, instruction);
        }
        out += '\n';
    }
}

// The segment attributes that differ from a new segment's.
void write_attributes(std::string& out, const Segment& row) {
    const SegmentAttributes& a = row.attributes;
    const SegmentAttributes defaults;
    if (a.visibility != defaults.visibility) {
        out += fmt::format("visible {} {}\n", row.name,
                           a.visibility == Visibility::Visible ? "on" : "off");
    }
    if (a.highlighting != defaults.highlighting) {
        out += fmt::format("highlight {} {}\n", row.name,
                           a.highlighting == Highlighting::On ? "on" : "off");
    }
    if (a.priority != defaults.priority) {
        out += fmt::format("priority {} {}\n", row.name, format_number(a.priority));
    }
    if (a.detectability != defaults.detectability) {
        out += fmt::format("detectable {} {}\n", row.name,
                           a.detectability == Detectability::Detectable ? "on" : "off");
    }
    if (!(a.transform == defaults.transform)) {
        const Transform2D& t = a.transform;
        // One matrix op: the loader builds exactly this matrix (no composition with identity).
        out += fmt::format("transform {} matrix {} {} {} {} {} {}\n", row.name,
                           format_number(t.a()), format_number(t.b()), format_number(t.c()),
                           format_number(t.d()), format_number(t.e()), format_number(t.f()));
    }
}

std::string box_text(const Box& box) {
    return fmt::format("{} {} {} {}", format_number(box.xmin), format_number(box.ymin),
                       format_number(box.xmax), format_number(box.ymax));
}

[[noreturn]] void throw_errno(const std::string& what) {
    throw std::system_error(errno, std::generic_category(), what);
}

class PosixFileSystem final : public FileSystem {
public:
    int create_new(const std::string& path) override {
        int descriptor = -1;
        do {
            descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        } while (descriptor < 0 && errno == EINTR);
        if (descriptor < 0) {
            throw_errno("cannot create " + path);
        }
        return descriptor;
    }
    void write(int descriptor, std::string_view data) override {
        while (!data.empty()) {
            const ssize_t written = ::write(descriptor, data.data(), data.size());
            if (written < 0) {
                if (errno == EINTR) {
                    continue;
                }
                throw_errno("cannot write");
            }
            data.remove_prefix(static_cast<std::size_t>(written));
        }
    }
    void sync(int descriptor) override {
        if (::fsync(descriptor) != 0) {
            throw_errno("cannot sync");
        }
    }
    void close(int descriptor) override {
        if (::close(descriptor) != 0) {
            throw_errno("cannot close");
        }
    }
    void rename(const std::string& from, const std::string& to) override {
        if (::rename(from.c_str(), to.c_str()) != 0) {
            throw_errno("cannot rename " + from + " to " + to);
        }
    }
    void remove(const std::string& path) override { ::unlink(path.c_str()); }
    void sync_directory(const std::string& directory) override {
        const int descriptor = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (descriptor < 0) {
            throw_errno("cannot open the folder " + directory);
        }
        const int result = ::fsync(descriptor);
        const int error = errno;
        ::close(descriptor);
        if (result != 0) {
            errno = error;
            throw_errno("cannot sync the folder " + directory);
        }
    }
};

} // namespace

std::string save_scene(const DisplayFile& file, const View& view) {
    std::string out = "dfs 1\n";
    out += fmt::format("size {} {}\n", view.width, view.height);
    out += fmt::format("background {}\n", color_name(view.background));
    if (view.window) {
        out += "window " + box_text(*view.window) + "\n";
    }
    if (view.viewport) {
        out += "viewport " + box_text(*view.viewport) + "\n";
    }
    if (view.clipping == Clipping::Off) {
        out += "clip off\n";
    }
    const std::optional<SegmentName> open = file.open_segment();
    for (const Segment& row : file.segments()) {
        if (row.name == unnamed_segment || row.name == open) {
            continue;
        }
        out += fmt::format("\ncreate {}\n", row.name);
        write_instructions(out, file, row);
        out += "close\n";
        write_attributes(out, row);
    }
    // Segment 0 after every close (a close clears it), and before the open segment: with a
    // segment open, segment 0 holds what was recorded before that create.
    if (const auto zero = file.segment(unnamed_segment); zero && zero->size > 0) {
        out += "\n# the unnamed segment 0\n";
        write_instructions(out, file, *zero);
    }
    if (open) {
        const Segment row = *file.segment(*open);
        out += fmt::format("\n# segment {} is left open\ncreate {}\n", row.name, row.name);
        write_instructions(out, file, row);
        write_attributes(out, row);
    }
    return out;
}

std::string save_scene(const Scene& scene) {
    std::string out = save_scene(scene.file, scene.view);
    std::string animation;
    if (scene.fps != 30.0) {
        animation += fmt::format("fps {}\n", format_number(scene.fps));
    }
    // The duration of a frame sequence with keyframes is its frames' too; without the frames
    // it is written out so that the final state is the same.
    if (scene.duration_set || (!scene.frames.empty() && !scene.timeline.empty())) {
        animation += fmt::format("duration {}\n", format_number(scene.duration()));
    }
    Ease ease = Ease::Linear;
    for (const auto& [name, track] : scene.timeline.transform_tracks()) {
        if (!scene.file.contains(name)) {
            continue; // the loader would reject a key of a segment the script never has
        }
        for (const Keyframe& key : track.keys()) {
            if (key.ease != ease) {
                ease = key.ease;
                animation += fmt::format("ease {}\n", ease_name(ease));
            }
            animation +=
                fmt::format("key {} {} {}\n", name, format_number(key.time), format_ops(key.ops));
        }
    }
    for (const auto& [name, track] : scene.timeline.visibility_tracks()) {
        if (!scene.file.contains(name)) {
            continue;
        }
        for (const VisibilitySwitch& s : track.switches()) {
            animation += fmt::format("keyvisible {} {} {}\n", name, format_number(s.time),
                                     s.visibility == Visibility::Visible ? "on" : "off");
        }
    }
    if (!animation.empty()) {
        out += "\n# animation\n" + animation;
    }
    return out;
}

std::string FileSystem::resolve_links(const std::string& path) {
    // Linux's limit (MAXSYMLINKS) too: a longer chain is almost surely a loop.
    constexpr int max_links = 40;
    std::string current = path;
    for (int links = 0;; ++links) {
        struct stat status {};
        if (::lstat(current.c_str(), &status) != 0 || !S_ISLNK(status.st_mode)) {
            return current; // not there (then it is created) or not a link
        }
        if (links == max_links) {
            throw std::system_error(ELOOP, std::generic_category(),
                                    "too many symbolic links: " + path);
        }
        std::vector<char> buffer(256);
        ssize_t length = 0;
        while ((length = ::readlink(current.c_str(), buffer.data(), buffer.size())) >= 0 &&
               static_cast<std::size_t>(length) == buffer.size()) {
            buffer.resize(buffer.size() * 2); // possibly cut short: read again
        }
        if (length < 0) {
            throw_errno("cannot read the symbolic link " + current);
        }
        std::string target(buffer.data(), static_cast<std::size_t>(length));
        const std::size_t slash = current.rfind('/');
        if (!target.empty() && target.front() != '/' && slash != std::string::npos) {
            target = current.substr(0, slash + 1) + target;
        }
        current = target;
    }
}

std::optional<unsigned> FileSystem::mode_of(const std::string& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0) {
        return std::nullopt;
    }
    return static_cast<unsigned>(status.st_mode) & 07777u;
}

void FileSystem::set_mode(int descriptor, unsigned mode) {
    if (::fchmod(descriptor, static_cast<mode_t>(mode)) != 0) {
        throw_errno("cannot set the permissions");
    }
}

FileSystem& posix_file_system() {
    static PosixFileSystem instance;
    return instance;
}

void write_file_atomically(const std::string& link_or_path, std::string_view contents,
                           FileSystem& file_system) {
    // A link is written through: replacing the link itself would cut it from its target.
    const std::string path = file_system.resolve_links(link_or_path);
    const std::optional<unsigned> mode = file_system.mode_of(path);
    const std::size_t slash = path.rfind('/');
    const std::string directory =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    static std::atomic<unsigned> counter{0};
    std::string temporary;
    int descriptor = -1;
    // A fresh name in the same folder (so the rename stays on one file system); a name taken by
    // another writer is skipped.
    for (int attempt = 0;; ++attempt) {
        temporary = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
                    fmt::format(".{}.tmp-{}-{}", base, ::getpid(), counter++);
        try {
            descriptor = file_system.create_new(temporary);
            break;
        } catch (const std::system_error& error) {
            if (error.code() != std::errc::file_exists || attempt >= 100) {
                throw;
            }
        }
    }
    try {
        // Before the contents go in, so that a private file is never readable by others.
        if (mode) {
            file_system.set_mode(descriptor, *mode);
        }
        file_system.write(descriptor, contents);
        file_system.sync(descriptor);
    } catch (...) {
        try {
            file_system.close(descriptor);
        } catch (...) {
        }
        file_system.remove(temporary);
        throw;
    }
    try {
        file_system.close(descriptor);
        file_system.rename(temporary, path);
    } catch (...) {
        file_system.remove(temporary);
        throw;
    }
    file_system.sync_directory(directory);
}

void save_scene_file(const std::string& path, const DisplayFile& file, const View& view,
                     FileSystem& file_system) {
    write_file_atomically(path, save_scene(file, view), file_system);
}

} // namespace df
