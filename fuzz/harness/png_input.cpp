// The PNG reader's fuzz target: arbitrary bytes into df::decode_png.
#include "harness.hpp"

#include <df/png.hpp>

#include <string>

namespace df::fuzz {

void fuzz_png(std::span<const std::uint8_t> data) {
    Framebuffer image;
    try {
        image = decode_png(data);
    } catch (const PngError&) {
        return; // the documented outcome for bad data; anything else escapes and aborts
    }
    if (image.width() < 1 || image.height() < 1 || image.width() > png_max_dimension ||
        image.height() > png_max_dimension) {
        fuzz_failure("decode_png returned an image of size " + std::to_string(image.width()) + "x" +
                     std::to_string(image.height()));
    }
    // Small images only: the round trip of a big one costs more than it finds.
    if (static_cast<long long>(image.width()) * image.height() > (1 << 16)) {
        return;
    }
    const std::vector<std::uint8_t> encoded = encode_png(image);
    if (!(decode_png(encoded) == image)) {
        fuzz_failure("decode_png(encode_png(image)) differs from image");
    }
}

} // namespace df::fuzz
