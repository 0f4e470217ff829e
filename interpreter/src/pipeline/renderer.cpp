// Renderer: full frames in horizontal bands on a small worker pool, and incremental redraw of
// damaged rectangles. Both rely on draw_segments giving the same pixels inside any clip box,
// so they equal df::render exactly; a picture with a flood or boundary fill (which depends on
// the whole picture) is always drawn whole on one thread.
#include "pipeline/bounds_sink.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "raster/canvas.hpp"

#include <df/renderer.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

namespace df {

namespace {

// A fixed set of workers that run one job over task indices 0 … n-1; the calling thread works
// too, so a pool of T threads has T-1 workers.
class WorkerPool {
public:
    explicit WorkerPool(unsigned threads) {
        for (unsigned i = 1; i < threads; ++i) {
            workers_.emplace_back([this] { work(); });
        }
    }
    ~WorkerPool() {
        {
            const std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : workers_) {
            t.join();
        }
    }
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

    void run(unsigned tasks, const std::function<void(unsigned)>& job) {
        if (workers_.empty() || tasks <= 1) {
            for (unsigned i = 0; i < tasks; ++i) {
                job(i);
            }
            return;
        }
        {
            const std::lock_guard lock(mutex_);
            job_ = &job;
            tasks_ = tasks;
            next_.store(0);
            busy_ = static_cast<unsigned>(workers_.size());
            ++generation_;
        }
        wake_.notify_all();
        take_tasks(job, tasks);
        std::unique_lock lock(mutex_);
        done_.wait(lock, [this] { return busy_ == 0; });
        job_ = nullptr;
    }

private:
    void take_tasks(const std::function<void(unsigned)>& job, unsigned tasks) {
        for (unsigned i = next_.fetch_add(1); i < tasks; i = next_.fetch_add(1)) {
            job(i);
        }
    }
    void work() {
        std::uint64_t seen = 0;
        for (;;) {
            const std::function<void(unsigned)>* job = nullptr;
            unsigned tasks = 0;
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
                if (stop_) {
                    return;
                }
                seen = generation_;
                job = job_;
                tasks = tasks_;
            }
            take_tasks(*job, tasks);
            {
                const std::lock_guard lock(mutex_);
                --busy_;
            }
            done_.notify_one();
        }
    }

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(unsigned)>* job_ = nullptr;
    unsigned tasks_ = 0;
    std::atomic<unsigned> next_{0};
    unsigned busy_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
};

using raster::DeviceBox;

DeviceBox to_box(const DeviceBounds& b) {
    return {b.x0, b.y0, b.x1, b.y1};
}

long long area(const DeviceBox& b) {
    return b.empty() ? 0 : static_cast<long long>(b.x1 - b.x0 + 1) * (b.y1 - b.y0 + 1);
}

DeviceBox unite(const DeviceBox& a, const DeviceBox& b) {
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// Adds a rectangle to a damage list, merging it with any rectangle it overlaps or nearly
// touches (within `slack` pixels), since drawing the same segments twice costs more than a
// few extra pixels.
void add_damage(std::vector<DeviceBox>& damage, DeviceBox box) {
    constexpr int slack = 8;
    if (box.empty()) {
        return;
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < damage.size(); ++i) {
            const DeviceBox& d = damage[i];
            if (box.x0 <= d.x1 + slack && d.x0 <= box.x1 + slack && box.y0 <= d.y1 + slack &&
                d.y0 <= box.y1 + slack) {
                box = unite(box, d);
                damage.erase(damage.begin() + static_cast<std::ptrdiff_t>(i));
                merged = true;
                break;
            }
        }
    }
    damage.push_back(box);
}

// What a buffer shows of one segment.
struct SegmentState {
    SegmentName name = 0;
    std::uint64_t revision = 0;
    DeviceBox bounds; // empty when invisible or drawing nothing
};

struct Snapshot {
    bool valid = false;
    bool whole = false; // a segment holds a raster operation (the picture depends on all of it)
    View view;
    std::vector<SegmentState> segments; // sorted by name
};

// Adds to damage the old and new bounds of every segment that changed, appeared or went away
// between two snapshots.
void add_changes(const Snapshot& from, const Snapshot& to, std::vector<DeviceBox>& damage) {
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < from.segments.size() || j < to.segments.size()) {
        const SegmentState* a = i < from.segments.size() ? &from.segments[i] : nullptr;
        const SegmentState* b = j < to.segments.size() ? &to.segments[j] : nullptr;
        if (a && (!b || a->name < b->name)) {
            add_damage(damage, a->bounds);
            ++i;
        } else if (b && (!a || b->name < a->name)) {
            add_damage(damage, b->bounds);
            ++j;
        } else {
            // Both exist here (the loop runs while one does); the test says so to the
            // compiler, whose null-dereference analysis cannot see it.
            if (a && b && a->revision != b->revision) {
                add_damage(damage, a->bounds);
                add_damage(damage, b->bounds);
            }
            ++i;
            ++j;
        }
    }
}

} // namespace

