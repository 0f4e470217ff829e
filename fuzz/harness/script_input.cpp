// The script library's fuzz target: arbitrary bytes as a .dfs script.
#include "harness.hpp"

#include <df/script.hpp>

#include <algorithm>
#include <string>
#include <variant>
#include <vector>

namespace df::fuzz {
namespace {

// A Bézier of degree n costs n² per subdivision (see render_input.cpp): one of a few hundred
// control points takes seconds under ASan and coverage, so such files are parsed and saved
// but not drawn here.
bool has_high_degree_curve(const DisplayFile& file) {
    for (const Instruction& instruction : file.instructions()) {
        if (const auto* bezier = std::get_if<op::Bezier>(&instruction)) {
            if (bezier->points.count > 2 * 64) {
                return true;
            }
        }
    }
    return false;
}

View small(View view) {
    view.width = std::clamp(view.width, 0, 64);
    view.height = std::clamp(view.height, 0, 64);
    return view;
}

void check_diagnostics(const std::vector<Diagnostic>& diagnostics) {
    if (diagnostics.empty() || diagnostics.size() > max_diagnostics + 1) {
        fuzz_failure("a rejected script has " + std::to_string(diagnostics.size()) +
                     " diagnostics");
    }
    for (const Diagnostic& d : diagnostics) {
        if (d.line < 1 || d.column < 1 || d.message.empty() || d.file != "fuzz.dfs") {
            fuzz_failure("a diagnostic without a place or a message: " + d.text());
        }
    }
}

} // namespace

void fuzz_script(std::span<const std::uint8_t> data) {
    const std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
    std::vector<Diagnostic> diagnostics;
    const std::optional<Scene> scene = try_load_scene(text, "fuzz.dfs", diagnostics);
    if (!scene) {
        check_diagnostics(diagnostics);
        return;
    }
    if (!diagnostics.empty()) {
        fuzz_failure("an accepted script has diagnostics: " + diagnostics.front().text());
    }

    // Saving and loading again gives the same display file and view, and the same text.
    const std::string saved = save_scene(scene->file, scene->view);
    std::vector<Diagnostic> reload_diagnostics;
    const std::optional<Scene> reloaded = try_load_scene(saved, "saved.dfs", reload_diagnostics);
    if (!reloaded) {
        fuzz_failure("a saved script does not load: " + reload_diagnostics.front().text() + "\n" +
                     saved);
    }
    if (!(reloaded->file == scene->file) || !(reloaded->view == scene->view)) {
        fuzz_failure("load(save(scene)) differs from scene:\n" + saved);
    }
    if (save_scene(reloaded->file, reloaded->view) != saved) {
        fuzz_failure("save(load(save(scene))) differs from save(scene)");
    }
    // With its keyframes too.
    std::vector<Diagnostic> animated_diagnostics;
    if (!try_load_scene(save_scene(*scene), "animated.dfs", animated_diagnostics)) {
        fuzz_failure("a saved animated script does not load: " +
                     animated_diagnostics.front().text());
    }

    if (has_high_degree_curve(scene->file)) {
        return;
    }
    const View view = small(scene->view);
    (void)render_guarded(scene->final_state(), view, view.width, view.height, 5);
    if (scene->frame_count() <= 16) {
        scene->for_each_frame([](const FrameView& frame) {
            const View v = small(frame.view);
            (void)render_guarded(frame.file, v, v.width, v.height, 9);
        });
    }
}

} // namespace df::fuzz
