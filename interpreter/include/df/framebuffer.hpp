// Framebuffer: 32-bit ARGB pixels (SDL_PIXELFORMAT_ARGB8888 / Cairo ARGB32 byte order) with a
// stride; PixelView, a non-owning window onto such memory; Frame, the double buffer.
#pragma once

#include <df/color.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace df {

// A non-owning view of pixels. Row 0 is the top row of the picture; stride is in pixels.
struct PixelView {
    std::uint32_t* pixels = nullptr;
    int width = 0;
    int height = 0;
    std::ptrdiff_t stride = 0;

    std::uint32_t* row(int r) const { return pixels + static_cast<std::ptrdiff_t>(r) * stride; }
    std::uint32_t& at(int x, int r) const { return row(r)[x]; }
};

class Framebuffer {
public:
    Framebuffer() = default;
    Framebuffer(int width, int height, Color fill = colors::black);

    int width() const { return width_; }
    int height() const { return height_; }
    std::ptrdiff_t stride() const { return width_; }
    std::uint32_t* data() { return pixels_.data(); }
    const std::uint32_t* data() const { return pixels_.data(); }
    PixelView view() { return {pixels_.data(), width_, height_, width_}; }

    // Pixel at column x of row r (row 0 at the top).
    std::uint32_t at(int x, int r) const {
        return pixels_[static_cast<std::size_t>(r) * static_cast<std::size_t>(width_) +
                       static_cast<std::size_t>(x)];
    }
    void resize(int width, int height, Color fill = colors::black);
    void clear(Color color);

    friend bool operator==(const Framebuffer&, const Framebuffer&) = default;

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint32_t> pixels_;
};

// Double buffering: rendering goes into back(); swap() makes it the front. The front is never
// written while the back is drawn.
class Frame {
public:
    Frame() = default;
    Frame(int width, int height) { resize(width, height); }

    Framebuffer& back() { return buffers_[back_]; }
    const Framebuffer& front() const { return buffers_[1 - back_]; }
    void swap() { back_ = 1 - back_; }
    void resize(int width, int height);
    int width() const { return buffers_[0].width(); }
    int height() const { return buffers_[0].height(); }

private:
    Framebuffer buffers_[2];
    int back_ = 0;
};

} // namespace df
