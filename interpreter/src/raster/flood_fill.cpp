// Flood fill and boundary fill: a scan-line seed fill with an explicit stack of run seeds.
// Algorithm: the seeds' flood fill / boundary fill (seed 001, experiment 4; seed 000 T_F2 notes
// that the recursive 4-neighbour version overflows the stack on large areas), done run by run:
// a popped seed grows into the maximal run of unvisited region pixels on its row, which is
// painted and marked, and one seed is pushed per run of region pixels on the rows above and
// below. Invariant: a run of region pixels is visited all at once or not at all, so the
// membership of an unvisited pixel is read from its unchanged color.
#include "raster/flood_fill.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace df::raster {

namespace {

// One bit per pixel of the clip box.
class VisitedMap {
public:
    explicit VisitedMap(const DeviceBox& box)
        : x0_(box.x0), y0_(box.y0),
          words_per_row_((static_cast<std::size_t>(box.x1 - box.x0) + 64) / 64),
          bits_(words_per_row_ * static_cast<std::size_t>(box.y1 - box.y0 + 1), 0) {}

    bool test(int x, int y) const {
        const std::size_t i = index(x);
        return (row(y)[i / 64] >> (i % 64)) & 1u;
    }
    void set_run(int x_first, int x_last, int y) {
        std::uint64_t* words = row(y);
        for (std::size_t i = index(x_first), end = index(x_last) + 1; i < end;) {
            const std::size_t bit = i % 64;
            const std::size_t count = std::min<std::size_t>(64 - bit, end - i);
            const std::uint64_t mask =
                count == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << count) - 1) << bit;
            words[i / 64] |= mask;
            i += count;
        }
    }

private:
    std::size_t index(int x) const { return static_cast<std::size_t>(x - x0_); }
    const std::uint64_t* row(int y) const {
        return bits_.data() + static_cast<std::size_t>(y - y0_) * words_per_row_;
    }
    std::uint64_t* row(int y) {
        return bits_.data() + static_cast<std::size_t>(y - y0_) * words_per_row_;
    }

    int x0_;
    int y0_;
    std::size_t words_per_row_;
    std::vector<std::uint64_t> bits_;
};

// A pixel to grow a run from, and the run of the row it was found from (its parent), whose
// pixels are all visited: scanning back into the parent row can skip them.
struct Seed {
    int x;
    int y;
    int parent_y;
    int parent_left;
    int parent_right;
};

template <class InRegion>
std::size_t fill_region(Canvas& canvas, int seed_x, int seed_y, const Paint& paint,
                        Connectivity connectivity, InRegion in_region) {
    const DeviceBox clip = canvas.clip();
    if (!clip.contains(seed_x, seed_y) || !in_region(canvas.pixel(seed_x, seed_y))) {
        return 0;
    }
    VisitedMap visited(clip);
    const auto open = [&](const std::uint32_t* row, int x, int y) {
        return in_region(row[x]) && !visited.test(x, y);
    };
    const int reach = connectivity == Connectivity::Eight ? 1 : 0;
    std::size_t painted = 0;
    std::vector<Seed> stack{{seed_x, seed_y, seed_y, 1, 0}};
    while (!stack.empty()) {
        const Seed seed = stack.back();
        stack.pop_back();
        const std::uint32_t* row = canvas.row(seed.y);
        if (!open(row, seed.x, seed.y)) {
            continue; // its run was reached from another side meanwhile
        }
        int left = seed.x;
        while (left > clip.x0 && open(row, left - 1, seed.y)) {
            --left;
        }
        int right = seed.x;
        while (right < clip.x1 && open(row, right + 1, seed.y)) {
            ++right;
        }
        visited.set_run(left, right, seed.y);
        canvas.span(seed.y, left, right, paint);
        painted += static_cast<std::size_t>(right - left + 1);

        const int scan_first = std::max(left - reach, clip.x0);
        const int scan_last = std::min(right + reach, clip.x1);
        const auto scan = [&](int y, int first, int last) {
            const std::uint32_t* next = canvas.row(y);
            for (int x = first; x <= last; ++x) {
                if (open(next, x, y)) {
                    stack.push_back({x, y, seed.y, left, right});
                    while (x < last && open(next, x + 1, y)) {
                        ++x;
                    }
                }
            }
        };
        for (const int y : {seed.y - 1, seed.y + 1}) {
            if (y < clip.y0 || y > clip.y1) {
                continue;
            }
            if (y == seed.parent_y) {
                scan(y, scan_first, std::min(scan_last, seed.parent_left - 1));
                scan(y, std::max(scan_first, seed.parent_right + 1), scan_last);
            } else {
                scan(y, scan_first, scan_last);
            }
        }
    }
    return painted;
}

// The pixel a device point names, if it lies in the clip box.
bool seed_pixel(const Canvas& canvas, Point p, int& x, int& y) {
    const DeviceBox& clip = canvas.clip();
    const double fx = std::floor(p.x);
    const double fy = std::floor(p.y);
    if (!(fx >= clip.x0 && fx <= clip.x1 && fy >= clip.y0 && fy <= clip.y1)) {
        return false; // also NaN
    }
    x = static_cast<int>(fx);
    y = static_cast<int>(fy);
    return true;
}

} // namespace

std::size_t flood_fill(Canvas& canvas, int seed_x, int seed_y, const Paint& paint,
                       Connectivity connectivity) {
    if (!canvas.clip().contains(seed_x, seed_y)) {
        return 0;
    }
    const std::uint32_t old = canvas.pixel(seed_x, seed_y);
    return fill_region(canvas, seed_x, seed_y, paint, connectivity,
                       [old](std::uint32_t pixel) { return pixel == old; });
}

std::size_t boundary_fill(Canvas& canvas, int seed_x, int seed_y, Color border, const Paint& paint,
                          Connectivity connectivity) {
    const std::uint32_t wall = border.argb;
    return fill_region(canvas, seed_x, seed_y, paint, connectivity,
                       [wall](std::uint32_t pixel) { return pixel != wall; });
}

std::size_t flood_fill(Canvas& canvas, Point seed, const Paint& paint, Connectivity connectivity) {
    int x = 0;
    int y = 0;
    return seed_pixel(canvas, seed, x, y) ? flood_fill(canvas, x, y, paint, connectivity) : 0;
}

std::size_t boundary_fill(Canvas& canvas, Point seed, Color border, const Paint& paint,
                          Connectivity connectivity) {
    int x = 0;
    int y = 0;
    return seed_pixel(canvas, seed, x, y) ? boundary_fill(canvas, x, y, border, paint, connectivity)
                                          : 0;
}

} // namespace df::raster
