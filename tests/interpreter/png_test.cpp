// Tests of PNG reading and writing: round trips with alpha, every colour type libpng can
// write (palette, grey, 16-bit, interlaced), and hostile input: truncated, garbage, corrupt,
// too large, missing files.
#include <df/png.hpp>

#include <png.h>

#include <catch2/catch.hpp>

#include <array>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using df::Framebuffer;
using df::PngError;

namespace {

// A PNG as libpng writes it: rows already packed in the file's own sample layout.
struct RawPng {
    int width = 0;
    int height = 0;
    int color_type = PNG_COLOR_TYPE_RGB;
    int bit_depth = 8;
    int interlace = PNG_INTERLACE_NONE;
    std::vector<std::vector<png_byte>> rows;
    std::vector<png_color> palette;
    std::vector<png_byte> palette_alpha; // tRNS for a palette image
    bool has_transparent_color = false;  // tRNS for grey or RGB
    png_color_16 transparent_color{};
};

void on_test_png_error(png_structp png, png_const_charp) {
    png_longjmp(png, 1);
}

void append_bytes(png_structp png, png_bytep data, std::size_t length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length); // test sizes: bad_alloc is not a concern
}

void no_flush(png_structp) {}

void write_raw_rows(png_structp png, png_infop info, const RawPng* raw, png_bytepp rows) {
    png_set_IHDR(png, info, static_cast<png_uint_32>(raw->width),
                 static_cast<png_uint_32>(raw->height), raw->bit_depth, raw->color_type,
                 raw->interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!raw->palette.empty()) {
        png_set_PLTE(png, info, raw->palette.data(), static_cast<int>(raw->palette.size()));
    }
    if (!raw->palette_alpha.empty()) {
        png_set_tRNS(png, info, raw->palette_alpha.data(),
                     static_cast<int>(raw->palette_alpha.size()), nullptr);
    }
    if (raw->has_transparent_color) {
        png_set_tRNS(png, info, nullptr, 0, &raw->transparent_color);
    }
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
}

// No locals: longjmp comes back here.
bool guarded_write_raw(png_structp png, png_infop info, const RawPng* raw, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) {
        return false;
    }
    write_raw_rows(png, info, raw, rows);
    return true;
}

std::vector<std::uint8_t> encode_raw(RawPng raw) {
    std::vector<std::uint8_t> out;
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, on_test_png_error, nullptr);
    REQUIRE(png != nullptr);
    png_infop info = png_create_info_struct(png);
    std::vector<png_bytep> rows;
    for (auto& row : raw.rows) {
        rows.push_back(row.data());
    }
    png_set_write_fn(png, &out, append_bytes, no_flush);
    const bool written = info != nullptr && guarded_write_raw(png, info, &raw, rows.data());
    png_destroy_write_struct(&png, &info);
    REQUIRE(written);
    return out;
}

std::uint32_t argb(unsigned a, unsigned r, unsigned g, unsigned b) {
    return (a << 24) | (r << 16) | (g << 8) | b;
}

Framebuffer random_framebuffer(int width, int height, std::uint32_t seed) {
    std::mt19937 random(seed);
    Framebuffer framebuffer(width, height);
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            framebuffer.view().at(x, r) = static_cast<std::uint32_t>(random());
        }
    }
    return framebuffer;
}

std::filesystem::path scratch_dir() {
    const auto dir = std::filesystem::path(DF_BINARY_DIR) / "png-test-scratch";
    std::filesystem::create_directories(dir);
    return dir;
}

void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

std::string decode_error(const std::vector<std::uint8_t>& bytes) {
    try {
        (void)df::decode_png(bytes);
    } catch (const PngError& e) {
        return e.what();
    }
    return "no error";
}

// CRC-32 of PNG chunks (ISO 3309), bit by bit: only for crafting test files.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) {
            crc = (crc & 1u) != 0 ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
        }
    }
    return crc ^ 0xFFFFFFFFu;
}

