// dfbgi: compiles, links and runs Borland BGI lab programs as they are (DOS leftovers and all),
// runs them headless with scripted input, and grades a folder of them into a contact sheet.
#include "dfbgi_source.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>
#include <df/png.hpp>
#include <df/view.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using df::dfbgi::Language;

namespace {

// ---- the toolchain: where graphics.h, the shims and the libraries are --------------------------

struct Toolchain {
    std::vector<std::string> include_dirs;
    std::string prelude;
    std::vector<std::string> link_arguments; // after the objects: libraries and link flags
    fs::path config_file;
};

class DriverError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::optional<std::string> read_whole_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::ostringstream content;
    content << in.rdbuf();
    return content.str();
}

fs::path executable_directory() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::current_path() : self.parent_path();
}

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
    std::size_t at = 0;
    while ((at = text.find(from, at)) != std::string::npos) {
        text.replace(at, from.size(), to);
        at += to.size();
    }
    return text;
}

// The configuration: DFBGI_CONFIG, else dfbgi.conf beside the executable (a build tree), else
// ../share/dfbgi/dfbgi.conf (an install prefix; @PREFIX@ in it is that prefix).
Toolchain load_toolchain() {
    std::vector<fs::path> candidates;
    if (const char* configured = std::getenv("DFBGI_CONFIG"); configured != nullptr) {
        candidates.emplace_back(configured);
    }
    const fs::path here = executable_directory();
    candidates.push_back(here / "dfbgi.conf");
    candidates.push_back(here.parent_path() / "share" / "dfbgi" / "dfbgi.conf");
    for (const fs::path& candidate : candidates) {
        const auto text = read_whole_file(candidate);
        if (!text) {
            continue;
        }
        Toolchain toolchain;
        toolchain.config_file = candidate;
        const std::string prefix = here.parent_path().string();
        std::string link_record;
        std::string build_dir;
        std::string library_dir;
        std::istringstream lines(*text);
        std::string line;
        while (std::getline(lines, line)) {
            const std::size_t space = line.find(' ');
            if (line.empty() || line[0] == '#' || space == std::string::npos) {
                continue;
            }
            const std::string key = line.substr(0, space);
            const std::string value = replace_all(line.substr(space + 1), "@PREFIX@", prefix);
            if (key == "include") {
                toolchain.include_dirs.push_back(value);
            } else if (key == "prelude") {
                toolchain.prelude = value;
            } else if (key == "link-record") {
                link_record = value;
            } else if (key == "build-dir") {
                build_dir = value;
            } else if (key == "libdir") {
                library_dir = value;
            }
        }
        // The record of how CMake linked a program with the bgi library: the working directory,
        // then the command, one argument a line.
        const auto record = read_whole_file(link_record);
        if (!record) {
            throw DriverError("dfbgi: " + candidate.string() + " names the link record " +
                              link_record + ", which cannot be read (build the dfbgi target)");
        }
        std::istringstream record_lines(*record);
        std::string working_directory;
        std::getline(record_lines, working_directory);
        std::vector<std::string> command;
        while (std::getline(record_lines, line)) {
            if (!line.empty()) {
                command.push_back(line);
            }
        }
        for (std::size_t i = 1; i < command.size(); ++i) { // command[0] is the compiler
            const std::string& argument = command[i];
            if (argument == "-o") {
                ++i;
                continue;
            }
            if (argument.size() > 2 && argument.compare(argument.size() - 2, 2, ".o") == 0) {
                continue; // the probe's own object
            }
            if (argument[0] == '-') {
                toolchain.link_arguments.push_back(argument);
                continue;
            }
            fs::path file = argument;
            if (file.is_relative()) {
                file = fs::path(working_directory) / file;
            }
            file = file.lexically_normal();
            if (!library_dir.empty() && !build_dir.empty() &&
                file.string().rfind(build_dir + "/", 0) == 0) {
                file = fs::path(library_dir) / file.filename(); // installed beside dfbgi's
            }
            toolchain.link_arguments.push_back(file.string());
        }
        return toolchain;
    }
    throw DriverError("dfbgi: no configuration found (looked for " + candidates.back().string() +
                      " and dfbgi.conf beside the executable; set DFBGI_CONFIG)");
}

// ---- processes
// ------------------------------------------------------------------------------------

enum class Capture { No, Output };

struct ProcessResult {
    int status = 0; // the exit status, or 128 + the signal
    bool timed_out = false;
    std::string output; // stdout and stderr, when captured
};

struct ProcessOptions {
    Capture capture = Capture::No;
    std::vector<std::pair<std::string, std::string>> environment;
    std::optional<std::string> stdin_file;
    std::optional<std::string> stdout_file; // stdout and stderr to this file
    std::optional<int> timeout_ms;          // wall clock
};

