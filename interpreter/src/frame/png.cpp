// PNG encoding and decoding with libpng, for framebuffers (8-bit RGBA, alpha kept).
// libpng reports errors by longjmp to the last setjmp. So each function that calls setjmp
// (guarded_*) has no locals at all and only calls plain helpers; every C++ object (the
// framebuffer, buffers, the FILE, the owner of the png structs) lives in a caller that longjmp
// never leaves. The callbacks note what went wrong in trivially destructible structs, and the
// callers turn that into a PngError once libpng has returned.
#include <df/png.hpp>

#include <png.h>

#include <array>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

namespace df {
namespace {

constexpr std::size_t signature_size = 8;

// libpng's own error message, copied by the error callback.
struct ErrorRecord {
    std::array<char, 256> message{};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
    auto* record = static_cast<ErrorRecord*>(png_get_error_ptr(png));
    std::snprintf(record->message.data(), record->message.size(), "%s", message);
    png_longjmp(png, 1);
}

// Warnings (a bad CRC in an ancillary chunk, an unknown sRGB profile...) do not stop reading.
void on_png_warning(png_structp, png_const_charp) {}

// Where the bytes of a PNG come from: memory, or a FILE positioned after the signature.
struct Source {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    std::size_t offset = 0;
    std::FILE* file = nullptr;
    bool truncated = false;
    int read_errno = 0;
};

void read_callback(png_structp png, png_bytep out, std::size_t length) {
    auto* source = static_cast<Source*>(png_get_io_ptr(png));
    if (source->file != nullptr) {
        if (std::fread(out, 1, length, source->file) != length) {
            if (std::ferror(source->file) != 0) {
                source->read_errno = errno != 0 ? errno : EIO;
                png_error(png, "read error");
            }
            source->truncated = true;
            png_error(png, "truncated");
        }
        return;
    }
    if (length > source->size - source->offset) {
        source->truncated = true;
        png_error(png, "truncated");
    }
    std::memcpy(out, source->data + source->offset, length);
    source->offset += length;
}

struct Sink {
    std::vector<std::uint8_t>* bytes = nullptr;
};

void write_callback(png_structp png, png_bytep data, std::size_t length) {
    auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
    bool out_of_memory = false;
    try {
        sink->bytes->insert(sink->bytes->end(), data, data + length);
    } catch (const std::bad_alloc&) {
        out_of_memory = true;
    }
    // Outside the handler: longjmp must not leave a catch block.
    if (out_of_memory) {
        png_error(png, "out of memory");
    }
}

void flush_callback(png_structp) {}

enum class Stage { Done, Failed, TooLarge, TooShort };

// Deflate cannot compress better than 1032:1 (a 258-byte match in two bits), so image data of
// n bytes needs at least n / 1032 bytes of input.
constexpr std::uint64_t max_deflate_ratio = 1032;

struct ImageSize {
    png_uint_32 width = 0;
    png_uint_32 height = 0;
    // Bytes left in the source after the header chunks; unknown for a pipe.
    std::uint64_t available = UINT64_MAX;
};

// Asks libpng for 8-bit RGBA rows whatever the file holds.
void request_rgba8(png_structp png, png_infop info) {
    const png_byte color_type = png_get_color_type(png, info);
    const png_byte bit_depth = png_get_bit_depth(png, info);
    const bool has_transparency_chunk = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
    if (color_type == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
    }
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
    }
    if (has_transparency_chunk) {
        png_set_tRNS_to_alpha(png);
    }
    if (bit_depth == 16) {
        png_set_scale_16(png);
    }
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) {
        png_set_gray_to_rgb(png);
    }
    if ((color_type & PNG_COLOR_MASK_ALPHA) == 0 && !has_transparency_chunk) {
        png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_bit_depth(png, info) != 8 || png_get_channels(png, info) != 4 ||
        png_get_rowbytes(png, info) != std::size_t{png_get_image_width(png, info)} * 4) {
        png_error(png, "unexpected pixel layout after conversion to RGBA");
    }
}

Stage read_header(png_structp png, png_infop info, ImageSize* size) {
    png_read_info(png, info);
    size->width = png_get_image_width(png, info);
    size->height = png_get_image_height(png, info);
    // Before png_read_update_info, which allocates row buffers sized by the width.
    if (size->width > png_uint_32{png_max_dimension} ||
        size->height > png_uint_32{png_max_dimension}) {
        return Stage::TooLarge;
    }
    // A file of a few bytes may claim 16384x16384 pixels; refuse before allocating 1 GiB for
    // data that cannot be there. The bound leaves out the filter bytes, so it is never too high.
    const std::uint64_t sample_bits =
        std::uint64_t{png_get_bit_depth(png, info)} * std::uint64_t{png_get_channels(png, info)};
    const std::uint64_t image_bytes =
        (std::uint64_t{size->width} * size->height * sample_bits + 7) / 8;
    if (size->available != UINT64_MAX && size->available * max_deflate_ratio < image_bytes) {
        return Stage::TooShort;
    }
    request_rgba8(png, info);
    return Stage::Done;
}

