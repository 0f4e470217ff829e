// Scan-line polygon fill (edge table + active edge list) and the axis-aligned box fill.
// Algorithm: the seeds' scan-line fill (seed 001, "edge table"/"active edge table"; seed 000,
// "scan line polygon fill"). Edges are sorted once by their lower end; each row steps the
// active edges' crossings by 1/m in fixed point (giving the pixels the division would), keeps
// them sorted by pixel (insertion sort, nearly sorted from the row before) and fills between
// them by the even-odd or nonzero rule.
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
    // Edges whose ends lie within this of x = 0 are stepped from row to row in fixed point;
    // the others take a division every row.
    static constexpr double max_stepped_coordinate = 536870912.0; // 2^29

    void reset(std::span<const std::span<const Point>> contours, FillRule rule, DeviceBox clip);

    // Moves to the next row that has runs. False when there is none left.
    bool next_row();
    // Fills every remaining row's runs through canvas (opaque solid paint straight into its
    // rows), as next_row() and canvas.span would, without a call per row.
    void fill(Canvas& canvas, const Paint& paint);
    // The current row and its runs: disjoint, increasing in x, inside the clip box.
    int row() const { return row_; }
    std::span<const PixelRun> runs() const { return {runs_.data(), run_count_}; }

private:
    struct Edge {
        double y_low;
        double y_high;
        double x_low;  // x at y_low
        double dx;     // x_high - x_low
        double dy;     // y_high - y_low, > 0
        int first_row; // the rows whose centre yc has y_low < yc <= y_high, clipped
        int last_row;
        int winding;    // +1 if the contour runs up along this edge, -1 if down
        bool steppable; // |x| <= max_stepped_coordinate at both ends
    };
    // An active edge: its pixel on the current row and the fixed-point estimate that steps it
    // to the next (see scanline_fill.cpp for why the pixel it gives is the division's).
    struct Active {
        std::int64_t x_fixed; // about 2^32 (x - 0.5) at the current row centre
        std::int64_t step;    // about 2^32 dx / dy
        std::uint32_t margin; // x_fixed is trusted when farther than this from a multiple of 2^32
        int pixel;            // ceil(x - 0.5) clamped to the clip columns (one past them at most)
        int last_row;
        std::uint32_t edge;
    };

    Active first_crossing(std::uint32_t index, int y) const;
    int crossing_by_division(const Edge& e, int y) const;
    void add_contour(std::span<const Point> contour);
    bool step_active(Active* active, std::size_t count, int y) const;
    bool change_active(int y);
    void sort_active();
    template <class EmitRun>
    bool emit_runs(const Active* active, std::size_t n, int y, EmitRun& emit) const;
    enum class RowsWanted : std::uint8_t { First, All };
    template <class EmitRun>
    bool scan(EmitRun& emit, RowsWanted wanted);

    std::vector<Edge> edges_;
    std::vector<Active> active_;
    std::vector<PixelRun> runs_; // room for the most runs a row can have
    std::size_t run_count_ = 0;
    std::size_t next_edge_ = 0;
    DeviceBox clip_{};
    FillRule rule_ = FillRule::EvenOdd;
    int row_ = 0;
    int next_row_ = 0;
    int first_end_ = 0;  // the smallest last_row in active_ (INT_MAX when it is empty)
    int next_start_ = 0; // the first_row of edges_[next_edge_] (INT_MAX past the last)
    int next_event_ = 0; // the first row on which an edge ends or starts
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