ProcessResult run_process(const std::vector<std::string>& command, const ProcessOptions& options) {
    int output_pipe[2] = {-1, -1};
    if (options.capture == Capture::Output && pipe(output_pipe) != 0) {
        throw DriverError(std::string("dfbgi: cannot make a pipe: ") + std::strerror(errno));
    }
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) {
        throw DriverError(std::string("dfbgi: cannot start a process: ") + std::strerror(errno));
    }
    if (child == 0) {
        setpgid(0, 0); // a timeout kills the program and whatever it started
        for (const auto& [name, value] : options.environment) {
            setenv(name.c_str(), value.c_str(), 1);
        }
        if (options.stdin_file) {
            const int in = open(options.stdin_file->c_str(), O_RDONLY);
            if (in < 0) {
                std::fprintf(stderr, "dfbgi: cannot read %s\n", options.stdin_file->c_str());
                _exit(127);
            }
            dup2(in, STDIN_FILENO);
            close(in);
        }
        if (options.stdout_file) {
            const int out = open(options.stdout_file->c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (out >= 0) {
                dup2(out, STDOUT_FILENO);
                dup2(out, STDERR_FILENO);
                close(out);
            }
        }
        if (options.capture == Capture::Output) {
            dup2(output_pipe[1], STDOUT_FILENO);
            dup2(output_pipe[1], STDERR_FILENO);
            close(output_pipe[0]);
            close(output_pipe[1]);
        }
        std::vector<char*> argv;
        for (const std::string& argument : command) {
            argv.push_back(const_cast<char*>(argument.c_str()));
        }
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        std::fprintf(stderr, "dfbgi: cannot run %s: %s\n", argv[0], std::strerror(errno));
        _exit(127);
    }
    ProcessResult result;
    if (options.capture == Capture::Output) {
        close(output_pipe[1]);
        char buffer[4096];
        ssize_t got = 0;
        while ((got = read(output_pipe[0], buffer, sizeof buffer)) > 0) {
            result.output.append(buffer, static_cast<std::size_t>(got));
        }
        close(output_pipe[0]);
    }
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    for (;;) {
        const pid_t done = waitpid(child, &status, options.timeout_ms ? WNOHANG : 0);
        if (done == child) {
            break;
        }
        if (done < 0 && errno != EINTR) {
            throw DriverError(std::string("dfbgi: waiting failed: ") + std::strerror(errno));
        }
        if (options.timeout_ms && std::chrono::steady_clock::now() - start >
                                      std::chrono::milliseconds(*options.timeout_ms)) {
            kill(-child, SIGKILL);
            waitpid(child, &status, 0);
            result.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (WIFEXITED(status)) {
        result.status = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        result.status = 128 + WTERMSIG(status);
    }
    return result;
}

// ---- preparing and compiling
// ----------------------------------------------------------------------

enum class KeepTemporaries { No, Yes };

class TemporaryDirectory {
public:
    explicit TemporaryDirectory(KeepTemporaries keep) : keep_(keep) {
        const fs::path base = fs::temp_directory_path() / "dfbgi-XXXXXX";
        std::string pattern = base.string();
        if (mkdtemp(pattern.data()) == nullptr) {
            throw DriverError("dfbgi: cannot make a temporary directory in " +
                              base.parent_path().string());
        }
        path_ = pattern;
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    ~TemporaryDirectory() {
        if (keep_ == KeepTemporaries::Yes) {
            std::cerr << "dfbgi: kept " << path_.string() << "\n";
            return;
        }
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
    KeepTemporaries keep_;
};

// A file in `directory` whose name matches `name` regardless of case (DOS names), if any.
std::optional<fs::path> find_ignoring_case(const fs::path& directory, const std::string& relative) {
    fs::path current = directory;
    for (const fs::path& part : fs::path(relative)) {
        if (part == "." || part.empty()) {
            continue;
        }
        if (part == "..") {
            current = current.parent_path();
            continue;
        }
        if (fs::exists(current / part)) {
            current /= part;
            continue;
        }
        std::error_code error;
        bool found = false;
        for (const auto& entry : fs::directory_iterator(current, error)) {
            std::string a = entry.path().filename().string();
            std::string b = part.string();
            if (a.size() == b.size() &&
                std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
                    return std::tolower(static_cast<unsigned char>(x)) ==
                           std::tolower(static_cast<unsigned char>(y));
                })) {
                current = entry.path();
                found = true;
                break;
            }
        }
        if (!found) {
            return std::nullopt;
        }
    }
    std::error_code error;
    if (!fs::is_regular_file(current, error)) {
        return std::nullopt;
    }
    return current;
}

struct PreparedFile {
    fs::path original;
    fs::path prepared;
    Language language = Language::C;
};

// Prepares the program's files, and the headers they include in quotes, into a temporary
// directory; the #line at the top of each copy keeps the compiler's messages on the original.
class Preparer {
public:
    explicit Preparer(const fs::path& directory) : directory_(directory) {}

    PreparedFile prepare(const fs::path& original, std::optional<Language> language) {
        const auto bytes = read_whole_file(original);
        if (!bytes) {
            throw DriverError("dfbgi: cannot read " + original.string());
        }
        const std::string normalized = df::dfbgi::normalize_text(*bytes);
        PreparedFile file;
        file.original = original;
        file.language =
            language.value_or(df::dfbgi::detect_language(original.filename().string(), normalized));
        const fs::path source_directory =
            original.parent_path().empty() ? fs::path(".") : original.parent_path();
        std::string text =
            df::dfbgi::rewrite_includes(df::dfbgi::fix_main(normalized),
                                        [&](const std::string& name) -> std::optional<std::string> {
                                            const auto found =
                                                find_ignoring_case(source_directory, name);
                                            if (!found) {
                                                return std::nullopt;
                                            }
                                            return prepare_header(*found, file.language).string();
                                        });
        std::string quoted_name = original.string();
        quoted_name = replace_all(replace_all(quoted_name, "\\", "\\\\"), "\"", "\\\"");
        file.prepared =
            directory_ / (std::to_string(count_++) + "-" + original.filename().string());
        std::ofstream out(file.prepared, std::ios::binary);
        out << "#line 1 \"" << quoted_name << "\"\n" << text;
        if (!out) {
            throw DriverError("dfbgi: cannot write " + file.prepared.string());
        }
        return file;
    }

private:
    fs::path prepare_header(const fs::path& header, Language language) {
        const std::string key = fs::weakly_canonical(header).string();
        if (const auto known = headers_.find(key); known != headers_.end()) {
            return known->second;
        }
        headers_[key] = fs::path(); // an include cycle stops here
        const PreparedFile prepared = prepare(header, language);
        headers_[key] = prepared.prepared;
        return prepared.prepared;
    }

    fs::path directory_;
    int count_ = 0;
    std::map<std::string, fs::path> headers_;
};

bool is_source_name(const fs::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return extension == ".c" || extension == ".cpp" || extension == ".cc" || extension == ".cxx" ||
           extension == ".c++" || extension == ".cp";
}

enum class Warnings { Off, On };

struct BuildOptions {
    Warnings warnings = Warnings::Off;
    KeepTemporaries keep = KeepTemporaries::No;
    bool verbose = false;
    std::vector<std::string> extra_flags; // -D, -I, -O... given to the compiler as they are
};

const char* environment_or(const char* name, const char* fallback) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? value : fallback;
}

std::string hint_for(const std::string& symbol) {
    static const std::map<std::string, std::string> hints = {
        {"MK_FP", "there is no DOS memory (video memory at 0xA000) to point into"},
        {"FP_SEG", "there is no DOS memory to point into"},
        {"FP_OFF", "there is no DOS memory to point into"},
        {"peek", "there is no DOS memory to read"},
        {"peekb", "there is no DOS memory to read"},
        {"poke", "there is no DOS memory to write"},
        {"pokeb", "there is no DOS memory to write"},
        {"inportb", "there are no I/O ports"},
        {"outportb", "there are no I/O ports"},
        {"inp", "there are no I/O ports"},
        {"outp", "there are no I/O ports"},
        {"max", "Borland's stdlib.h macro: add #define max(a, b) ((a) > (b) ? (a) : (b))"},
        {"min", "Borland's stdlib.h macro: add #define min(a, b) ((a) < (b) ? (a) : (b))"},
        {"setvect", "interrupt handlers cannot be installed"},
        {"getvect", "interrupt handlers cannot be installed"},
    };
    const auto found = hints.find(symbol);
    return found == hints.end() ? std::string() : found->second;
}

// Compiles and links the program into `output`; returns 0 or the status to exit with, after
// printing the compiler's messages (or ours, for symbols we do not provide).
int build(const Toolchain& toolchain, const std::vector<fs::path>& sources, const fs::path& output,
          const BuildOptions& options, std::string* failure_summary) {
    TemporaryDirectory temporary(options.keep);
    Preparer preparer(temporary.path());
    std::vector<PreparedFile> files;
    for (const fs::path& source : sources) {
        files.push_back(preparer.prepare(source, std::nullopt));
    }
    std::vector<std::string> objects;
    int index = 0;
    for (const PreparedFile& file : files) {
        const bool cxx = file.language == Language::Cxx;
        std::vector<std::string> command = {
            cxx ? environment_or("DFBGI_CXX", "c++") : environment_or("DFBGI_CC", "cc"),
            "-x",
            cxx ? "c++" : "c",
            cxx ? "-std=gnu++14" : "-std=gnu11",
            "-g",
            "-O1",
            "-fwrapv",
            "-fno-strict-aliasing",
        };
        if (cxx) {
            command.push_back("-fpermissive");
        } else {
            command.push_back("-fcommon"); // int x; in two files, as old linkers merged them
        }
        if (options.warnings == Warnings::Off) {
            command.push_back("-w");
        } else {
            command.insert(command.end(), {"-Wall", "-Wno-unused"});
            if (cxx) {
                command.push_back("-Wno-write-strings");
            }
        }
        for (const std::string& directory : toolchain.include_dirs) {
            command.insert(command.end(), {"-I", directory});
        }
        const fs::path source_directory =
            file.original.parent_path().empty() ? fs::path(".") : file.original.parent_path();
        command.insert(command.end(), {"-iquote", source_directory.string()});
        if (!toolchain.prelude.empty()) {
            command.insert(command.end(), {"-include", toolchain.prelude});
        }
        command.insert(command.end(), options.extra_flags.begin(), options.extra_flags.end());
        const fs::path object = temporary.path() / (std::to_string(index++) + ".o");
        command.insert(command.end(), {"-c", file.prepared.string(), "-o", object.string()});
        if (options.verbose) {
            std::string shown;
            for (const std::string& argument : command) {
                shown += argument + " ";
            }
            std::cerr << shown << "\n";
        }
        ProcessOptions process;
        process.capture = Capture::Output;
        const ProcessResult compiled = run_process(command, process);
        std::cerr << compiled.output;
        if (compiled.status != 0) {
            if (failure_summary != nullptr) {
                *failure_summary = "does not compile: " + compiled.output;
            }
            std::cerr << "dfbgi: " << file.original.string() << " does not compile\n";
            return 1;
        }
        objects.push_back(object.string());
    }

    // linked as C++ whatever the program's language: the bgi library is C++
    std::vector<std::string> link = {environment_or("DFBGI_CXX", "c++")};
    link.insert(link.end(), objects.begin(), objects.end());
    link.insert(link.end(), {"-o", output.string()});
    link.insert(link.end(), toolchain.link_arguments.begin(), toolchain.link_arguments.end());
    if (options.verbose) {
        std::string shown;
        for (const std::string& argument : link) {
            shown += argument + " ";
        }
        std::cerr << shown << "\n";
    }
    ProcessOptions process;
    process.capture = Capture::Output;
    const ProcessResult linked = run_process(link, process);
    if (linked.status == 0) {
        return 0;
    }
    const auto missing = df::dfbgi::undefined_symbols(linked.output);
    if (missing.empty() || options.verbose) {
        std::cerr << linked.output;
    }
    std::string summary;
    for (const auto& symbol : missing) {
        std::string program = sources.front().string();
        for (const fs::path& source : sources) {
            if (!symbol.file.empty() && (symbol.file == source.string() ||
                                         fs::path(symbol.file).filename() == source.filename())) {
                program = source.string();
            }
        }
        std::string message;
        if (symbol.name == "main") {
            message = "dfbgi: " + program + " has no main function";
        } else {
            message =
                "dfbgi: " + program + " uses " + symbol.name + ", which dfbgi does not provide";
            if (const std::string hint = hint_for(symbol.name); !hint.empty()) {
                message += " (" + hint + ")";
            }
        }
        std::cerr << message << "\n";
        summary += (summary.empty() ? "" : "\n") + message.substr(7);
    }
    if (failure_summary != nullptr) {
        *failure_summary = missing.empty() ? "does not link: " + linked.output : summary;
    }
    return 1;
}

// ---- running
// --------------------------------------------------------------------------------------

struct HeadlessOptions {
    bool headless = false;
    std::optional<std::string> keys;
    std::optional<std::string> mouse;
    std::optional<std::string> output;
    std::optional<std::string> frames;
    std::optional<long> max_frames;
    std::optional<long> max_ms;
};

std::vector<std::pair<std::string, std::string>> environment_for(const HeadlessOptions& options) {
    std::vector<std::pair<std::string, std::string>> environment;
    if (options.headless) {
        environment.emplace_back("DFBGI_HEADLESS", "1");
    }
    auto put = [&](const char* name, const std::optional<std::string>& value) {
        if (value) {
            environment.emplace_back(name, *value);
        }
    };
    put("DFBGI_KEYS", options.keys);
    put("DFBGI_MOUSE", options.mouse);
    put("DFBGI_OUTPUT", options.output);
    put("DFBGI_FRAMES", options.frames);
    if (options.max_frames) {
        environment.emplace_back("DFBGI_MAX_FRAMES", std::to_string(*options.max_frames));
    }
    if (options.max_ms) {
        environment.emplace_back("DFBGI_MAX_MS", std::to_string(*options.max_ms));
    }
    return environment;
}

// Splits `run`'s words into the program's source files (the leading ones that name source
// files) and its arguments (the rest, or everything after --).
void split_program_words(const std::vector<std::string>& words, std::vector<fs::path>& sources,
                         std::vector<std::string>& arguments) {
    std::size_t i = 0;
    for (; i < words.size(); ++i) {
        if (words[i] == "--") {
            ++i;
            break;
        }
        if (!sources.empty() && !(is_source_name(words[i]) && fs::exists(words[i]))) {
            break;
        }
        sources.emplace_back(words[i]);
    }
    arguments.assign(words.begin() + static_cast<std::ptrdiff_t>(i), words.end());
}

fs::path default_output_for(const fs::path& source) {
    return source.stem();
}

// ---- grading
// --------------------------------------------------------------------------------------

struct Graded {
    std::string name;
    std::string status; // "ok", "exit 3", "does not compile", "timed out"...
    std::string detail;
    std::string short_detail; // for the sheet: paths cut to file names, plain ASCII quotes
    std::optional<df::Framebuffer> picture;
};

void copy_scaled(const df::Framebuffer& source, df::Framebuffer& target, int left, int top,
                 int width, int height) {
    if (source.width() <= 0 || source.height() <= 0) {
        return;
    }
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            // box filter over the source pixels that fall on this thumbnail pixel
            const int x0 = x * source.width() / width;
            const int x1 = std::max(x0 + 1, (x + 1) * source.width() / width);
            const int r0 = r * source.height() / height;
            const int r1 = std::max(r0 + 1, (r + 1) * source.height() / height);
            unsigned long red = 0;
            unsigned long green = 0;
            unsigned long blue = 0;
            unsigned long count = 0;
            for (int sr = r0; sr < r1 && sr < source.height(); ++sr) {
                for (int sx = x0; sx < x1 && sx < source.width(); ++sx) {
                    const std::uint32_t pixel = source.at(sx, sr);
                    red += (pixel >> 16) & 0xFFu;
                    green += (pixel >> 8) & 0xFFu;
                    blue += pixel & 0xFFu;
                    ++count;
                }
            }
            if (count == 0) {
                continue;
            }
            target.view().at(left + x, top + r) = 0xFF000000u |
                                                  static_cast<std::uint32_t>(red / count) << 16 |
                                                  static_cast<std::uint32_t>(green / count) << 8 |
                                                  static_cast<std::uint32_t>(blue / count);
        }
    }
}