Stage guarded_read_header(png_structp png, png_infop info, ImageSize* size) {
    if (setjmp(png_jmpbuf(png))) {
        return Stage::Failed;
    }
    return read_header(png, info, size);
}

Stage guarded_read_pixels(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) {
        return Stage::Failed;
    }
    png_read_image(png, rows);
    png_read_end(png, nullptr); // checks the chunks after the image data, up to IEND
    return Stage::Done;
}

void write_rows(png_structp png, png_infop info, const Framebuffer* framebuffer, png_bytep row) {
    const int width = framebuffer->width();
    const int height = framebuffer->height();
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int r = 0; r < height; ++r) {
        const std::uint32_t* pixels = framebuffer->data() + static_cast<std::ptrdiff_t>(r) * width;
        for (int x = 0; x < width; ++x) {
            const std::uint32_t argb = pixels[x];
            png_bytep out = row + static_cast<std::ptrdiff_t>(x) * 4;
            out[0] = static_cast<png_byte>(argb >> 16);
            out[1] = static_cast<png_byte>(argb >> 8);
            out[2] = static_cast<png_byte>(argb);
            out[3] = static_cast<png_byte>(argb >> 24);
        }
        png_write_row(png, row);
    }
    png_write_end(png, nullptr);
}

Stage guarded_write_rows(png_structp png, png_infop info, const Framebuffer* framebuffer,
                         png_bytep row) {
    if (setjmp(png_jmpbuf(png))) {
        return Stage::Failed;
    }
    write_rows(png, info, framebuffer, row);
    return Stage::Done;
}

// Owns a png read struct and its info struct.
class ReadStructs {
public:
    explicit ReadStructs(ErrorRecord* record)
        : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, record, on_png_error, on_png_warning)),
          info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {}
    ~ReadStructs() {
        if (png_ != nullptr) {
            png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr);
        }
    }
    ReadStructs(const ReadStructs&) = delete;
    ReadStructs& operator=(const ReadStructs&) = delete;

    bool created() const { return png_ != nullptr && info_ != nullptr; }
    png_structp png() const { return png_; }
    png_infop info() const { return info_; }

private:
    png_structp png_;
    png_infop info_;
};

class WriteStructs {
public:
    explicit WriteStructs(ErrorRecord* record)
        : png_(
              png_create_write_struct(PNG_LIBPNG_VER_STRING, record, on_png_error, on_png_warning)),
          info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {}
    ~WriteStructs() {
        if (png_ != nullptr) {
            png_destroy_write_struct(&png_, info_ != nullptr ? &info_ : nullptr);
        }
    }
    WriteStructs(const WriteStructs&) = delete;
    WriteStructs& operator=(const WriteStructs&) = delete;

    bool created() const { return png_ != nullptr && info_ != nullptr; }
    png_structp png() const { return png_; }
    png_infop info() const { return info_; }

private:
    png_structp png_;
    png_infop info_;
};

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string describe_failure(const ErrorRecord& record, const Source& source) {
    if (source.read_errno != 0) {
        return std::string("read error: ") + std::strerror(source.read_errno);
    }
    if (source.truncated) {
        return "truncated: the data ends before the image is complete";
    }
    return std::string("invalid PNG data (") + record.message.data() + ")";
}

// Throws unless the bytes are (the start of) the PNG signature.
void check_signature(const std::uint8_t* bytes, std::size_t size, const std::string& context) {
    if (size >= signature_size && png_sig_cmp(bytes, 0, signature_size) == 0) {
        return;
    }
    if (size == 0) {
        throw PngError(context + "empty: no PNG signature");
    }
    if (size < signature_size && png_sig_cmp(bytes, 0, size) == 0) {
        throw PngError(context + "truncated: the data ends inside the PNG signature");
    }
    throw PngError(context + "not a PNG (the PNG signature is missing)");
}

// What is left to read of the source, or UINT64_MAX if that cannot be known (a pipe).
std::uint64_t bytes_left(const Source& source) {
    if (source.file == nullptr) {
        return source.size - source.offset;
    }
    const long here = std::ftell(source.file);
    if (here < 0 || std::fseek(source.file, 0, SEEK_END) != 0) {
        return UINT64_MAX;
    }
    const long end = std::ftell(source.file);
    if (std::fseek(source.file, here, SEEK_SET) != 0) {
        return UINT64_MAX; // cannot happen for a file whose end was just found
    }
    return end >= here ? static_cast<std::uint64_t>(end - here) : UINT64_MAX;
}