struct Renderer::Impl {
    explicit Impl(const RenderOptions& o)
        : options(o),
          pool(o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency())) {}

    struct CacheEntry {
        std::uint64_t revision = 0;
        DeviceBounds bounds;
        bool raster_operation = false;
    };

    RenderOptions options;
    WorkerPool pool;
    Frame frame;
    Snapshot shown[2]; // what each of the frame's two buffers holds
    int back = 0;      // which of shown[] is the back buffer
    std::unordered_map<SegmentName, CacheEntry> cache;
    std::optional<View> cache_view;
    RenderStats stats;

    void use_view(const View& view) {
        if (!cache_view || !(*cache_view == view)) {
            cache.clear();
            cache_view = view;
        }
    }

    static void fill(CacheEntry& e, const DisplayFile& file, const pipeline::DeviceSpace& space,
                     const View& view, const Segment& row) {
        const Transform2D to_device = space.window_to_device * row.attributes.transform;
        const SegmentView segment = file.view(row);
        e.bounds = pipeline::bounds_of(segment, to_device, space, view.background);
        if (row.attributes.highlighting == Highlighting::On && !e.bounds.empty()) {
            // The highlight frame lies two pixels outside the bounds.
            e.bounds = {e.bounds.x0 - 3, e.bounds.y0 - 3, e.bounds.x1 + 3, e.bounds.y1 + 3};
        }
        e.raster_operation = pipeline::has_raster_operation(segment);
        e.revision = row.revision;
    }

    const CacheEntry& entry(const DisplayFile& file, const pipeline::DeviceSpace& space,
                            const View& view, const Segment& row) {
        use_view(view);
        CacheEntry& e = cache[row.name];
        if (e.revision != row.revision) {
            fill(e, file, space, view, row);
        }
        return e;
    }

    // Brings the cache up to date for the visible, non-empty rows, on the pool's threads when
    // many are stale (an animation that moves every segment): bounding is a walk of each
    // segment, and done on one thread it was the serial part that kept two threads from
    // doubling a full frame's speed. The map's nodes are made first, on this thread, so that
    // the workers only write into distinct entries.
    void refresh(const DisplayFile& file, const pipeline::DeviceSpace& space, const View& view,
                 std::span<const Segment> rows) {
        use_view(view);
        stale.clear();
        for (const Segment& row : rows) {
            if (row.attributes.visibility != Visibility::Visible || row.size == 0) {
                continue;
            }
            CacheEntry& e = cache[row.name];
            if (e.revision != row.revision) {
                stale.push_back({&row, &e});
            }
        }
        const unsigned threads = pool.threads();
        if (threads < 2 || stale.size() < 64) {
            for (const auto& [row, e] : stale) {
                fill(*e, file, space, view, *row);
            }
            return;
        }
        const unsigned tasks = threads * 4;
        pool.run(tasks, [&](unsigned task) {
            const std::size_t first = stale.size() * task / tasks;
            const std::size_t last = stale.size() * (task + 1) / tasks;
            for (std::size_t i = first; i < last; ++i) {
                fill(*stale[i].second, file, space, view, *stale[i].first);
            }
        });
    }
    std::vector<std::pair<const Segment*, CacheEntry*>> stale;

    // A full redraw. In parallel, the frame is cut into bands and each band draws only the
    // segments whose cached bounds meet it (`bounds` runs parallel to `order`); the bands are
    // taken by the threads from a shared counter, so a thread that finishes early takes more.
    void draw_full(const DisplayFile& file, const View& view, const pipeline::DeviceSpace& space,
                   std::span<const Segment* const> order, std::span<const DeviceBox> bounds,
                   PixelView target, bool parallel) {
        // One thread draws the frame in bands of recorded geometry (draw_segments_banded: each
        // segment walked once, each band cleared and drawn while it stays in the cache). Cutting
        // the display file itself into bands was measured slower on W6 (3.2 ms whole, 3.9 ms in
        // 4 bands, 5.9 ms in 16: a star crossing a band edge is walked again).
        if (!parallel || pool.threads() <= 1) {
            stats.threads = 1;
            pipeline::draw_segments_banded(file, view.background, space, order, target,
                                           DeviceBox{0, 0, target.width - 1, target.height - 1});
            stats.full = true;
            stats.damaged_rects = 0;
            stats.damaged_pixels = static_cast<std::size_t>(target.width) * target.height;
            stats.segments_drawn = order.size();
            return;
        }
        const unsigned bands = pool.threads() * bands_per_thread;
        const int height = target.height;
        stats.threads = pool.threads();
        band_orders.resize(bands);
        std::atomic<std::size_t> walks{0};
        pool.run(bands, [&](unsigned band) {
            // Device rows [y0, y1] of this band; memory rows are filled with the background.
            const int y0 = static_cast<int>(static_cast<long long>(height) * band / bands);
            const int y1 =
                static_cast<int>(static_cast<long long>(height) * (band + 1) / bands) - 1;
            for (int y = y0; y <= y1; ++y) {
                raster::fill_pixels(target.row(height - 1 - y), target.width, view.background.argb);
            }
            std::vector<const Segment*>& mine = band_orders[band];
            mine.clear();
            for (std::size_t i = 0; i < order.size(); ++i) {
                if (bounds[i].y1 >= y0 && bounds[i].y0 <= y1 && !bounds[i].empty()) {
                    mine.push_back(order[i]);
                }
            }
            pipeline::draw_segments(file, view.background, space, mine, target,
                                    DeviceBox{0, y0, target.width - 1, y1});
            walks += mine.size();
        });
        stats.full = true;
        stats.damaged_rects = 0;
        stats.damaged_pixels = static_cast<std::size_t>(target.width) * target.height;
        stats.segments_drawn = walks.load();
    }

    // Bands per thread: more than one, so that uneven bands even out, and small enough (a
    // 1920-pixel-wide band of 1080 / 8 rows is 1 MB) to stay in a core's cache while drawn.
    static constexpr unsigned bands_per_thread = 4;
    std::vector<std::vector<const Segment*>> band_orders;
    std::vector<DeviceBox> order_bounds;
    // Brings the back buffer (the frame before last) up to the front (the last frame) when
    // that is cheap: where both pictures are of one view and no raster operation, they differ
    // only inside the old and new bounds of the segments that changed between them, which are
    // copied over. The next frame then redraws only what changed since the last one, instead
    // of what changed in the last two: half the damage of a double-buffered animation, for
    // the price of a copy.
    void catch_up_back_buffer() {
        Snapshot& behind = shown[back];
        const Snapshot& ahead = shown[1 - back];
        if (options.incremental != Incremental::On || !behind.valid || !ahead.valid ||
            behind.whole || ahead.whole || !(behind.view == ahead.view)) {
            return;
        }
        const auto space = pipeline::device_space(ahead.view);
        if (!space) {
            return;
        }
        std::vector<DeviceBox> changed;
        add_changes(behind, ahead, changed);
        long long changed_area = 0;
        for (DeviceBox& d : changed) {
            d = intersect(d, space->clip_pixels);
            changed_area += area(d);
        }
        const int width = frame.width();
        const int height = frame.height();
        if (changed_area * 2 > static_cast<long long>(width) * height) {
            return; // as dear as a redraw
        }
        const Framebuffer& from = frame.front();
        Framebuffer& to = frame.back();
        for (const DeviceBox& d : changed) {
            if (d.empty()) {
                continue;
            }
            for (int y = d.y0; y <= d.y1; ++y) {
                const std::ptrdiff_t offset = (height - 1 - y) * from.stride() + d.x0;
                std::copy_n(from.data() + offset, d.x1 - d.x0 + 1, to.data() + offset);
            }
        }
        behind = ahead;
    }

    // The cached bounds of the segments in order (filling the cache where it is stale), and
    // whether any holds a raster operation.
    bool bounds_in_order(const DisplayFile& file, const pipeline::DeviceSpace& space,
                         const View& view, std::span<const Segment* const> order) {
        bool whole = false;
        order_bounds.clear();
        for (const Segment* row : order) {
            const CacheEntry& e = entry(file, space, view, *row);
            order_bounds.push_back(to_box(e.bounds));
            whole = whole || e.raster_operation;
        }
        return whole;
    }
};