// A caption line drawn with the interpreter's 8x8 font straight into the sheet.
void draw_caption(df::Framebuffer& sheet, int left, int top, int width, const std::string& text,
                  df::Color color, df::Color background = df::Color{0xFF202020u}) {
    df::DisplayFile file;
    file.set_color(color);
    const std::size_t fits = static_cast<std::size_t>(std::max(0, (width - 4) / 8));
    file.text({2.0, 10.0}, text.substr(0, fits));
    df::View view;
    view.width = width;
    view.height = 12;
    view.background = background;
    df::PixelView target{sheet.data() + static_cast<std::ptrdiff_t>(top) * sheet.width() + left,
                         width, 12, sheet.width()};
    df::render(file, view, target);
}

void write_contact_sheet(const std::vector<Graded>& graded, const fs::path& path, int columns) {
    constexpr int thumbnail_width = 320;
    constexpr int thumbnail_height = 240;
    constexpr int caption_height = 24;
    constexpr int gap = 8;
    columns = std::max(1, std::min(columns, static_cast<int>(graded.size())));
    const int rows = static_cast<int>((graded.size() + static_cast<std::size_t>(columns) - 1) /
                                      static_cast<std::size_t>(columns));
    const int cell_width = thumbnail_width + gap;
    const int cell_height = thumbnail_height + caption_height + gap;
    df::Framebuffer sheet(columns * cell_width + gap, std::max(1, rows) * cell_height + gap,
                          df::Color{0xFF303030u});
    for (std::size_t i = 0; i < graded.size(); ++i) {
        const int left = gap + static_cast<int>(i % static_cast<std::size_t>(columns)) * cell_width;
        const int top = gap + static_cast<int>(i / static_cast<std::size_t>(columns)) * cell_height;
        const Graded& entry = graded[i];
        if (entry.picture) {
            copy_scaled(*entry.picture, sheet, left, top, thumbnail_width, thumbnail_height);
        } else {
            for (int r = 0; r < thumbnail_height; ++r) {
                for (int x = 0; x < thumbnail_width; ++x) {
                    sheet.view().at(left + x, top + r) = 0xFF501818u; // no picture: dark red
                }
            }
            // the first lines of why, wrapped to the tile
            const std::size_t columns_of_text = static_cast<std::size_t>(thumbnail_width - 8) / 8;
            std::istringstream detail(entry.short_detail);
            std::string line;
            int row = 0;
            while (row < 18 && std::getline(detail, line)) {
                for (std::size_t at = 0; row < 18 && (at < line.size() || at == 0);
                     at += columns_of_text) {
                    draw_caption(sheet, left + 2, top + 4 + row * 12, thumbnail_width - 4,
                                 line.substr(at, columns_of_text), df::Color{0xFFFFC0C0u},
                                 df::Color{0xFF501818u});
                    ++row;
                    if (line.empty()) {
                        break;
                    }
                }
            }
        }
        const bool ok = entry.status == "ok";
        draw_caption(sheet, left, top + thumbnail_height, thumbnail_width, entry.name,
                     df::Color{0xFFFFFFFFu});
        draw_caption(sheet, left, top + thumbnail_height + 12, thumbnail_width, entry.status,
                     ok ? df::Color{0xFF55FF55u} : df::Color{0xFFFF5555u});
    }
    df::write_png(path.string(), sheet);
}

