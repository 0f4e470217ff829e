// Entry points: WinBGIm's image files (readimagefile, writeimagefile: BMP, and PNG by the name's
// extension) and printimage (no printer here). Coordinates are viewport-relative like every
// other BGI coordinate; INT_MAX for right and bottom means "to the screen's edge" when
// writing, "the image's own size" when reading.
#include "api.hpp"
#include "bmp.hpp"

#include <df/png.hpp>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using df::bgi::State;
using df::bgi::state;

bool png_name(const std::string& name) {
    if (name.size() < 4) {
        return false;
    }
    std::string tail = name.substr(name.size() - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(),
                   [](unsigned char c) { return static_cast<char>(c | 0x20); });
    return tail == ".png";
}

void say(const char* function, const std::string& file, const std::string& why) {
    std::fprintf(stderr, "dfbgi: %s: %s: %s\n", function, file.c_str(), why.c_str());
}

// The BGI colour a pixel of an image file becomes: the palette index showing exactly that
// colour now (as WinBGIm's getpixel answers), else the RGB colour.
df::bgi::Logical logical_of_rgb(std::uint32_t argb, const std::array<std::uint32_t, 16>& shown) {
    const std::uint32_t rgb = argb & 0x00FFFFFFu;
    for (std::size_t i = 0; i < shown.size(); ++i) {
        if ((shown[i] & 0x00FFFFFFu) == rgb) {
            return df::bgi::logical_index_base | static_cast<std::uint32_t>(i);
        }
    }
    const std::uint32_t r = rgb >> 16, g = (rgb >> 8) & 0xFFu, b = rgb & 0xFFu;
    return df::bgi::logical_color(static_cast<int>(df::bgi::rgb_flag | (b << 16) | (g << 8) | r));
}

} // namespace

DFBGI_WEAK void writeimagefile(const char* filename, int left, int top, int right, int bottom,
                               int active, void*) {
    State& s = state();
    if (!df::bgi::require_open()) {
        return;
    }
    if (filename == nullptr || *filename == '\0') {
        s.result = grError; // WinBGIm would ask for a name in a dialog
        return;
    }
    // Absolute, in 64 bits (INT_MAX plus the viewport's origin), then onto the screen.
    const auto absolute = [](int v, int origin) {
        return static_cast<long long>(v) + origin;
    };
    long long x0 = absolute(left, s.viewport.left), x1 = absolute(right, s.viewport.left);
    long long y0 = absolute(top, s.viewport.top), y1 = absolute(bottom, s.viewport.top);
    if (x0 > x1) {
        std::swap(x0, x1);
    }
    if (y0 > y1) {
        std::swap(y0, y1);
    }
    x0 = std::max(x0, 0LL);
    y0 = std::max(y0, 0LL);
    x1 = std::min(x1, static_cast<long long>(s.width - 1));
    y1 = std::min(y1, static_cast<long long>(s.height - 1));
    if (x0 > x1 || y0 > y1) {
        s.result = grError;
        return;
    }
    const df::Framebuffer page = s.displayed_page(active != 0 ? s.active_page : s.visual_page);
    df::Framebuffer part(static_cast<int>(x1 - x0 + 1), static_cast<int>(y1 - y0 + 1));
    for (int r = 0; r < part.height(); ++r) {
        for (int x = 0; x < part.width(); ++x) {
            part.data()[static_cast<std::ptrdiff_t>(r) * part.stride() + x] =
                page.at(static_cast<int>(x0) + x, static_cast<int>(y0) + r);
        }
    }
    const std::string name = filename;
    try {
        if (png_name(name)) {
            df::write_png(name, part);
            return;
        }
        const std::vector<std::uint8_t> bytes = df::bgi::encode_bmp(part);
        std::ofstream out(name, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            throw std::runtime_error("cannot write the file");
        }
    } catch (const std::exception& error) {
        say("writeimagefile", name, error.what());
        s.result = grIOerror;
    }
}

DFBGI_WEAK void readimagefile(const char* filename, int left, int top, int right, int bottom) {
    State& s = state();
    if (!df::bgi::require_open()) {
        return;
    }
    if (filename == nullptr || *filename == '\0') {
        s.result = grError;
        return;
    }
    const std::string name = filename;
    std::ifstream in(name, std::ios::binary);
    if (!in) {
        say("readimagefile", name, "cannot open the file");
        s.result = grFileNotFound;
        return;
    }
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                          std::istreambuf_iterator<char>()};
    std::optional<df::Framebuffer> image;
    std::string why;
    if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
        bytes[3] == 'G') {
        try {
            image = df::decode_png(bytes);
        } catch (const std::exception& error) {
            why = error.what();
        }
    } else {
        image = df::bgi::decode_bmp(bytes, why);
    }
    if (!image) {
        say("readimagefile", name, why);
        s.result = grError;
        return;
    }
    // The destination rectangle, absolute, in 64 bits; the image is scaled to it (nearest
    // pixel centre).
    const long long w = image->width(), h = image->height();
    long long x0 = static_cast<long long>(left) + s.viewport.left;
    long long y0 = static_cast<long long>(top) + s.viewport.top;
    long long x1 = right == INT_MAX ? x0 + w - 1 : static_cast<long long>(right) + s.viewport.left;
    long long y1 = bottom == INT_MAX ? y0 + h - 1 : static_cast<long long>(bottom) + s.viewport.top;
    if (x0 > x1) {
        std::swap(x0, x1);
    }
    if (y0 > y1) {
        std::swap(y0, y1);
    }
    const long long dw = x1 - x0 + 1, dh = y1 - y0 + 1;
    long long cx0 = 0, cy0 = 0, cx1 = s.width - 1, cy1 = s.height - 1;
    if (s.viewport.clip) {
        cx0 = s.viewport.left;
        cy0 = s.viewport.top;
        cx1 = s.viewport.right;
        cy1 = s.viewport.bottom;
    }
    s.raster_begin();
    const auto shown = s.display_colors();
    df::Framebuffer& page = s.page();
    for (long long y = std::max(y0, cy0); y <= std::min(y1, cy1); ++y) {
        const long long sy = ((2 * (y - y0) + 1) * h) / (2 * dh);
        std::uint32_t* row = page.data() + static_cast<std::ptrdiff_t>(y) * page.stride();
        for (long long x = std::max(x0, cx0); x <= std::min(x1, cx1); ++x) {
            const long long sx = ((2 * (x - x0) + 1) * w) / (2 * dw);
            row[x] = logical_of_rgb(image->at(static_cast<int>(sx), static_cast<int>(sy)), shown);
        }
    }
    s.raster_end();
    s.after_draw();
}

// There is no printer here: the call is accepted, says so once on stderr, and prints nothing.
DFBGI_WEAK void printimage(const char*, double, double, double, int, int, int, int, int, void*) {
    static bool said = false;
    if (!said) {
        said = true;
        std::fprintf(stderr, "dfbgi: printimage: there is no printer here; nothing is printed "
                             "(writeimagefile saves the picture as a BMP file)\n");
    }
}