Renderer::Renderer(RenderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const Framebuffer& Renderer::front() const {
    return impl_->frame.front();
}
const RenderStats& Renderer::last_stats() const {
    return impl_->stats;
}
unsigned Renderer::threads() const {
    return impl_->pool.threads();
}

void Renderer::render(const DisplayFile& file, const View& requested, Framebuffer& target) {
    Impl& s = *impl_;
    const View view = pipeline::within_frame_limit(requested);
    const int width = std::max(0, view.width);
    const int height = std::max(0, view.height);
    if (target.width() != width || target.height() != height) {
        target.resize(width, height, view.background);
    }
    const auto space = pipeline::device_space(view);
    if (!space || width == 0 || height == 0) {
        target.clear(view.background);
        return;
    }
    const auto order = pipeline::drawing_order(file);
    if (s.pool.threads() == 1) {
        // One band needs no bounds: skipping them saves a walk of every changed segment.
        s.draw_full(file, view, *space, order, {}, target.view(), false);
        return;
    }
    s.refresh(file, *space, view, file.segments());
    const bool whole = s.bounds_in_order(file, *space, view, order);
    s.draw_full(file, view, *space, order, s.order_bounds, target.view(), !whole);
}

DeviceBounds Renderer::bounds(const DisplayFile& file, const View& view, SegmentName name) {
    const auto space = pipeline::device_space(view);
    const auto row = file.segment(name);
    if (!space || !row) {
        return DeviceBounds{};
    }
    return impl_->entry(file, *space, view, *row).bounds;
}

const Framebuffer& Renderer::render_frame(const DisplayFile& file, const View& requested) {
    Impl& s = *impl_;
    const View view = pipeline::within_frame_limit(requested);
    const int width = std::max(0, view.width);
    const int height = std::max(0, view.height);
    if (s.frame.width() != width || s.frame.height() != height) {
        s.frame.resize(width, height);
        s.shown[0] = {};
        s.shown[1] = {};
    }
    Framebuffer& target = s.frame.back();
    s.catch_up_back_buffer();
    Snapshot& old = s.shown[s.back];
    Snapshot now;
    now.valid = true;
    now.view = view;
    const auto space = pipeline::device_space(view);
    if (!space || width == 0 || height == 0) {
        target.clear(view.background);
        s.shown[s.back] = now;
        s.frame.swap();
        s.back = 1 - s.back;
        return s.frame.front();
    }
    const auto order = pipeline::drawing_order(file);
    bool whole = false;
    const std::span<const Segment> rows = file.segments();
    s.refresh(file, *space, view, rows);
    now.segments.reserve(rows.size());
    for (const Segment& row : rows) {
        SegmentState state{row.name, row.revision, DeviceBox{}};
        if (row.attributes.visibility == Visibility::Visible && row.size > 0) {
            const Impl::CacheEntry& e = s.entry(file, *space, view, row);
            state.bounds = to_box(e.bounds);
            whole = whole || e.raster_operation;
        }
        now.segments.push_back(state);
    }
    now.whole = whole;
    // The bounds in drawing order, from the states above (order points into rows).
    s.order_bounds.clear();
    for (const Segment* row : order) {
        s.order_bounds.push_back(now.segments[static_cast<std::size_t>(row - rows.data())].bounds);
    }
    // Usually sorted but for a short tail (segments created in name order, the unnamed segment
    // 0 last): sort the tail and merge it in, linear time then.
    const auto by_name = [](const SegmentState& a, const SegmentState& b) {
        return a.name < b.name;
    };
    const auto tail = std::is_sorted_until(now.segments.begin(), now.segments.end(), by_name);
    if (tail != now.segments.end()) {
        std::sort(tail, now.segments.end(), by_name);
        std::inplace_merge(now.segments.begin(), tail, now.segments.end(), by_name);
    }

    // The damage: old and new bounds of every segment that changed, appeared or went away.
    std::vector<DeviceBox> damage;
    const bool can_patch =
        s.options.incremental == Incremental::On && old.valid && !whole && old.view == view;
    if (can_patch) {
        add_changes(old, now, damage);
    }
    long long damaged_area = 0;
    for (DeviceBox& d : damage) {
        d = intersect(d, space->clip_pixels);
        damaged_area += area(d);
    }
    const long long frame_area = static_cast<long long>(width) * height;
    if (!can_patch || damaged_area * 2 > frame_area || damage.size() > 64) {
        s.draw_full(file, view, *space, order, s.order_bounds, target.view(), !whole);
    } else {
        // Each damaged rectangle: cleared, then every segment whose bounds meet it drawn again
        // in priority order, clipped to it.
        const PixelView pixels = target.view();
        s.stats = RenderStats{false, 0, 0, 0, 1};
        std::vector<const Segment*> touching;
        for (const DeviceBox& d : damage) {
            if (d.empty()) {
                continue;
            }
            for (int y = d.y0; y <= d.y1; ++y) {
                std::fill_n(pixels.row(height - 1 - y) + d.x0, d.x1 - d.x0 + 1,
                            view.background.argb);
            }
            touching.clear();
            for (std::size_t k = 0; k < order.size(); ++k) {
                if (!intersect(s.order_bounds[k], d).empty()) {
                    touching.push_back(order[k]);
                }
            }
            pipeline::draw_segments(file, view.background, *space, touching, pixels, d);
            ++s.stats.damaged_rects;
            s.stats.damaged_pixels += static_cast<std::size_t>(area(d));
            s.stats.segments_drawn += touching.size();
        }
    }
    s.shown[s.back] = std::move(now);
    s.frame.swap();
    s.back = 1 - s.back;
    return s.frame.front();
}

} // namespace df
