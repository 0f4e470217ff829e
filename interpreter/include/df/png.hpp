// PNG files and in-memory PNG data for framebuffers: 8-bit RGBA, alpha kept (libpng).
#pragma once

#include <df/framebuffer.hpp>

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace df {

// Everything that goes wrong reading or writing a PNG: the file cannot be opened, the data is
// not a PNG, is truncated or corrupt, or the image is larger than png_max_dimension.
class PngError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The largest width and height read_png and decode_png accept (a 16384x16384 image is 1 GiB).
inline constexpr int png_max_dimension = 16384;

// Writes the framebuffer as an 8-bit RGBA PNG (row 0 of the framebuffer is the top row of the
// image), replacing the file. Throws PngError if the framebuffer is empty or the file cannot
// be written.
void write_png(const std::string& path, const Framebuffer& framebuffer);
std::vector<std::uint8_t> encode_png(const Framebuffer& framebuffer);

// Reads any PNG (palette, grey, grey+alpha, RGB, RGBA; 1 to 16 bits; interlaced or not) into
// a framebuffer of its size: palette and grey expand to RGB, a tRNS chunk becomes alpha, 16-bit
// samples are scaled to 8 bits, images without alpha are opaque. Gamma and colour-space
// chunks are ignored (samples are taken as they are). Throws PngError with a message naming
// the cause; never reads or writes outside its buffers whatever the input.
Framebuffer read_png(const std::string& path);
Framebuffer decode_png(std::span<const std::uint8_t> data);

} // namespace df
