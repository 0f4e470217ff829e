// render_range: drawing a segment's instructions piece by piece, with the playback state carried
// from piece to piece, gives the very pixels render() gives for the whole segment.
#include "splitmix64.hpp"

#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/interpreter.hpp>

#include <catch2/catch.hpp>

#include <cstdint>

namespace {

df::DisplayFile random_segment(std::uint64_t seed, int count) {
    df_test::SplitMix64 random{seed};
    const auto coordinate = [&] {
        return static_cast<double>(random.next() % 90) + 0.25;
    };
    df::DisplayFile file;
    for (int i = 0; i < count; ++i) {
        switch (random.next() % 9) {
        case 0:
            file.set_color(df::bgi_palette[random.next() % 16].color);
            break;
        case 1:
            file.set_line_style(static_cast<df::LineStyle>(random.next() % 4));
            break;
        case 2:
            file.set_fill(static_cast<df::FillStyle>(1 + random.next() % 12),
                          df::bgi_palette[random.next() % 16].color);
            break;
        case 3:
            file.move({coordinate(), coordinate()});
            break;
        case 4:
        case 5:
            file.line({coordinate(), coordinate()});
            break;
        case 6:
            file.bar({coordinate(), coordinate()}, {coordinate(), coordinate()});
            break;
        case 7:
            file.circle({coordinate(), coordinate()}, coordinate() / 4);
            break;
        default:
            file.set_line_width(1 + 2 * static_cast<std::uint32_t>(random.next() % 2));
            break;
        }
    }
    return file;
}

} // namespace

TEST_CASE("render_range in pieces with the state carried over gives render()'s pixels") {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        CAPTURE(seed);
        const df::DisplayFile file = random_segment(seed, 120);
        df::View view;
        view.width = 96;
        view.height = 80;
        df::Framebuffer whole;
        df::render(file, view, whole);

        df::Framebuffer pieces(view.width, view.height, view.background);
        df::PlaybackState state;
        const std::size_t size = file.segment(df::unnamed_segment)->size;
        const std::size_t step = 1 + seed % 7;
        for (std::size_t first = 0; first < size; first += step) {
            df::render_range(file, view, df::unnamed_segment, first, first + step, state,
                             pieces.view());
        }
        CHECK(pieces == whole);
        CHECK(state.attributes == file.current_attributes());
    }
}

TEST_CASE("render_range walks a range it cannot draw, so the state after it is right") {
    df::DisplayFile file;
    file.set_color(df::colors::red);
    file.move({5, 5});
    df::View view;
    view.width = 0;
    view.height = 0;
    df::Framebuffer target(4, 4);
    df::PlaybackState state;
    df::render_range(file, view, df::unnamed_segment, 0, 10, state, target.view());
    CHECK(state.attributes.color == df::colors::red);
    CHECK(state.pen == df::Point{5, 5});
}