std::string html_escape(const std::string& text) {
    std::string escaped;
    for (char c : text) {
        switch (c) {
        case '<':
            escaped += "&lt;";
            break;
        case '>':
            escaped += "&gt;";
            break;
        case '&':
            escaped += "&amp;";
            break;
        case '"':
            escaped += "&quot;";
            break;
        default:
            escaped += c;
        }
    }
    return escaped;
}

void write_gallery(const std::vector<Graded>& graded, const fs::path& path) {
    std::ofstream html(path);
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>dfbgi grade</title>\n"
         << "<style>body{font-family:sans-serif;background:#222;color:#eee}"
         << "figure{display:inline-block;margin:8px;vertical-align:top;width:320px}"
         << "img{width:320px;height:240px;image-rendering:pixelated;background:#511}"
         << ".bad{color:#f66}.ok{color:#6f6}pre{white-space:pre-wrap;font-size:11px}</style>"
         << "</head><body>\n<h1>dfbgi grade: " << graded.size() << " programs</h1>\n";
    for (const Graded& entry : graded) {
        html << "<figure><a href=\"" << html_escape(entry.name) << ".png\"><img src=\""
             << html_escape(entry.name) << ".png\" alt=\"" << html_escape(entry.name)
             << "\"></a><figcaption><b>" << html_escape(entry.name) << "</b> <span class=\""
             << (entry.status == "ok" ? "ok" : "bad") << "\">" << html_escape(entry.status)
             << "</span>";
        if (!entry.detail.empty()) {
            html << "<pre>" << html_escape(entry.detail.substr(0, 2000)) << "</pre>";
        }
        html << "</figcaption></figure>\n";
    }
    html << "</body></html>\n";
}

