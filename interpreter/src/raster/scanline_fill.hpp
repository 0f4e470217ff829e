// Scan-line polygon fill (edge table + active edge list) and the axis-aligned box fill.
// Algorithm: the seeds' scan-line fill (seed 001, "edge table"/"active edge table"; seed 000,
// "scan line polygon fill"). Edges are sorted once by their lower end; each row keeps the
// active edges sorted by their crossing x (insertion sort, nearly sorted from the row before)
// and fills between crossings by the even-odd or nonzero rule.
// Sampling: row y samples at y + 0.5, pixel x is in a run when x + 0.5 is. A centre exactly on
// an edge is decided as if it were moved right by e and down by e*e (e -> 0): on a left edge
// it is in, on a right edge out, on a horizontal top edge (larger y) in, on a bottom edge out.
// Polygons that share an edge therefore neither overlap nor leave a gap.
#pragma once

#include "raster/canvas.hpp"

#include <df/geometry.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace df::raster {

enum class FillRule : std::uint8_t { EvenOdd, NonZero };

// Pixels x0 … x1 (inclusive) of one device row.
struct PixelRun {
    int x0 = 0;
    int x1 = -1;
    friend bool operator==(const PixelRun&, const PixelRun&) = default;
};

// The edge table and active edge list of one polygon, walked row by row from the bottom of the
// clip box up. Keeps its buffers between polygons, so one scanner reused for many polygons
// allocates only while they grow.
//
// Input: one or several contours of device-space points, each closed implicitly (last point to
// first). A polygon with a coordinate that is not finite or whose magnitude exceeds
// max_coordinate is not drawn at all (below that bound no intermediate value can overflow).
// Rows outside the clip box are skipped; runs are clipped to it; all rounding to int happens
// after clamping in double.
class ScanlineScanner {
public:
    static constexpr double max_coordinate = 1e150;

    void reset(std::span<const std::span<const Point>> contours, FillRule rule, DeviceBox clip);

    // Moves to the next row that has runs. False when there is none left.
    bool next_row();
    // The current row and its runs: disjoint, increasing in x, inside the clip box.
    int row() const { return row_; }
    std::span<const PixelRun> runs() const { return {runs_.data(), run_count_}; }

private:
    struct Edge {
        double y_low;
        double y_high;
        double x_low; // x at y_low
        double dx;    // x_high - x_low
        double dy;    // y_high - y_low, > 0
        int winding;  // +1 if the contour runs up along this edge, -1 if down
    };
    struct Crossing {
        double x;
        std::uint32_t edge;
        int winding;
    };

    void add_contour(std::span<const Point> contour);
    void sort_active(std::size_t old);
    void make_runs();
    void add_run(double a, double b, int lo, int hi);
    int first_row_after(double y) const;

    std::vector<Edge> edges_;
    std::vector<Crossing> active_;
    std::vector<Crossing> merged_;
    std::vector<PixelRun> runs_; // room for the most runs a row can have
    std::size_t run_count_ = 0;
    std::size_t next_edge_ = 0;
    DeviceBox clip_{};
    FillRule rule_ = FillRule::EvenOdd;
    int row_ = 0;
    int next_row_ = 0;
};

// Calls emit(y, x0, x1) for every run of the polygon inside clip, row by row upward.
template <class EmitRun>
void scan_polygon(ScanlineScanner& scanner, std::span<const std::span<const Point>> contours,
                  FillRule rule, DeviceBox clip, EmitRun&& emit) {
    scanner.reset(contours, rule, clip);
    while (scanner.next_row()) {
        const int y = scanner.row();
        for (const PixelRun& run : scanner.runs()) {
            emit(y, run.x0, run.x1);
        }
    }
}

template <class EmitRun>
void scan_polygon(std::span<const std::span<const Point>> contours, FillRule rule, DeviceBox clip,
                  EmitRun&& emit) {
    ScanlineScanner scanner;
    scan_polygon(scanner, contours, rule, clip, emit);
}

// Fills the polygon made of the contours through canvas.span: every pixel at most once.
void fill_polygon(Canvas& canvas, std::span<const std::span<const Point>> contours, FillRule rule,
                  const Paint& paint);
void fill_polygon(Canvas& canvas, std::span<const Point> contour, FillRule rule,
                  const Paint& paint);

// The pixels of the axis-aligned box with corners a and b (in any order) by the same rule as
// fill_polygon of its four corners: columns with min x <= x + 0.5 < max x, rows with
// min y < y + 0.5 <= max y. A box with a non-finite corner is not drawn.
void fill_rect(Canvas& canvas, Point a, Point b, const Paint& paint);

} // namespace df::raster
