// Windows BMP files for WinBGIm's readimagefile / writeimagefile: a writer (24 bits a pixel,
// bottom-up rows) and a reader of the uncompressed forms (1, 4, 8 bits with a colour table;
// 24 and 32 bits; BI_BITFIELDS with the usual masks; bottom-up or top-down rows).
#pragma once

#include <df/framebuffer.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace df::bgi {

// The 24-bit BMP of a picture (alpha dropped).
std::vector<std::uint8_t> encode_bmp(const Framebuffer& picture);

// The picture of a BMP file's bytes, opaque (0xFFrrggbb); nothing, with why set, for a file
// that is not a BMP we read, is truncated, or is larger than 16384 pixels a side.
std::optional<Framebuffer> decode_bmp(std::span<const std::uint8_t> data, std::string& why);

} // namespace df::bgi