struct GradeOptions {
    fs::path directory;
    fs::path output_directory;
    HeadlessOptions headless;
    std::optional<std::string> stdin_file;
    int timeout_seconds = 20;
    int columns = 4;
};

int grade(const Toolchain& toolchain, const GradeOptions& options,
          const BuildOptions& build_options) {
    // Each source file of the folder is a program; each sub-folder is one program of all the
    // source files in it.
    std::vector<std::pair<std::string, std::vector<fs::path>>> programs;
    std::vector<fs::directory_entry> entries;
    for (const auto& entry : fs::directory_iterator(options.directory)) {
        entries.push_back(entry);
    }
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        return a.path().filename() < b.path().filename();
    });
    for (const auto& entry : entries) {
        if (entry.is_regular_file() && is_source_name(entry.path())) {
            programs.push_back({entry.path().stem().string(), {entry.path()}});
        } else if (entry.is_directory() && entry.path() != options.output_directory) {
            std::vector<fs::path> files;
            for (const auto& inner : fs::directory_iterator(entry.path())) {
                if (inner.is_regular_file() && is_source_name(inner.path())) {
                    files.push_back(inner.path());
                }
            }
            std::sort(files.begin(), files.end());
            if (!files.empty()) {
                programs.push_back({entry.path().filename().string(), files});
            }
        }
    }
    if (programs.empty()) {
        std::cerr << "dfbgi: no programs (.c or .cpp files, or folders of them) in "
                  << options.directory.string() << "\n";
        return 1;
    }
    fs::create_directories(options.output_directory / "bin");
    std::vector<Graded> graded;
    int failures = 0;
    auto shorten = [](std::string text, const std::vector<fs::path>& files) {
        for (const fs::path& file : files) {
            text = replace_all(text, file.string(), file.filename().string());
        }
        return replace_all(replace_all(text, "\xe2\x80\x98", "'"), "\xe2\x80\x99", "'");
    };
    for (const auto& [name, files] : programs) {
        Graded entry;
        entry.name = name;
        std::cerr << "dfbgi: grading " << name << "\n";
        const fs::path binary = options.output_directory / "bin" / name;
        std::string failure;
        if (build(toolchain, files, binary, build_options, &failure) != 0) {
            entry.status =
                failure.rfind("does not compile", 0) == 0 ? "does not compile" : "does not link";
            entry.detail = failure;
            entry.short_detail = shorten(failure, files);
            ++failures;
            graded.push_back(std::move(entry));
            continue;
        }
        const fs::path picture = options.output_directory / (name + ".png");
        std::error_code ignored;
        fs::remove(picture, ignored);
        HeadlessOptions headless = options.headless;
        headless.headless = true;
        headless.output = picture.string();
        ProcessOptions process;
        process.environment = environment_for(headless);
        process.stdin_file = options.stdin_file.value_or("/dev/null");
        process.stdout_file = (options.output_directory / (name + ".log")).string();
        process.timeout_ms = options.timeout_seconds * 1000;
        const ProcessResult ran = run_process({binary.string()}, process);
        entry.detail = read_whole_file(*process.stdout_file).value_or("");
        entry.short_detail = shorten(entry.detail, files);
        if (ran.timed_out) {
            entry.status = "timed out after " + std::to_string(options.timeout_seconds) + " s";
        } else if (ran.status != 0) {
            entry.status = "exit status " + std::to_string(ran.status);
        } else {
            entry.status = "ok";
        }
        try {
            if (fs::exists(picture)) {
                entry.picture = df::read_png(picture.string());
            } else if (entry.status == "ok") {
                entry.status = "no picture";
            }
        } catch (const df::PngError&) {
            entry.status = "unreadable picture";
        }
        if (entry.status != "ok") {
            ++failures;
        }
        graded.push_back(std::move(entry));
    }
    write_contact_sheet(graded, options.output_directory / "sheet.png", options.columns);
    write_gallery(graded, options.output_directory / "index.html");
    std::ofstream summary(options.output_directory / "summary.txt");
    for (const Graded& entry : graded) {
        summary << entry.name << "\t" << entry.status << "\n";
        std::cout << entry.name << "\t" << entry.status << "\n";
    }
    std::cerr << "dfbgi: " << graded.size() - static_cast<std::size_t>(failures) << " of "
              << graded.size() << " programs ran; see "
              << (options.output_directory / "sheet.png").string() << " and "
              << (options.output_directory / "index.html").string() << "\n";
    return failures == 0 ? 0 : 2;
}

