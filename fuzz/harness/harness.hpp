// The fuzz targets as plain functions of the input bytes, shared by the libFuzzer executables
// (fuzz/targets/) and the regression tests that replay the inputs they found
// (tests/reliability/). Each function returns normally for every input the code under test
// handles correctly (including by throwing its documented exception) and calls fuzz_failure,
// which aborts, for anything else.
#pragma once

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/view.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace df::fuzz {

// Prints what went wrong to stderr and aborts (libFuzzer then saves the input as a crash).
[[noreturn]] void fuzz_failure(std::string_view what);

// df::decode_png on the bytes. A decoded image must have a size within png_max_dimension, and
// encoding then decoding it again must give the same pixels. Only PngError may be thrown.
void fuzz_png(std::span<const std::uint8_t> data);

// What the render target decodes its bytes into: a display file built by a sequence of API
// calls (valid and invalid), a view, and the size of the pixel target to draw into.
struct RenderCase {
    DisplayFile file;
    View view;
    int target_width = 0;
    int target_height = 0;
    std::size_t calls = 0;   // API calls made
    std::size_t refused = 0; // of which threw df::Error
};

// Called at each `frame` opcode of the input with the case decoded so far.
using FrameCallback = std::function<void(const RenderCase&)>;

// Decodes the bytes (see render_input.cpp for the layout). Every call that throws df::Error
// must leave the display file as it was (checked).
RenderCase decode_render_case(std::span<const std::uint8_t> data,
                              const FrameCallback& on_frame = {});

// The case as text: target size, view, segment table and listing (to read what an input does).
std::string describe(const RenderCase& render_case);

// Renders into a width x height PixelView inside a larger buffer of guard pixels filled with a
// pattern made from `garbage`, with a stride wider than the width; fails if render changed any
// guard pixel. Returns the target's pixels.
Framebuffer render_guarded(const DisplayFile& file, const View& view, int width, int height,
                           std::uint32_t garbage);

// decode_render_case, with a df::Renderer (two threads, incremental) drawing a frame at each
// `frame` opcode and at the end, which must equal df::render; then render into two guarded
// targets holding different garbage (the pictures must be equal and no guard touched), into a
// Framebuffer (equal to the PixelView picture when the sizes agree), and pick and
// segment_bounds queries; none may crash or hang.
void fuzz_render(std::span<const std::uint8_t> data);

// The .dfs parser and executor on the bytes as a script (df::try_load_scene, which must not
// throw). A rejected script must come with 1 to max_diagnostics + 1 diagnostics, each at a
// line and column >= 1 with a message. An accepted one must save and load back to an equal
// display file and view (and save the same text again); its final state and up to 16 of its
// frames are rendered into guarded targets.
void fuzz_script(std::span<const std::uint8_t> data);

} // namespace df::fuzz
