// The inputs the fuzzers found (tests/reliability/inputs/TARGET/) and the committed corpora
// (fuzz/corpus/TARGET/), replayed through the same harness functions the fuzzers run, built
// with the normal compiler; and, for each bug found, a test that names it.
#include "harness.hpp"

#include <df/png.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file of the target's regression inputs and of its committed corpus, in name order.
std::vector<std::filesystem::path> inputs_of(const std::string& target) {
    std::vector<std::filesystem::path> out;
    const std::filesystem::path root(DF_SOURCE_DIR);
    for (const auto& folder :
         {root / "tests/reliability/inputs" / target, root / "fuzz/corpus" / target}) {
        if (!std::filesystem::is_directory(folder)) {
            continue;
        }
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (entry.is_regular_file()) {
                out.push_back(entry.path());
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string png_error_of(const std::vector<std::uint8_t>& bytes) {
    try {
        (void)df::decode_png(bytes);
    } catch (const df::PngError& error) {
        return error.what();
    }
    return "";
}

} // namespace

TEST_CASE("Every PNG input the fuzzer kept or found replays through the PNG harness",
          "[reliability][fuzz][png]") {
    const auto inputs = inputs_of("png");
    REQUIRE(inputs.size() >= 20);
    for (const auto& path : inputs) {
        CAPTURE(path.string());
        df::fuzz::fuzz_png(read_bytes(path)); // aborts on a broken property
    }
}

TEST_CASE("A PNG whose iTXt chunk declares 1.2 GiB is rejected without reading the chunk",
          "[reliability][fuzz][png]") {
    // Found by fuzz/run.sh png: 100 bytes whose chunk length field says 0x4A4A4A4A. libpng's
    // chunk size limit is only a warning when reading, so it allocated the declared length.
    // The reader now has libpng skip every chunk that does not change the pixels.
    const auto bytes = read_bytes(std::filesystem::path(DF_SOURCE_DIR) /
                                  "tests/reliability/inputs/png/itxt_chunk_declares_1_2_gib.png");
    REQUIRE(bytes.size() == 100);
    CHECK_THAT(png_error_of(bytes), Catch::StartsWith("cannot decode PNG data: truncated"));
}

TEST_CASE("A 74-byte PNG that claims 16384x16384 pixels is refused before they are allocated",
          "[reliability][png]") {
    // IHDR 16384x16384 RGBA 8-bit, an IDAT of 1000 zero bytes, IEND: 1 GiB of pixels cannot
    // come out of 74 bytes (deflate compresses at most 1032:1).
    const std::vector<std::uint8_t> bytes{
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
        0x52, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x40, 0x00, 0x08, 0x06, 0x00, 0x00, 0x00, 0xa9,
        0xc8, 0x10, 0x84, 0x00, 0x00, 0x00, 0x11, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0x60,
        0x18, 0x05, 0xa3, 0x60, 0x14, 0x0c, 0x77, 0x00, 0x00, 0x03, 0xe8, 0x00, 0x01, 0xce, 0x49,
        0x4c, 0x58, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    CHECK(png_error_of(bytes) ==
          "cannot decode PNG data: truncated: too little data for a 16384x16384 image");
}

TEST_CASE("The most compressible image, all zero bytes, still reads: the size bound is never "
          "too strict",
          "[reliability][png][large]") {
    const df::Framebuffer zero(2048, 2048, df::Color{0x00000000u});
    const std::vector<std::uint8_t> bytes = df::encode_png(zero);
    CAPTURE(bytes.size());
    CHECK(df::decode_png(bytes) == zero);
}