void add_headless_options(CLI::App& command, HeadlessOptions& options) {
    command.add_option("--keys", options.keys,
                       "keys for getch/kbhit: characters, C escapes, {ENTER} {ESC} {UP} ... "
                       "{F1}..{F10}, {WAIT:ms} (DFBGI_KEYS)");
    command.add_option("--mouse", options.mouse, "scripted clicks x,y,b;x,y,b... (DFBGI_MOUSE)");
    command.add_option("--max-frames", options.max_frames,
                       "stop after N presented frames (DFBGI_MAX_FRAMES; default 10000)");
    command.add_option("--max-ms", options.max_ms,
                       "stop when the program's clock reaches N ms (DFBGI_MAX_MS; default 600000)");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"dfbgi: compile and run Borland BGI (graphics.h) programs as they are."};
    app.footer(
        "Examples:\n"
        "  dfbgi LINE.C                      compile and link ./LINE\n"
        "  dfbgi main.c shapes.c -o shapes   several files make one program\n"
        "  dfbgi run bounce.c                compile and run in a window\n"
        "  dfbgi run --headless --keys 'abc{ENTER}' --output last.png clock.c\n"
        "  dfbgi grade submissions/ --keys '{ENTER}'   every program headless; a contact sheet\n"
        "The bgi library, graphics.h and the DOS headers (conio.h, dos.h, iostream.h ...) come\n"
        "from the build tree or the install prefix dfbgi belongs to (or DFBGI_CONFIG).");
    app.require_subcommand(0, 1);

    BuildOptions build_options;
    bool warnings = false;
    bool keep = false;
    auto add_build_options = [&](CLI::App& command) {
        command.add_flag("-W,--warnings", warnings,
                         "show the compiler's warnings (off: old code has many)");
        command.add_flag("--keep-temps", keep, "keep the prepared copies and objects");
        command.add_flag("-v,--verbose", build_options.verbose,
                         "print the compiler and linker commands");
        command.add_option("--cflag", build_options.extra_flags,
                           "one more compiler flag (repeatable)");
    };

    std::vector<std::string> files;
    std::string output;
    app.add_option("files", files, "the program's source files (.c, .cpp; DOS names welcome)");
    app.add_option("-o,--output", output, "the program to write (default: the first file's name)");
    add_build_options(app);

    CLI::App* run = app.add_subcommand(
        "run", "compile, then run: dfbgi run [OPTIONS] PROGRAM.c [MORE.c] [ARGS]");
    HeadlessOptions headless;
    std::optional<int> timeout_seconds;
    run->add_flag("--headless", headless.headless,
                  "no window (DFBGI_HEADLESS=1); also works with no display");
    run->add_option("--output", headless.output,
                    "write the final frame to this PNG (DFBGI_OUTPUT)");
    run->add_option("--frames", headless.frames,
                    "write every presented frame: DIR/frame-%04d.png (DFBGI_FRAMES)");
    add_headless_options(*run, headless);
    run->add_option("--timeout", timeout_seconds, "kill the program after this many real seconds");
    add_build_options(*run);
    run->prefix_command();

    CLI::App* grade_command = app.add_subcommand(
        "grade", "compile and run every program of a folder headless; write DIR-graded/sheet.png "
                 "(a contact sheet), index.html and summary.txt");
    GradeOptions grade_options;
    std::string grade_directory;
    std::string grade_output;
    grade_command->add_option("directory", grade_directory, "the folder of programs")->required();
    grade_command->add_option("--output-dir", grade_output,
                              "where the results go (default DIR-graded)");
    grade_command->add_option("--stdin", grade_options.stdin_file,
                              "standard input for every program");
    grade_command->add_option("--timeout", grade_options.timeout_seconds,
                              "kill a program after this many real seconds (default 20)");
    grade_command->add_option("--columns", grade_options.columns, "thumbnails per row (default 4)");
    add_headless_options(*grade_command, grade_options.headless);
    add_build_options(*grade_command);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }
    build_options.warnings = warnings ? Warnings::On : Warnings::Off;
    build_options.keep = keep ? KeepTemporaries::Yes : KeepTemporaries::No;

    try {
        if (grade_command->parsed()) {
            const Toolchain toolchain = load_toolchain();
            grade_options.directory = grade_directory;
            grade_options.output_directory =
                grade_output.empty()
                    ? fs::path(fs::path(grade_directory).lexically_normal().string() + "-graded")
                    : fs::path(grade_output);
            if (grade_options.output_directory.filename().empty()) {
                grade_options.output_directory = grade_options.output_directory.parent_path();
            }
            return grade(toolchain, grade_options, build_options);
        }
        if (run->parsed()) {
            std::vector<fs::path> sources;
            std::vector<std::string> arguments;
            split_program_words(run->remaining(), sources, arguments);
            if (sources.empty()) {
                std::cerr << "dfbgi run: which program? (dfbgi run PROGRAM.c [ARGS])\n";
                return 2;
            }
            const Toolchain toolchain = load_toolchain();
            TemporaryDirectory temporary(build_options.keep);
            const fs::path binary = temporary.path() / default_output_for(sources.front());
            if (const int status = build(toolchain, sources, binary, build_options, nullptr);
                status != 0) {
                return status;
            }
            std::vector<std::string> command = {binary.string()};
            command.insert(command.end(), arguments.begin(), arguments.end());
            ProcessOptions process;
            process.environment = environment_for(headless);
            if (timeout_seconds) {
                process.timeout_ms = *timeout_seconds * 1000;
            }
            const ProcessResult ran = run_process(command, process);
            if (ran.timed_out) {
                std::cerr << "dfbgi: " << sources.front().string() << " was stopped after "
                          << *timeout_seconds << " s\n";
                return 124;
            }
            return ran.status;
        }
        if (files.empty()) {
            std::cout << app.help();
            return 2;
        }
        std::vector<fs::path> sources(files.begin(), files.end());
        const Toolchain toolchain = load_toolchain();
        const fs::path binary =
            output.empty() ? default_output_for(sources.front()) : fs::path(output);
        return build(toolchain, sources, binary, build_options, nullptr);
    } catch (const DriverError& error) {
        std::cerr << error.what() << "\n";
        return 1;
    } catch (const std::exception& error) {
        std::cerr << "dfbgi: " << error.what() << "\n";
        return 1;
    }
}
