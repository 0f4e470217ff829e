// dfstrip: puts PNG frames side by side into one PNG strip (the README's picture of the demo,
// the animations of docs/gallery.md), optionally at half size (each output pixel the average of
// a 2x2 block).
#include <df/png.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

df::Framebuffer half_size(const df::Framebuffer& in) {
    df::Framebuffer out(std::max(1, in.width() / 2), std::max(1, in.height() / 2));
    std::uint32_t* pixels = out.data();
    for (int r = 0; r < out.height(); ++r) {
        for (int x = 0; x < out.width(); ++x) {
            std::uint32_t result = 0;
            for (int shift = 0; shift < 32; shift += 8) {
                std::uint32_t sum = 0;
                for (int dy = 0; dy < 2; ++dy) {
                    for (int dx = 0; dx < 2; ++dx) {
                        const int sx = std::min(2 * x + dx, in.width() - 1);
                        const int sy = std::min(2 * r + dy, in.height() - 1);
                        sum += (in.at(sx, sy) >> shift) & 0xFF;
                    }
                }
                result |= ((sum + 2) / 4) << shift;
            }
            pixels[static_cast<std::size_t>(r) * static_cast<std::size_t>(out.width()) +
                   static_cast<std::size_t>(x)] = result;
        }
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"dfstrip: PNG frames side by side in one PNG"};
    std::string output;
    std::vector<std::string> inputs;
    bool half = false;
    int gap = 4;
    std::uint32_t gap_color = df::colors::black.argb;
    app.add_option("OUTPUT", output, "the strip to write")->required();
    app.add_option("FRAMES", inputs, "the frames, left to right")->required();
    app.add_flag("--half", half, "scale each frame to half its size");
    app.add_option("--gap", gap, "pixels between frames")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    // Frames on a black background need another colour between them to be told apart.
    app.add_option("--gap-color", gap_color, "the colour between frames, 0xAARRGGBB")
        ->type_name("0xAARRGGBB")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try {
        std::vector<df::Framebuffer> frames;
        for (const std::string& path : inputs) {
            frames.push_back(half ? half_size(df::read_png(path)) : df::read_png(path));
        }
        int width = gap * static_cast<int>(frames.size() - 1);
        int height = 0;
        for (const df::Framebuffer& f : frames) {
            width += f.width();
            height = std::max(height, f.height());
        }
        df::Framebuffer strip(width, height, df::Color{gap_color});
        int left = 0;
        for (const df::Framebuffer& f : frames) {
            for (int r = 0; r < f.height(); ++r) {
                std::copy_n(f.data() + static_cast<std::ptrdiff_t>(r) * f.stride(), f.width(),
                            strip.data() + static_cast<std::ptrdiff_t>(r) * strip.stride() + left);
            }
            left += f.width() + gap;
        }
        df::write_png(output, strip);
        fmt::print("dfstrip: {} frames → {} ({}x{})\n", frames.size(), output, width, height);
    } catch (const df::PngError& error) {
        fmt::print(stderr, "dfstrip: {}\n", error.what());
        return 1;
    }
    return 0;
}
