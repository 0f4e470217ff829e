// The golden-image harness: check_golden compares a framebuffer with tests/golden/<name>.png,
// exactly unless a tolerance with a reason is given; compare_golden is the same check as a
// result, for testing the harness itself. See tests/golden/README.md.
#pragma once

#include <df/framebuffer.hpp>
#include <df/png.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

namespace df::test {

enum class UpdateGolden { No, Yes };

// A pixel differs when one of its four channels differs by more than `channel`; the check
// passes when at most `pixels` pixels differ. `reason` must say why exactness is impossible
// (an empty reason fails the check): a tolerance hides real changes.
struct GoldenTolerance {
    int channel = 0;
    std::size_t pixels = 0;
    std::string_view reason;
};

struct GoldenPaths {
    std::filesystem::path golden_dir; // holds <name>.png
    std::filesystem::path output_dir; // receives <name>.actual.png and <name>.diff.png
};

enum class GoldenStatus {
    Match,    // equal, or within the tolerance
    Created,  // missing, written because of UPDATE_GOLDEN=1
    Updated,  // differed, rewritten because of UPDATE_GOLDEN=1
    Missing,  // no golden and no UPDATE_GOLDEN=1
    Mismatch, // differs beyond the tolerance
    Unusable, // the golden cannot be read, or the request is invalid
};

struct GoldenResult {
    GoldenStatus status = GoldenStatus::Unusable;
    std::size_t differing_pixels = 0;
    std::string message;

