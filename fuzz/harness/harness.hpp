// The fuzz targets as plain functions of the input bytes, shared by the libFuzzer executables
// (fuzz/targets/) and the regression tests that replay the inputs they found
// (tests/reliability/). Each function returns normally for every input the code under test
// handles correctly (including by throwing its documented exception) and calls fuzz_failure,
// which aborts, for anything else.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace df::fuzz {

// Prints what went wrong to stderr and aborts (libFuzzer then saves the input as a crash).
[[noreturn]] void fuzz_failure(std::string_view what);

// df::decode_png on the bytes. A decoded image must have a size within png_max_dimension, and
// encoding then decoding it again must give the same pixels. Only PngError may be thrown.
void fuzz_png(std::span<const std::uint8_t> data);

} // namespace df::fuzz
