// The BMP writer and reader (see bmp.hpp). Every read of the file's bytes is bounds-checked
// against its size, so a hostile or truncated file gives an error, never a read past the end.
#include "bmp.hpp"

#include <cstddef>

namespace df::bgi {

namespace {

constexpr int max_side = 16384;

void put16(std::vector<std::uint8_t>& out, std::uint32_t v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
    out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFFu));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    put16(out, v & 0xFFFFu);
    put16(out, v >> 16);
}

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> data) : data_(data) {}
    bool has(std::size_t offset, std::size_t count) const {
        return offset <= data_.size() && count <= data_.size() - offset;
    }
    std::uint32_t u8(std::size_t offset) const { return data_[offset]; }
    std::uint32_t u16(std::size_t offset) const { return u8(offset) | (u8(offset + 1) << 8); }
    std::uint32_t u32(std::size_t offset) const { return u16(offset) | (u16(offset + 2) << 16); }

private:
    std::span<const std::uint8_t> data_;
};

} // namespace

std::vector<std::uint8_t> encode_bmp(const Framebuffer& picture) {
    const auto width = static_cast<std::uint32_t>(picture.width());
    const auto height = static_cast<std::uint32_t>(picture.height());
    const std::uint32_t row_bytes = (width * 3 + 3) & ~3u;
    const std::uint32_t pixel_bytes = row_bytes * height;
    std::vector<std::uint8_t> out;
    out.reserve(54 + pixel_bytes);
    out.push_back('B');
    out.push_back('M');
    put32(out, 54 + pixel_bytes);
    put32(out, 0);
    put32(out, 54); // the pixels' offset
    put32(out, 40); // BITMAPINFOHEADER
    put32(out, width);
    put32(out, height); // positive: bottom-up
    put16(out, 1);
    put16(out, 24);
    put32(out, 0); // BI_RGB
    put32(out, pixel_bytes);
    put32(out, 2835); // 72 dpi
    put32(out, 2835);
    put32(out, 0);
    put32(out, 0);
    for (int r = picture.height() - 1; r >= 0; --r) {
        for (int x = 0; x < picture.width(); ++x) {
            const std::uint32_t v = picture.at(x, r);
            out.push_back(static_cast<std::uint8_t>(v & 0xFFu));
            out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFFu));
            out.push_back(static_cast<std::uint8_t>((v >> 16) & 0xFFu));
        }
        for (std::uint32_t pad = width * 3; pad < row_bytes; ++pad) {
            out.push_back(0);
        }
    }
    return out;
}

std::optional<Framebuffer> decode_bmp(std::span<const std::uint8_t> data, std::string& why) {
    const Reader in(data);
    if (!in.has(0, 26) || in.u8(0) != 'B' || in.u8(1) != 'M') {
        why = "not a BMP file";
        return std::nullopt;
    }
    const std::uint32_t pixels_at = in.u32(10);
    const std::uint32_t header = in.u32(14);
    if (header != 40 && header != 52 && header != 56 && header != 108 && header != 124) {
        why = "a BMP header of " + std::to_string(header) + " bytes is not read here";
        return std::nullopt;
    }
    if (!in.has(14, header)) {
        why = "the BMP file is truncated";
        return std::nullopt;
    }
    const auto width = static_cast<std::int32_t>(in.u32(18));
    const auto signed_height = static_cast<std::int32_t>(in.u32(22));
    const std::uint32_t bits = in.u16(28);
    const std::uint32_t compression = in.u32(30);
    const bool top_down = signed_height < 0;
    const std::int64_t height = top_down ? -static_cast<std::int64_t>(signed_height)
                                         : static_cast<std::int64_t>(signed_height);
    if (width <= 0 || height <= 0 || width > max_side || height > max_side) {
        why = "a BMP of " + std::to_string(width) + " x " + std::to_string(height) +
              " pixels is not read here (1 to 16384 a side)";
        return std::nullopt;
    }
    if (bits != 1 && bits != 4 && bits != 8 && bits != 24 && bits != 32) {
        why = "a BMP of " + std::to_string(bits) + " bits a pixel is not read here";
        return std::nullopt;
    }
    if (compression == 3) {
        // BI_BITFIELDS: only the masks of plain BGRA, at offset 54 (right after a 40-byte
        // header, or inside a longer one).
        const std::size_t masks = 54;
        if (bits != 32 || !in.has(masks, 12) || in.u32(masks) != 0x00FF0000u ||
            in.u32(masks + 4) != 0x0000FF00u || in.u32(masks + 8) != 0x000000FFu) {
            why = "a BMP with colour masks other than 8-bit BGR is not read here";
            return std::nullopt;
        }
    } else if (compression != 0) {
        why = "a compressed BMP (RLE, JPEG, PNG) is not read here";
        return std::nullopt;
    }
    std::vector<std::uint32_t> table;
    if (bits <= 8) {
        std::uint32_t count = in.u32(46);
        if (count == 0 || count > (1u << bits)) {
            count = 1u << bits;
        }
        const std::size_t table_at = 14 + std::size_t{header};
        if (!in.has(table_at, std::size_t{count} * 4)) {
            why = "the BMP file is truncated";
            return std::nullopt;
        }
        for (std::uint32_t i = 0; i < count; ++i) {
            table.push_back(0xFF000000u | (in.u32(table_at + 4 * i) & 0x00FFFFFFu));
        }
        table.resize(std::size_t{1} << bits, 0xFF000000u);
    }
    const std::size_t row_bytes = ((static_cast<std::size_t>(width) * bits + 31) / 32) * 4;
    if (!in.has(pixels_at, row_bytes * static_cast<std::size_t>(height))) {
        why = "the BMP file is truncated";
        return std::nullopt;
    }
    Framebuffer picture(width, static_cast<int>(height));
    for (std::int64_t row = 0; row < height; ++row) {
        const std::size_t at = pixels_at + static_cast<std::size_t>(row) * row_bytes;
        const auto r = static_cast<int>(top_down ? row : height - 1 - row);
        std::uint32_t* out = picture.data() + static_cast<std::ptrdiff_t>(r) * picture.stride();
        for (std::int32_t x = 0; x < width; ++x) {
            const auto ux = static_cast<std::size_t>(x);
            if (bits == 24 || bits == 32) {
                const std::size_t p = at + ux * (bits / 8);
                out[x] = 0xFF000000u | (in.u8(p + 2) << 16) | (in.u8(p + 1) << 8) | in.u8(p);
                continue;
            }
            const std::size_t bit = ux * bits;
            const std::uint32_t byte = in.u8(at + bit / 8);
            const std::uint32_t shift = 8 - bits - static_cast<std::uint32_t>(bit % 8);
            out[x] = table[(byte >> shift) & ((1u << bits) - 1)];
        }
    }
    return picture;
}

} // namespace df::bgi
