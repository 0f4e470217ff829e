// Framebuffer and Frame: allocation, clearing and swapping.
#include <df/framebuffer.hpp>

#include <algorithm>
#include <stdexcept>

namespace df {

Framebuffer::Framebuffer(int width, int height, Color fill) {
    resize(width, height, fill);
}

void Framebuffer::resize(int width, int height, Color fill) {
    if (width < 0 || height < 0) {
        throw std::invalid_argument("framebuffer size must not be negative");
    }
    width_ = width;
    height_ = height;
    pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill.argb);
}

void Framebuffer::clear(Color color) {
    std::fill(pixels_.begin(), pixels_.end(), color.argb);
}

void Frame::resize(int width, int height) {
    buffers_[0].resize(width, height);
    buffers_[1].resize(width, height);
}

} // namespace df