    bool passed() const {
        return status == GoldenStatus::Match || status == GoldenStatus::Created ||
               status == GoldenStatus::Updated;
    }
};

namespace golden_detail {

inline std::string hex(std::uint32_t value) {
    std::ostringstream out;
    out << "0x" << std::hex << std::uppercase;
    out.width(8);
    out.fill('0');
    out << value;
    return out.str();
}

inline bool channels_within(std::uint32_t a, std::uint32_t b, int channel) {
    for (int shift = 0; shift < 32; shift += 8) {
        const int da = static_cast<int>((a >> shift) & 0xFFu);
        const int db = static_cast<int>((b >> shift) & 0xFFu);
        if (std::abs(da - db) > channel) {
            return false;
        }
    }
    return true;
}

// Relative, no "..", no empty parts, only [A-Za-z0-9_.-/]: a name can only land in the dirs.
inline bool valid_name(const std::string& name) {
    if (name.empty() || name.front() == '/' || name.back() == '/' ||
        name.find("//") != std::string::npos) {
        return false;
    }
    for (char c : name) {
        const bool allowed = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                             (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.' || c == '/';
        if (!allowed) {
            return false;
        }
    }
    for (const auto& part : std::filesystem::path(name)) {
        if (part == ".." || part == "." || part.empty()) {
            return false;
        }
    }
    return true;
}

// Writes a PNG, creating its directory; returns an error message or nothing.
inline std::optional<std::string> write_with_dirs(const std::filesystem::path& path,
                                                  const Framebuffer& image) {
    std::error_code error;
    std::filesystem::create_directories(path.parent_path(), error);
    if (error) {
        return "cannot create " + path.parent_path().string() + ": " + error.message();
    }
    try {
        write_png(path.string(), image);
    } catch (const PngError& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

struct Comparison {
    std::size_t differing = 0;
    std::optional<std::string> first; // "x=…, row …" of the first differing pixel
    Framebuffer diff;                 // red where different, the dimmed expected elsewhere
};

// Compares over the union of both sizes: a pixel present in one image only differs.
inline Comparison compare(const Framebuffer& expected, const Framebuffer& actual, int channel) {
    Comparison result;
    const int width = std::max(expected.width(), actual.width());
    const int height = std::max(expected.height(), actual.height());
    result.diff.resize(width, height);
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            const bool in_expected = x < expected.width() && r < expected.height();
            const bool in_actual = x < actual.width() && r < actual.height();
            const bool same = in_expected && in_actual &&
                              channels_within(expected.at(x, r), actual.at(x, r), channel);
            std::uint32_t shown = 0xFFFF0000u; // bright red
            if (same) {
                const std::uint32_t e = expected.at(x, r);
                // a third of each colour channel, opaque, so the red stands out
                shown = 0xFF000000u | (((e >> 16) & 0xFFu) / 3 << 16) |
                        (((e >> 8) & 0xFFu) / 3 << 8) | ((e & 0xFFu) / 3);
            } else {
                if (!result.first) {
                    std::ostringstream where;
                    where << "x=" << x << ", row " << r
                          << " from the top (device y=" << (actual.height() - 1 - r)
                          << "): expected "
                          << (in_expected ? hex(expected.at(x, r)) : std::string("nothing"))
                          << ", actual "
                          << (in_actual ? hex(actual.at(x, r)) : std::string("nothing"));
                    result.first = where.str();
                }
                ++result.differing;
            }
            result.diff.view().at(x, r) = shown;
        }
    }
    return result;
}

// The command that reruns the current test with UPDATE_GOLDEN=1.
inline std::string regenerate_command() {
    std::string name = Catch::getResultCapture().getCurrentTestName();
    std::string escaped;
    for (char c : name) {
        if (std::string_view("\\^$.|?*+()[]{}").find(c) != std::string_view::npos) {
            escaped += '\\';
        }
        if (c == '\'') {
            escaped += "'\\''";
            continue;
        }
        escaped += c;
    }
    return std::string("UPDATE_GOLDEN=1 ctest --test-dir ") + DF_BINARY_DIR + " -R '" + escaped +
           "'";
}

} // namespace golden_detail

// Compares `actual` with <golden_dir>/<name>.png. On a mismatch (or a missing golden without
// update) writes <output_dir>/<name>.actual.png and, when there is an expected image,
// <name>.diff.png. With UpdateGolden::Yes a missing or differing golden is (re)written; a
// matching one is left alone. `regenerate` is the command quoted in the failure messages.
inline GoldenResult compare_golden(const std::string& name, const Framebuffer& actual,
                                   const GoldenPaths& paths, UpdateGolden update,
                                   const GoldenTolerance& tolerance,
                                   const std::string& regenerate) {
    using golden_detail::write_with_dirs;
    GoldenResult result;
    if (!golden_detail::valid_name(name)) {
        result.message =
            "invalid golden name '" + name + "' (use a relative path such as text/font)";
        return result;
    }
    if ((tolerance.channel != 0 || tolerance.pixels != 0) && tolerance.reason.empty()) {
        result.message = "golden '" + name + "': a tolerance needs a reason";
        return result;
    }
    const std::filesystem::path golden_path = paths.golden_dir / (name + ".png");
    const std::filesystem::path actual_path = paths.output_dir / (name + ".actual.png");
    const std::filesystem::path diff_path = paths.output_dir / (name + ".diff.png");
    const std::string how_to_regenerate =
        "if the change is intended, regenerate with\n  " + regenerate +
        "\nand commit the golden on its own, saying why the pixels changed "
        "(tests/golden/README.md)";

    if (!std::filesystem::exists(golden_path)) {
        if (update == UpdateGolden::Yes) {
            if (auto error = write_with_dirs(golden_path, actual)) {
                result.message = *error;
                return result;
            }
            result.status = GoldenStatus::Created;
            result.message = "created golden " + golden_path.string();
            return result;
        }
        const auto error = write_with_dirs(actual_path, actual);
        result.status = GoldenStatus::Missing;
        result.message = "golden '" + name + "' is missing: " + golden_path.string() +
                         "\nthe actual image is " +
                         (error ? "not written: " + *error : actual_path.string()) +
                         "\nto create the golden, check that image, then run\n  " + regenerate;
        return result;
    }

    Framebuffer expected;
    try {
        expected = read_png(golden_path.string());
    } catch (const PngError& e) {
        if (update == UpdateGolden::Yes) {
            if (auto error = write_with_dirs(golden_path, actual)) {
                result.message = *error;
                return result;
            }
            result.status = GoldenStatus::Updated;
            result.message = "rewrote unreadable golden " + golden_path.string();
            return result;
        }
        result.message = std::string("golden '") + name + "' is unreadable: " + e.what() + "\n" +
                         how_to_regenerate;
        return result;
    }

    golden_detail::Comparison comparison =
        golden_detail::compare(expected, actual, tolerance.channel);
    result.differing_pixels = comparison.differing;
    const bool same_size =
        expected.width() == actual.width() && expected.height() == actual.height();
    if (same_size && comparison.differing <= tolerance.pixels) {
        result.status = GoldenStatus::Match;
        result.message = "golden '" + name + "' matches";
        return result;
    }
    if (update == UpdateGolden::Yes) {
        if (auto error = write_with_dirs(golden_path, actual)) {
            result.message = *error;
            return result;
        }
        result.status = GoldenStatus::Updated;
        result.message = "updated golden " + golden_path.string() + " (" +
                         std::to_string(comparison.differing) + " pixels changed)";
        return result;
    }

    std::ostringstream message;
    message << "golden '" << name << "' differs: " << comparison.differing << " of "
            << static_cast<std::size_t>(comparison.diff.width()) *
                   static_cast<std::size_t>(comparison.diff.height())
            << " pixels";
    if (tolerance.channel != 0 || tolerance.pixels != 0) {
        message << " (tolerance: " << tolerance.channel << " per channel, " << tolerance.pixels
                << " pixels)";
    }
    if (!same_size) {
        message << "\nsize: expected " << expected.width() << "x" << expected.height()
                << ", actual " << actual.width() << "x" << actual.height();
    }
    message << "\nfirst differing pixel: " << comparison.first.value_or("none");
    const auto actual_error = write_with_dirs(actual_path, actual);
    const auto diff_error = write_with_dirs(diff_path, comparison.diff);
    message << "\nactual: "
            << (actual_error ? "not written: " + *actual_error : actual_path.string())
            << "\ndiff:   " << (diff_error ? "not written: " + *diff_error : diff_path.string())
            << " (differing pixels red over the dimmed expected image)\n"
            << how_to_regenerate;
    result.status = GoldenStatus::Mismatch;
    result.message = message.str();
    return result;
}

inline UpdateGolden update_golden_from_environment() {
    const char* value = std::getenv("UPDATE_GOLDEN");
    return value != nullptr && std::string_view(value) == "1" ? UpdateGolden::Yes
                                                              : UpdateGolden::No;
}

inline GoldenPaths default_golden_paths() {
    return {std::filesystem::path(DF_SOURCE_DIR) / "tests" / "golden",
            std::filesystem::path(DF_BINARY_DIR) / "golden-out"};
}

// The Catch2 check with an explicit tolerance; say at the call site why it is needed.
inline void check_golden(const std::string& name, const Framebuffer& actual,
                         const GoldenTolerance& tolerance) {
    const GoldenResult result =
        compare_golden(name, actual, default_golden_paths(), update_golden_from_environment(),
                       tolerance, golden_detail::regenerate_command());
    if (result.status == GoldenStatus::Created || result.status == GoldenStatus::Updated) {
        WARN(result.message);
    }
    if (!result.passed()) {
        FAIL(result.message);
    }
    SUCCEED(result.message);
}

// The Catch2 check: `actual` must equal tests/golden/<name>.png pixel for pixel.
inline void check_golden(const std::string& name, const Framebuffer& actual) {
    check_golden(name, actual, GoldenTolerance{});
}

} // namespace df::test