// Decodes from a source positioned just after a checked signature. `context` starts every
// error message.
Framebuffer decode(Source& source, const std::string& context) {
    ErrorRecord record;
    ReadStructs structs(&record);
    if (!structs.created()) {
        throw PngError(context + "out of memory");
    }
    png_set_read_fn(structs.png(), &source, read_callback);
    png_set_sig_bytes(structs.png(), static_cast<int>(signature_size));
    // The size check is ours (for its message); libpng's limit only has to be above it.
    png_set_user_limits(structs.png(), PNG_UINT_31_MAX, PNG_UINT_31_MAX);
    png_set_chunk_malloc_max(structs.png(), 8u << 20); // ancillary chunks, e.g. iCCP bombs
    // That limit is a "benign" error, only a warning when reading: libpng still allocates a
    // text chunk's declared length (up to 2 GiB for a 60-byte file; found by fuzz/run.sh png).
    // None of these chunks changes the pixels we return, so libpng skips them unread.
    static constexpr png_byte ignored_chunks[] = "bKGD\0cHRM\0eXIf\0gAMA\0hIST\0iCCP\0iTXt\0"
                                                 "oFFs\0pCAL\0pHYs\0sBIT\0sCAL\0sPLT\0sRGB\0"
                                                 "tEXt\0tIME\0zTXt";
    png_set_keep_unknown_chunks(structs.png(), PNG_HANDLE_CHUNK_NEVER, ignored_chunks,
                                static_cast<int>(sizeof ignored_chunks / 5));

    ImageSize size;
    size.available = bytes_left(source);
    switch (guarded_read_header(structs.png(), structs.info(), &size)) {
    case Stage::Done:
        break;
    case Stage::Failed:
        throw PngError(context + describe_failure(record, source));
    case Stage::TooLarge:
        throw PngError(context + "image too large: " + std::to_string(size.width) + "x" +
                       std::to_string(size.height) + " pixels, the limit is " +
                       std::to_string(png_max_dimension) + "x" + std::to_string(png_max_dimension));
    case Stage::TooShort:
        throw PngError(context + "truncated: too little data for a " + std::to_string(size.width) +
                       "x" + std::to_string(size.height) + " image");
    }

    const int width = static_cast<int>(size.width);
    const int height = static_cast<int>(size.height);
    Framebuffer framebuffer(width, height);
    // libpng writes RGBA bytes straight into the framebuffer's memory (the same 4 bytes a
    // pixel), which is then converted to ARGB values in place.
    std::vector<png_bytep> rows(static_cast<std::size_t>(height));
    for (int r = 0; r < height; ++r) {
        rows[static_cast<std::size_t>(r)] = reinterpret_cast<png_bytep>(
            framebuffer.data() + static_cast<std::ptrdiff_t>(r) * width);
    }
    if (guarded_read_pixels(structs.png(), rows.data()) != Stage::Done) {
        throw PngError(context + describe_failure(record, source));
    }
    std::uint32_t* pixel = framebuffer.data();
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    for (std::size_t i = 0; i < count; ++i) {
        std::array<std::uint8_t, 4> rgba;
        std::memcpy(rgba.data(), pixel + i, 4);
        pixel[i] = (std::uint32_t{rgba[3]} << 24) | (std::uint32_t{rgba[0]} << 16) |
                   (std::uint32_t{rgba[1]} << 8) | std::uint32_t{rgba[2]};
    }
    return framebuffer;
}

} // namespace

std::vector<std::uint8_t> encode_png(const Framebuffer& framebuffer) {
    if (framebuffer.width() <= 0 || framebuffer.height() <= 0) {
        throw PngError("cannot encode an empty framebuffer (" +
                       std::to_string(framebuffer.width()) + "x" +
                       std::to_string(framebuffer.height()) + ") as PNG");
    }
    ErrorRecord record;
    WriteStructs structs(&record);
    if (!structs.created()) {
        throw PngError("cannot encode PNG: out of memory");
    }
    std::vector<std::uint8_t> bytes;
    Sink sink{&bytes};
    std::vector<png_byte> row(static_cast<std::size_t>(framebuffer.width()) * 4);
    png_set_write_fn(structs.png(), &sink, write_callback, flush_callback);
    if (guarded_write_rows(structs.png(), structs.info(), &framebuffer, row.data()) !=
        Stage::Done) {
        throw PngError(std::string("cannot encode PNG: ") + record.message.data());
    }
    return bytes;
}

void write_png(const std::string& path, const Framebuffer& framebuffer) {
    const std::vector<std::uint8_t> bytes = encode_png(framebuffer);
    File file(std::fopen(path.c_str(), "wb"));
    if (!file) {
        throw PngError("cannot open PNG file '" + path + "' for writing: " + std::strerror(errno));
    }
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size() ||
        std::fclose(file.release()) != 0) {
        throw PngError("cannot write PNG file '" + path + "': " + std::strerror(errno));
    }
}

Framebuffer decode_png(std::span<const std::uint8_t> data) {
    const std::string context = "cannot decode PNG data: ";
    check_signature(data.data(), data.size(), context);
    Source source;
    source.data = data.data();
    source.size = data.size();
    source.offset = signature_size;
    return decode(source, context);
}

Framebuffer read_png(const std::string& path) {
    File file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        throw PngError("cannot open PNG file '" + path + "': " + std::strerror(errno));
    }
    const std::string context = "cannot read PNG file '" + path + "': ";
    std::array<std::uint8_t, signature_size> signature{};
    const std::size_t got = std::fread(signature.data(), 1, signature.size(), file.get());
    if (got < signature.size() && std::ferror(file.get()) != 0) {
        throw PngError(context + "read error: " + std::strerror(errno));
    }
    check_signature(signature.data(), got, context);
    Source source;
    source.file = file.get();
    return decode(source, context);
}

} // namespace df
