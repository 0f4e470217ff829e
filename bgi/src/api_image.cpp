// Entry points: reading pixels back and images (getpixel, getimage, putimage, imagesize).
// An image is two unsigned shorts (width, height) and then width x height 32-bit logical
// colours, row by row: the same size on every page and palette.
#include "api.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace {

using df::bgi::State;
using df::bgi::state;

constexpr unsigned header_bytes = 4;

} // namespace

DFBGI_WEAK unsigned getpixel(int x, int y) {
    State& s = state();
    if (!df::bgi::require_open()) {
        return 0;
    }
    const int ax = s.viewport.left + x;
    const int ay = s.viewport.top + y;
    if (ax < 0 || ay < 0 || ax >= s.width || ay >= s.height) {
        return 0;
    }
    return static_cast<unsigned>(df::bgi::bgi_color_of(s.pixel(ax, ay)));
}

DFBGI_WEAK unsigned imagesize(int left, int top, int right, int bottom) {
    const auto w = static_cast<unsigned long long>(
                       std::llabs(static_cast<long long>(right) - static_cast<long long>(left))) +
                   1;
    const auto h = static_cast<unsigned long long>(
                       std::llabs(static_cast<long long>(bottom) - static_cast<long long>(top))) +
                   1;
    if (w > 65535 || h > 65535) {
        return 0xFFFFFFFFu;
    }
    const unsigned long long size = header_bytes + 4 * w * h;
    return size > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<unsigned>(size);
}

DFBGI_WEAK void getimage(int left, int top, int right, int bottom, void* bitmap) {
    State& s = state();
    if (bitmap == nullptr || !df::bgi::require_open()) {
        return;
    }
    const int x0 = std::min(left, right), x1 = std::max(left, right);
    const int y0 = std::min(top, bottom), y1 = std::max(top, bottom);
    if (x1 - x0 >= 65535 || y1 - y0 >= 65535) {
        s.result = grError;
        return;
    }
    const auto w = static_cast<std::uint16_t>(x1 - x0 + 1);
    const auto h = static_cast<std::uint16_t>(y1 - y0 + 1);
    auto* bytes = static_cast<unsigned char*>(bitmap);
    std::memcpy(bytes, &w, 2);
    std::memcpy(bytes + 2, &h, 2);
    s.flush();
    const df::Framebuffer& page = s.page();
    unsigned char* out = bytes + header_bytes;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const int ax = s.viewport.left + x, ay = s.viewport.top + y;
            const std::uint32_t v = ax >= 0 && ay >= 0 && ax < s.width && ay < s.height
                                        ? page.at(ax, ay)
                                        : df::bgi::logical_index_base;
            std::memcpy(out, &v, 4);
            out += 4;
        }
    }
}

DFBGI_WEAK void putimage(int left, int top, const void* bitmap, int op) {
    State& s = state();
    if (bitmap == nullptr || !df::bgi::require_open()) {
        return;
    }
    if (op < COPY_PUT || op > NOT_PUT) {
        s.result = grError;
        return;
    }
    const auto* bytes = static_cast<const unsigned char*>(bitmap);
    std::uint16_t w = 0, h = 0;
    std::memcpy(&w, bytes, 2);
    std::memcpy(&h, bytes + 2, 2);
    const auto put = static_cast<df::bgi::PutOp>(op);
    if (put == df::bgi::PutOp::Copy && s.receiving_named_segment()) {
        // Recorded as solid bars, one a run of equal colours in a row, so that a named segment
        // holds the image (and moves it); the view clips them as it clips putimage.
        s.record(State::Attributes::Color, [&](df::DisplayFile& f) {
            for (int row = 0; row < h; ++row) {
                const unsigned char* pixels =
                    bytes + header_bytes + 4 * static_cast<std::size_t>(row) * w;
                int column = 0;
                while (column < w) {
                    std::uint32_t v = 0;
                    std::memcpy(&v, pixels + 4 * static_cast<std::size_t>(column), 4);
                    int end = column + 1;
                    for (std::uint32_t next = 0; end < w; ++end) {
                        std::memcpy(&next, pixels + 4 * static_cast<std::size_t>(end), 4);
                        if (next != v) {
                            break;
                        }
                    }
                    const double x = static_cast<double>(left) + column;
                    const double y = static_cast<double>(top) + row;
                    f.set_fill(df::FillStyle::Solid, df::Color{v | 0xFF000000u});
                    f.bar(s.world(x - 0.5, y - 0.5), s.world(left + end - 0.5, y + 0.5));
                    column = end;
                }
            }
        });
        return;
    }
    s.raster_begin();
    // Clipped to the viewport when clipping is on, always to the screen.
    int cx0 = 0, cy0 = 0, cx1 = s.width - 1, cy1 = s.height - 1;
    if (s.viewport.clip) {
        cx0 = s.viewport.left;
        cy0 = s.viewport.top;
        cx1 = s.viewport.right;
        cy1 = s.viewport.bottom;
    }
    const auto colors = s.display_colors();
    df::Framebuffer& page = s.page();
    for (int row = 0; row < h; ++row) {
        const int ay = s.viewport.top + top + row;
        if (ay < cy0 || ay > cy1) {
            continue;
        }
        std::uint32_t* line = page.data() + static_cast<std::size_t>(ay) * page.stride();
        for (int column = 0; column < w; ++column) {
            const int ax = s.viewport.left + left + column;
            if (ax < cx0 || ax > cx1) {
                continue;
            }
            std::uint32_t v = 0;
            std::memcpy(&v, bytes + header_bytes + 4 * (static_cast<std::size_t>(row) * w + column),
                        4);
            line[ax] = df::bgi::combine(line[ax], v | 0xFF000000u, put, colors);
        }
    }
    s.raster_end();
    s.after_draw();
}
