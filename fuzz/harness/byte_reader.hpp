// ByteReader: the fuzzer's input read as a stream of small decisions. Past the end every read
// gives zero, so every input decodes to something and short inputs stay meaningful.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>

namespace df::fuzz {

class ByteReader {
public:
    explicit ByteReader(std::span<const std::uint8_t> data) : data_(data) {}

    bool empty() const { return position_ >= data_.size(); }

    std::uint8_t byte() { return empty() ? 0 : data_[position_++]; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (std::uint32_t{u16()} << 16); }
    std::uint64_t u64() { return static_cast<std::uint64_t>(u32()) | (std::uint64_t{u32()} << 32); }

    // One of n choices (n >= 1).
    std::size_t below(std::size_t n) { return byte() % n; }

    template <class T, std::size_t N>
    T pick(const std::array<T, N>& table) {
        return table[below(N)];
    }

    // A number as a coordinate, radius, angle or matrix entry: mostly small values near the
    // frame, often one of the values that break arithmetic, now and then any 64-bit pattern
    // (NaN payloads, denormals).
    double number() {
        const std::uint8_t kind = byte();
        if (kind < 128) {
            return static_cast<double>(static_cast<std::int8_t>(byte())) * 0.5 + (kind & 3) * 0.125;
        }
        if (kind < 240) {
            return pick(interesting_numbers);
        }
        const std::uint64_t bits = u64();
        double value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }

    static constexpr std::array<double, 44> interesting_numbers{
        0.0,
        -0.0,
        0.5,
        -0.5,
        1.0,
        -1.0,
        0.49999999999999994,
        2.5,
        63.5,
        64.0,
        360.0,
        -360.0,
        720.0,
        2147483647.0,
        2147483648.0,
        -2147483648.0,
        -2147483649.0,
        4294967296.0,
        9007199254740992.0,
        9223372036854775808.0,
        16383.5,
        16384.0,
        65536.0,
        1e6,
        -1e6,
        1e7,
        3e9,
        1e9,
        1e12,
        -1e12,
        4.5e15,
        1e18,
        -1e18,
        1e100,
        1e300,
        -1e300,
        std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max(),
        std::numeric_limits<double>::min(),
        std::numeric_limits<double>::denorm_min(),
        1e-300,
        std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(),
    };

private:
    std::span<const std::uint8_t> data_;
    std::size_t position_ = 0;
};

} // namespace df::fuzz