void put_be32(std::uint8_t* out, std::uint32_t value) {
    out[0] = static_cast<std::uint8_t>(value >> 24);
    out[1] = static_cast<std::uint8_t>(value >> 16);
    out[2] = static_cast<std::uint8_t>(value >> 8);
    out[3] = static_cast<std::uint8_t>(value);
}

} // namespace

TEST_CASE("A random framebuffer with alpha survives encode and decode unchanged", "[png]") {
    const std::uint32_t seed = 99;
    CAPTURE(seed);
    const Framebuffer original = random_framebuffer(37, 23, seed);
    const std::vector<std::uint8_t> bytes = df::encode_png(original);
    CHECK(df::decode_png(bytes) == original);
    CHECK(df::encode_png(original) == bytes); // the encoding is deterministic
}

TEST_CASE("A random framebuffer survives write_png and read_png unchanged", "[png]") {
    const Framebuffer original = random_framebuffer(64, 3, 1234);
    const std::string path = (scratch_dir() / "round_trip.png").string();
    df::write_png(path, original);
    CHECK(df::read_png(path) == original);
    const Framebuffer one_pixel = random_framebuffer(1, 1, 5);
    df::write_png(path, one_pixel); // replaces the file
    CHECK(df::read_png(path) == one_pixel);
}

TEST_CASE("A 4-bit palette PNG with tRNS reads as RGBA with the palette's alpha", "[png]") {
    RawPng raw;
    raw.width = 3;
    raw.height = 2;
    raw.color_type = PNG_COLOR_TYPE_PALETTE;
    raw.bit_depth = 4;
    raw.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
    raw.palette_alpha = {255, 128, 0};       // entry 3 has no alpha entry: opaque
    raw.rows = {{0x01, 0x20}, {0x33, 0x10}}; // indices 0 1 2 / 3 3 1
    const Framebuffer image = df::decode_png(encode_raw(raw));
    REQUIRE(image.width() == 3);
    REQUIRE(image.height() == 2);
    CHECK(image.at(0, 0) == argb(255, 255, 0, 0));
    CHECK(image.at(1, 0) == argb(128, 0, 255, 0));
    CHECK(image.at(2, 0) == argb(0, 0, 0, 255));
    CHECK(image.at(0, 1) == argb(255, 10, 20, 30));
    CHECK(image.at(1, 1) == argb(255, 10, 20, 30));
    CHECK(image.at(2, 1) == argb(128, 0, 255, 0));
}

TEST_CASE("A 1-bit grey PNG reads as opaque black and white", "[png]") {
    RawPng raw;
    raw.width = 10;
    raw.height = 1;
    raw.color_type = PNG_COLOR_TYPE_GRAY;
    raw.bit_depth = 1;
    raw.rows = {{0b10110000, 0b01000000}};
    const Framebuffer image = df::decode_png(encode_raw(raw));
    const std::string expected = "#.##.....#";
    for (int x = 0; x < 10; ++x) {
        CAPTURE(x);
        CHECK(image.at(x, 0) == (expected[static_cast<std::size_t>(x)] == '#'
                                     ? argb(255, 255, 255, 255)
                                     : argb(255, 0, 0, 0)));
    }
}

TEST_CASE("An 8-bit grey PNG with a transparent grey level reads with that level clear", "[png]") {
    RawPng raw;
    raw.width = 3;
    raw.height = 1;
    raw.color_type = PNG_COLOR_TYPE_GRAY;
    raw.bit_depth = 8;
    raw.rows = {{0, 77, 200}};
    raw.has_transparent_color = true;
    raw.transparent_color.gray = 77;
    const Framebuffer image = df::decode_png(encode_raw(raw));
    CHECK(image.at(0, 0) == argb(255, 0, 0, 0));
    CHECK(image.at(1, 0) == argb(0, 77, 77, 77));
    CHECK(image.at(2, 0) == argb(255, 200, 200, 200));
}

