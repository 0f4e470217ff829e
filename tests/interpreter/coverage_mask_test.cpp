// Front-to-back painting through a coverage mask: the runs a span is given against a plain
// array of covered pixels, and a Canvas painting behind what is already there.
#include "raster/canvas.hpp"
#include "raster/coverage_mask.hpp"

#include "splitmix64.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

using df::Color;
using df::Framebuffer;
using df::raster::Canvas;
using df::raster::CoverageMask;
using df::raster::DeviceBox;

namespace {

using Run = std::pair<int, int>;

// The oracle: the maximal runs of x0 … x1 not yet covered, then all of them covered.
std::vector<Run> oracle_cover(std::vector<char>& covered, int x0, int x1) {
    std::vector<Run> runs;
    for (int x = x0; x <= x1; ++x) {
        if (covered[static_cast<std::size_t>(x)] != 0) {
            continue;
        }
        if (!runs.empty() && runs.back().second == x - 1) {
            runs.back().second = x;
        } else {
            runs.emplace_back(x, x);
        }
    }
    for (int x = x0; x <= x1; ++x) {
        covered[static_cast<std::size_t>(x)] = 1;
    }
    return runs;
}

std::vector<Run> mask_cover(CoverageMask& mask, int y, int x0, int x1) {
    std::vector<Run> runs;
    mask.cover(y, x0, x1, [&](int a, int b) { runs.emplace_back(a, b); });
    return runs;
}

// A frame one row high on a colour no span uses, and a canvas painting behind through a mask
// of that row.
struct RowBehind {
    Framebuffer frame;
    Canvas canvas;
    CoverageMask mask;

    explicit RowBehind(int width) : frame(width, 1, df::Color{0xFF123456u}), canvas(frame.view()) {
        mask.reset(width, 0, 0);
        canvas.paint_behind(&mask);
    }
};

// Row 0 of a frame as text: the letter of each pixel's colour.
std::string row_text(const Framebuffer& frame, const std::vector<std::pair<Color, char>>& key) {
    std::string text;
    for (int x = 0; x < frame.width(); ++x) {
        char c = '?';
        for (const auto& [colour, letter] : key) {
            if (frame.at(x, 0) == colour.argb) {
                c = letter;
            }
        }
        text += c;
    }
    return text;
}

} // namespace

TEST_CASE("A coverage mask gives each span exactly its uncovered runs, in order, and covers it") {
    df_test::SplitMix64 rng{20261213};
    for (int trial = 0; trial < 400; ++trial) {
        const int width = 1 + static_cast<int>(rng.next() % 300);
        const int rows = 1 + static_cast<int>(rng.next() % 3);
        const int first_row = static_cast<int>(rng.next() % 5) - 2;
        CoverageMask mask;
        mask.reset(width, first_row, first_row + rows - 1);
        std::vector<std::vector<char>> covered(static_cast<std::size_t>(rows),
                                               std::vector<char>(static_cast<std::size_t>(width)));
        for (int span = 0; span < 60; ++span) {
            const int y = first_row + static_cast<int>(rng.next() % static_cast<unsigned>(rows));
            // Short spans, spans across words and spans of the whole row.
            int x0 = static_cast<int>(rng.next() % static_cast<unsigned>(width));
            int x1 = rng.next() % 4 == 0
                         ? width - 1
                         : std::min(width - 1, x0 + static_cast<int>(rng.next() % 150));
            if (rng.next() % 8 == 0) {
                x0 = 0;
            }
            CAPTURE(trial, width, y, x0, x1);
            REQUIRE(mask_cover(mask, y, x0, x1) ==
                    oracle_cover(covered[static_cast<std::size_t>(y - first_row)], x0, x1));
        }
        for (int y = first_row; y < first_row + rows; ++y) {
            for (int x = 0; x < width; ++x) {
                REQUIRE(mask.covered(x, y) == (covered[static_cast<std::size_t>(y - first_row)]
                                                      [static_cast<std::size_t>(x)] != 0));
            }
        }
    }
}

TEST_CASE("A span hidden behind covered pixels is not painted, and one with nothing in front is "
          "painted in one run") {
    CoverageMask mask;
    mask.reset(200, 0, 0);
    CHECK(mask_cover(mask, 0, 10, 149) == std::vector<Run>{{10, 149}});
    CHECK(mask_cover(mask, 0, 64, 127).empty());
    CHECK(mask_cover(mask, 0, 0, 199) == (std::vector<Run>{{0, 9}, {150, 199}}));
    CHECK(mask_cover(mask, 0, 0, 199).empty());
}

TEST_CASE("A canvas painting behind keeps what is in front: the later spans first, then the "
          "earlier ones only where nothing lies") {
    const Color a{0xFFAA0000u};
    const Color b{0xFF00BB00u};
    const Color c{0xFF0000CCu};
    const Color bg{0xFF000000u};
    RowBehind row(24);
    Canvas& canvas = row.canvas;
    // Drawn in order these would be: a over 2 … 13, then b over 8 … 19, then c over 0 … 4.
    canvas.span(0, 0, 4, c);
    canvas.span(0, 8, 19, b);
    canvas.span(0, 2, 13, a);
    canvas.span(0, 0, 23, bg); // the clear, behind everything
    canvas.paint_behind(nullptr);
    CHECK(row_text(row.frame, {{a, 'a'}, {b, 'b'}, {c, 'c'}, {bg, '.'}}) ==
          "cccccaaabbbbbbbbbbbb....");
    CHECK(canvas.coverage() == nullptr);
}

TEST_CASE("A patterned span painted behind takes the pattern's colours where it shows") {
    const Color ink{0xFFFFFFFFu};
    const Color paper{0xFF000000u};
    const Color front{0xFF00FF00u};
    RowBehind row(16);
    Canvas& canvas = row.canvas;
    canvas.span(0, 4, 7, front);
    // Every row of the pattern 0b10101010: ink on even columns.
    canvas.span(0, 0, 15, df::raster::Paint::with_pattern(ink, paper, 0xAAAAAAAAAAAAAAAAull));
    canvas.paint_behind(nullptr);
    CHECK(row_text(row.frame, {{ink, '#'}, {paper, '.'}, {front, 'f'}}) == "#.#.ffff#.#.#.#.");
}