TEST_CASE("A 16-bit grey+alpha PNG reads scaled to 8 bits", "[png]") {
    RawPng raw;
    raw.width = 2;
    raw.height = 1;
    raw.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
    raw.bit_depth = 16;
    // big-endian samples: grey 0x1234 alpha 0xFFFF, grey 0xABAB alpha 0x8080
    raw.rows = {{0x12, 0x34, 0xFF, 0xFF, 0xAB, 0xAB, 0x80, 0x80}};
    const Framebuffer image = df::decode_png(encode_raw(raw));
    // libpng's scaling: round(v * 255 / 65535); 0x1234 = 4660 -> 18, 0xABAB -> 0xAB
    CHECK(image.at(0, 0) == argb(255, 18, 18, 18));
    CHECK(image.at(1, 0) == argb(0x80, 0xAB, 0xAB, 0xAB));
}

TEST_CASE("An 8-bit RGB PNG without alpha reads as opaque", "[png]") {
    RawPng raw;
    raw.width = 2;
    raw.height = 2;
    raw.rows = {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 250, 251, 252}};
    const Framebuffer image = df::decode_png(encode_raw(raw));
    CHECK(image.at(0, 0) == argb(255, 1, 2, 3));
    CHECK(image.at(1, 0) == argb(255, 4, 5, 6));
    CHECK(image.at(0, 1) == argb(255, 7, 8, 9));
    CHECK(image.at(1, 1) == argb(255, 250, 251, 252));
}

TEST_CASE("Interlaced PNGs (Adam7, 8 and 16 bits) read like non-interlaced ones", "[png]") {
    const Framebuffer original = random_framebuffer(19, 13, 77);
    for (const int bit_depth : {8, 16}) {
        CAPTURE(bit_depth);
        RawPng raw;
        raw.width = original.width();
        raw.height = original.height();
        raw.color_type = PNG_COLOR_TYPE_RGBA;
        raw.bit_depth = bit_depth;
        raw.interlace = PNG_INTERLACE_ADAM7;
        for (int r = 0; r < raw.height; ++r) {
            std::vector<png_byte> row;
            for (int x = 0; x < raw.width; ++x) {
                const std::uint32_t p = original.at(x, r);
                for (const int shift : {16, 8, 0, 24}) {
                    const auto sample = static_cast<png_byte>(p >> shift);
                    row.push_back(sample);
                    if (bit_depth == 16) {
                        row.push_back(sample); // v * 257 scales back to v exactly
                    }
                }
            }
            raw.rows.push_back(row);
        }
        CHECK(df::decode_png(encode_raw(raw)) == original);
    }
}

TEST_CASE("Every truncation of a PNG is a PngError, never a crash", "[png]") {
    const std::vector<std::uint8_t> bytes = df::encode_png(random_framebuffer(5, 4, 3));
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        CAPTURE(size, bytes.size());
        const std::vector<std::uint8_t> prefix(bytes.begin(),
                                               bytes.begin() + static_cast<std::ptrdiff_t>(size));
        const std::string message = decode_error(prefix);
        CHECK(message.find("cannot decode PNG data: ") == 0);
        if (size > 0) {
            CHECK(message.find("truncated") != std::string::npos);
        }
    }
}

TEST_CASE("A truncated PNG file names the file and the truncation", "[png]") {
    const std::vector<std::uint8_t> bytes = df::encode_png(random_framebuffer(50, 50, 8));
    const auto path = scratch_dir() / "truncated.png";
    write_bytes(path, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 300));
    CHECK_THROWS_WITH(df::read_png(path.string()),
                      Catch::Contains("'" + path.string() + "'") && Catch::Contains("truncated"));
}

TEST_CASE("Garbage, empty and signature-only-then-garbage data are PngErrors", "[png]") {
    std::mt19937 random(4242);
    std::vector<std::uint8_t> garbage(500);
    for (auto& byte : garbage) {
        byte = static_cast<std::uint8_t>(random());
    }
    CHECK(decode_error(garbage) ==
          "cannot decode PNG data: not a PNG (the PNG signature is missing)");
    CHECK(decode_error({}) == "cannot decode PNG data: empty: no PNG signature");
    std::vector<std::uint8_t> after_signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    after_signature.insert(after_signature.end(), garbage.begin(), garbage.end());
    CHECK_THAT(decode_error(after_signature), Catch::StartsWith("cannot decode PNG data: ") &&
                                                  Catch::Contains("invalid PNG data ("));
    const auto path = scratch_dir() / "garbage.png";
    write_bytes(path, garbage);
    CHECK_THROWS_WITH(df::read_png(path.string()),
                      Catch::Contains(path.string()) && Catch::Contains("not a PNG"));
}

TEST_CASE("Corrupted PNG bytes decode or throw PngError, never crash", "[png]") {
    const std::uint32_t seed = 31337;
    std::mt19937 random(seed);
    const Framebuffer original = random_framebuffer(9, 7, 11);
    std::vector<std::vector<std::uint8_t>> sources = {df::encode_png(original)};
    RawPng palette;
    palette.width = 4;
    palette.height = 2;
    palette.color_type = PNG_COLOR_TYPE_PALETTE;
    palette.bit_depth = 2;
    palette.palette = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
    palette.rows = {{0x12}, {0x21}};
    palette.interlace = PNG_INTERLACE_ADAM7;
    sources.push_back(encode_raw(palette));
    int decoded = 0;
    int rejected = 0;
    for (const auto& source : sources) {
        for (int trial = 0; trial < 400; ++trial) {
            std::vector<std::uint8_t> bytes = source;
            const int flips = 1 + static_cast<int>(random() % 4);
            for (int i = 0; i < flips; ++i) {
                const std::size_t at = 8 + random() % (bytes.size() - 8);
                bytes[at] = static_cast<std::uint8_t>(random());
            }
            CAPTURE(seed, trial);
            try {
                const Framebuffer image = df::decode_png(bytes);
                CHECK(image.width() <= df::png_max_dimension);
                ++decoded;
            } catch (const PngError&) {
                ++rejected;
            }
        }
    }
    CHECK(rejected > 0); // the CRCs catch most changes
    CHECK(decoded + rejected == 800);
}

TEST_CASE("An image larger than 16384 pixels on a side is refused before allocation", "[png]") {
    std::vector<std::uint8_t> bytes = df::encode_png(Framebuffer(1, 1));
    // IHDR data is bytes 16..28 (width, height, ...), its CRC 29..32 covers bytes 12..28.
    for (const auto& [width, height] :
         {std::pair{20000u, 1u}, std::pair{1u, 16385u}, std::pair{0x7FFFFFFFu, 0x7FFFFFFFu}}) {
        CAPTURE(width, height);
        put_be32(bytes.data() + 16, width);
        put_be32(bytes.data() + 20, height);
        put_be32(bytes.data() + 29, crc32(bytes.data() + 12, 17));
        CHECK(decode_error(bytes) ==
              "cannot decode PNG data: image too large: " + std::to_string(width) + "x" +
                  std::to_string(height) + " pixels, the limit is 16384x16384");
    }
}

TEST_CASE("A missing file, an empty framebuffer and an unwritable path are PngErrors", "[png]") {
    const auto missing = scratch_dir() / "no such file.png";
    CHECK_THROWS_WITH(df::read_png(missing.string()),
                      "cannot open PNG file '" + missing.string() + "': No such file or directory");
    CHECK_THROWS_AS(df::read_png(scratch_dir().string()), PngError); // a directory
    CHECK_THROWS_WITH(df::encode_png(Framebuffer()),
                      "cannot encode an empty framebuffer (0x0) as PNG");
    const auto unwritable = scratch_dir() / "no such dir" / "x.png";
    CHECK_THROWS_WITH(
        df::write_png(unwritable.string(), Framebuffer(2, 2)),
        Catch::StartsWith("cannot open PNG file '" + unwritable.string() + "' for writing: "));
}
