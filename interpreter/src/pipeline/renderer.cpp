// Renderer: full frames in horizontal bands on a small worker pool, and incremental redraw of
// damaged rectangles. Both rely on draw_segments giving the same pixels inside any clip box,
// so they equal df::render exactly; a picture with a flood or boundary fill (which depends on
// the whole picture) is always drawn whole on one thread.
#include "pipeline/band_balance.hpp"
#include "pipeline/bounds_sink.hpp"
#include "pipeline/content_bounds.hpp"
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"
#include "pipeline/line_art.hpp"
#include "raster/canvas.hpp"

#include <df/renderer.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace df {

namespace {

// Waits awake until done() holds or about `limit` has passed; whether it holds. Waking a
// sleeping thread costs tens of microseconds on a virtual machine (an interrupt to an idle
// virtual processor), a good part of a two-thread frame (W6: ~2 ms), so a thread that expects
// company soon waits for it awake: spinning with the processor's pause hint at first, then
// yielding its processor to any other thread that wants it (on a busy machine, the thread it
// waits for may be that one).
template <class Done>
[[gnu::noinline]] bool spin_until(Done done, std::chrono::microseconds limit) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto patient = std::min(limit, std::chrono::microseconds(20));
    bool yielding = false;
    for (unsigned i = 1;; ++i) {
        if (done()) {
            return true;
        }
        if (yielding) {
            std::this_thread::yield();
        } else {
#if defined(__SSE2__)
            _mm_pause();
#endif
        }
        if (i % 32 == 0) {
            const auto waited = Clock::now() - start;
            if (waited > limit) {
                return done();
            }
            yielding = waited > patient;
        }
    }
}

// A meeting point for the threads of one WorkerPool::run_on_each job: each arrives once; the
// last to come runs `last` (say, to combine what all found), then all go on. What each wrote
// before arriving, and what `last` wrote, is then visible to all. The others wait awake a
// while, then asleep.
class Meeting {
public:
    void reset(unsigned threads) {
        threads_ = threads;
        arrived_.store(0, std::memory_order_relaxed);
    }
    template <class Last>
    void arrive_and_wait(Last&& last) {
        const unsigned count = arrived_.fetch_add(1, std::memory_order_acq_rel) + 1;
        if (count == threads_) {
            last();
            arrived_.store(threads_ + 1, std::memory_order_release); // all may go
            arrived_.notify_all();
            return;
        }
        const auto gone = [&] {
            return arrived_.load(std::memory_order_acquire) > threads_;
        };
        if (spin_until(gone, std::chrono::microseconds(200))) {
            return;
        }
        for (unsigned seen = arrived_.load(std::memory_order_acquire); seen <= threads_;
             seen = arrived_.load(std::memory_order_acquire)) {
            arrived_.wait(seen, std::memory_order_acquire);
        }
    }

private:
    unsigned threads_ = 1;
    std::atomic<unsigned> arrived_{0};
};

// A fixed set of workers that run one job at a time: over task indices 0 … n-1 taken from a
// shared counter (run), or once on every thread at once (run_on_each). The calling thread
// works too, so a pool of T threads has T-1 workers. Between jobs a worker waits awake for a
// while (spin_until) before it sleeps, and so does the caller for the workers' end of a job.
class WorkerPool {
public:
    explicit WorkerPool(unsigned threads) {
        for (unsigned i = 1; i < threads; ++i) {
            workers_.emplace_back([this, i] { work(i); });
        }
    }
    ~WorkerPool() {
        {
            const std::lock_guard lock(mutex_);
            stop_ = true;
            generation_.store(generation_.load(std::memory_order_relaxed) + 1,
                              std::memory_order_release);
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
        next_.store(0, std::memory_order_relaxed);
        run_on_each([&](unsigned) {
            for (unsigned i = next_.fetch_add(1); i < tasks; i = next_.fetch_add(1)) {
                job(i);
            }
        });
    }

    // job(t) on thread t of the pool (0: the calling thread), every thread at once, so that
    // the job's parts may meet (Meeting) and share what each found.
    void run_on_each(const std::function<void(unsigned)>& job) {
        if (workers_.empty()) {
            job(0);
            return;
        }
        {
            const std::lock_guard lock(mutex_);
            job_ = &job;
            busy_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
            generation_.store(generation_.load(std::memory_order_relaxed) + 1,
                              std::memory_order_release);
        }
        wake_.notify_all(); // no system call when every worker is awake
        job(0);
        const auto all_done = [this] {
            return busy_.load(std::memory_order_acquire) == 0;
        };
        if (!spin_until(all_done, std::chrono::microseconds(300))) {
            std::unique_lock lock(mutex_);
            done_.wait(lock, all_done);
        }
    }

private:
    void work(unsigned index) {
        std::uint64_t seen = 0;
        for (;;) {
            spin_until([&] { return generation_.load(std::memory_order_acquire) != seen; },
                       std::chrono::microseconds(300));
            const std::function<void(unsigned)>* job = nullptr;
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock,
                           [&] { return generation_.load(std::memory_order_relaxed) != seen; });
                if (stop_) {
                    return;
                }
                seen = generation_.load(std::memory_order_relaxed);
                job = job_;
            }
            (*job)(index);
            if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                // Under the lock, so that a caller between its test and its wait is woken.
                const std::lock_guard lock(mutex_);
                done_.notify_one();
            }
        }
    }

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(unsigned)>* job_ = nullptr;
    std::atomic<unsigned> next_{0};
    std::atomic<unsigned> busy_{0};
    std::atomic<std::uint64_t> generation_{0};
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

// n >= 1 copies of v from p on, with the same pixels of `ahead` (a row cleared later) asked for
// writing while they are stored: 32 pixels (two cache lines) a step, the last step overlapping
// the one before. One loop for both: W7 1,201,346 -> 1,177,864 instructions a frame against
// fill_pixels' 8 pixels a step and a loop of prefetches.
void clear_row(std::uint32_t* p, int n, std::uint32_t v, const std::uint32_t* ahead) {
    if (n < 16) {
        __builtin_prefetch(ahead, 1);
        __builtin_prefetch(ahead + n - 1, 1);
        raster::fill_pixels(p, n, v);
        return;
    }
    // fill_pixels of a constant 16: two cache lines of stores, no loop left.
    const auto store16 = [v](std::uint32_t* q) {
        raster::fill_pixels(q, 16, v);
    };
    int i = 0;
    for (; i + 32 <= n; i += 32) {
        __builtin_prefetch(ahead + i, 1);
        __builtin_prefetch(ahead + i + 16, 1);
        store16(p + i);
        store16(p + i + 16);
    }
    if (i + 16 <= n) {
        __builtin_prefetch(ahead + i, 1);
        store16(p + i);
        i += 16;
    }
    __builtin_prefetch(ahead + n - 1, 1);
    if (i < n) {
        store16(p + n - 16);
    }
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
    std::vector<SegmentState> segments; // in the display file's row order
};

// Adds to damage the old and new bounds of every segment that changed, appeared or went away
// between two snapshots.
// `changed` is scratch space.
void add_changes(const Snapshot& from, const Snapshot& to, std::vector<DeviceBox>& damage,
                 std::vector<std::size_t>& changed) {
    const std::size_t n = from.segments.size();
    // Usually both list the same names in the same order (no segment created, deleted or
    // renamed): then they are compared row by row, without sorting, in one pass that notes
    // the rows whose revision changed.
    bool same_rows = n == to.segments.size();
    changed.clear();
    for (std::size_t i = 0; same_rows && i < n; ++i) {
        const SegmentState& a = from.segments[i];
        const SegmentState& b = to.segments[i];
        same_rows = a.name == b.name;
        if (a.revision != b.revision) {
            changed.push_back(i);
        }
    }
    if (same_rows) {
        for (const std::size_t i : changed) {
            add_damage(damage, from.segments[i].bounds);
            add_damage(damage, to.segments[i].bounds);
        }
        return;
    }
    // Otherwise merged by name.
    const auto by_name = [](const SegmentState& a, const SegmentState& b) {
        return a.name < b.name;
    };
    std::vector<SegmentState> old_states = from.segments;
    std::vector<SegmentState> new_states = to.segments;
    std::sort(old_states.begin(), old_states.end(), by_name);
    std::sort(new_states.begin(), new_states.end(), by_name);
    std::size_t i = 0;
    std::size_t j = 0;
    while (i < old_states.size() || j < new_states.size()) {
        const SegmentState* a = i < old_states.size() ? &old_states[i] : nullptr;
        const SegmentState* b = j < new_states.size() ? &new_states[j] : nullptr;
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
        // The contents' world box, for bounds without a walk (valid for contents_revision).
        std::uint64_t contents_revision = 0;
        bool has_contents = false;
        pipeline::ContentBox contents;
        bool exact = true; // bounds from a walk, else conservative ones (fill_loosely)
        // The segment's device geometry when it is line art (line_art.hpp), for art_revision:
        // recorded when a revision is drawn into damage the second time, so that a segment that
        // moves every frame is never recorded, and one that stays is no longer walked.
        // A segment bounded exactly (one of a few that changed) is recorded at once, so that
        // its first drawing and its bounds come from one walk; a segment whose contents were
        // not line art is not tried again until they change (art_contents_revision).
        enum class Art : std::uint8_t { Unknown, Kept, NotArt };
        Art art_state = Art::Unknown;
        std::uint64_t art_revision = 0;
        std::uint64_t art_contents_revision = 0;
        bool touched = false;
        std::uint64_t touched_revision = 0;
        pipeline::LineArt art;
    };

    RenderOptions options;
    WorkerPool pool;
    // One picture, patched in place: render_frame's picture need only last until the next
    // call, so the next frame starts from it and redraws only what changed since (with two
    // buffers a frame started from the picture before last: it either redrew the damage of
    // two frames, or first copied the last frame's damage across, which cost W7 a third of
    // its time for 8 % of its instructions).
    Framebuffer picture;
    Snapshot shown; // what picture holds
    std::unordered_map<SegmentName, CacheEntry> cache;
    std::optional<View> cache_view;
    RenderStats stats;

    void use_view(const View& view) {
        if (!cache_view || !(*cache_view == view)) {
            cache.clear();
            by_row.clear();
            seen.ready = false;
            art_points = 0;
            cache_view = view;
        }
    }

    // The points kept in line art over all entries, and the most kept (32 MB of points).
    std::size_t art_points = 0;
    static constexpr std::size_t max_art_points = std::size_t{1} << 21;

    // The row's line art if it has some for its revision (see CacheEntry::art).
    const pipeline::LineArt* art_of(CacheEntry& e, const DisplayFile& file,
                                    const pipeline::DeviceSpace& space, const View& view,
                                    const Segment& row) {
        if (row.attributes.highlighting == Highlighting::On) {
            return nullptr; // its frame is drawn by the walk
        }
        if (e.art_state != CacheEntry::Art::Unknown && e.art_revision == row.revision) {
            return e.art_state == CacheEntry::Art::Kept ? &e.art : nullptr;
        }
        if (!e.touched || e.touched_revision != row.revision) {
            e.touched = true;
            e.touched_revision = row.revision;
            return nullptr;
        }
        if (art_points >= max_art_points) {
            return nullptr;
        }
        return record_art(e, file, space, view, row) ? &e.art : nullptr;
    }

    // Records the row's line art for its revision (see CacheEntry::art); false when it is not
    // line art.
    bool record_art(CacheEntry& e, const DisplayFile& file, const pipeline::DeviceSpace& space,
                    const View& view, const Segment& row) {
        art_points -= e.art.points.size();
        const bool kept = pipeline::record_line_art(
            file.view(row), space.window_to_device * row.attributes.transform, view.background,
            space.clip_rect, e.art);
        art_points += e.art.points.size();
        e.art_state = kept ? CacheEntry::Art::Kept : CacheEntry::Art::NotArt;
        e.art_revision = row.revision;
        e.art_contents_revision = row.contents_revision;
        return kept;
    }

    // fill, for one of a few changed segments: from a recording of its line art where it is
    // some (the recording walk gives the bounds too, and the art draws it into the damage
    // without a second walk), else by the bounds walk. Not on the pool's threads (art_points).
    void fill_exactly(CacheEntry& e, const DisplayFile& file, const pipeline::DeviceSpace& space,
                      const View& view, const Segment& row) {
        const bool try_art = row.attributes.highlighting != Highlighting::On &&
                             art_points < max_art_points &&
                             !(e.art_state == CacheEntry::Art::NotArt &&
                               e.art_contents_revision == row.contents_revision);
        if (!try_art || !record_art(e, file, space, view, row)) {
            fill(e, file, space, view, row);
            return;
        }
        e.bounds = pipeline::bounds_of(e.art, space);
        e.raster_operation = false;
        e.revision = row.revision;
        e.exact = true;
    }

    static void fill(CacheEntry& e, const DisplayFile& file, const pipeline::DeviceSpace& space,
                     const View& view, const Segment& row) {
        const Transform2D to_device = space.window_to_device * row.attributes.transform;
        const SegmentView segment = file.view(row);
        e.bounds =
            with_highlight(pipeline::bounds_of(segment, to_device, space, view.background), row);
        e.raster_operation = pipeline::has_raster_operation(segment);
        e.revision = row.revision;
        e.exact = true;
    }

    // The bounds with the highlight frame, which lies two pixels outside them, when the row is
    // highlighted.
    static DeviceBounds with_highlight(DeviceBounds b, const Segment& row) {
        if (row.attributes.highlighting == Highlighting::On && !b.empty()) {
            b = {b.x0 - 3, b.y0 - 3, b.x1 + 3, b.y1 + 3};
        }
        return b;
    }

    // Conservative bounds of the row from its content box, highlight included; none when only
    // a walk bounds it. Leaves the content box in e.contents.
    static std::optional<DeviceBounds> loose_bounds(CacheEntry& e, const DisplayFile& file,
                                                    const pipeline::DeviceSpace& space,
                                                    const Segment& row) {
        const pipeline::ContentBox& contents = contents_of(e, file, row);
        const auto b = pipeline::conservative_bounds(
            contents, space.window_to_device * row.attributes.transform, space);
        if (!b) {
            return std::nullopt;
        }
        return with_highlight(*b, row);
    }

    // The content box of the row's contents, cached by their revision.
    static const pipeline::ContentBox& contents_of(CacheEntry& e, const DisplayFile& file,
                                                   const Segment& row) {
        if (!e.has_contents || e.contents_revision != row.contents_revision) {
            e.contents = pipeline::content_box(file.view(row));
            e.contents_revision = row.contents_revision;
            e.has_contents = true;
        }
        return e.contents;
    }

    // Conservative bounds without a walk (exact ones where they cannot be had that way).
    static void fill_loosely(CacheEntry& e, const DisplayFile& file,
                             const pipeline::DeviceSpace& space, const View& view,
                             const Segment& row) {
        const auto b = loose_bounds(e, file, space, row);
        if (!b) {
            fill(e, file, space, view, row);
            return;
        }
        e.bounds = *b;
        e.raster_operation = e.contents.raster_operation;
        e.revision = row.revision;
        e.exact = false;
    }

    const CacheEntry& entry(const DisplayFile& file, const pipeline::DeviceSpace& space,
                            const View& view, const Segment& row) {
        use_view(view);
        CacheEntry& e = cache[row.name];
        if (e.revision != row.revision || !e.exact) {
            fill(e, file, space, view, row);
        }
        return e;
    }

    // Brings the cache up to date for the visible, non-empty rows: exact bounds (a walk of each
    // segment, on the pool's threads when many are stale) unless many changed, which get
    // conservative ones without a walk (fill_loosely). The map's nodes are made first, on
    // this thread, so that the workers only write into distinct entries. by_row[i].entry is
    // then row i's entry (for a visible, non-empty row).
    //
    // In the same pass: `now` gets every row's state (name, revision, bounds), and
    // frame_order the visible, non-empty rows in drawing order (pipeline::drawing_order's).
    void refresh(const DisplayFile& file, const pipeline::DeviceSpace& space, const View& view,
                 std::span<const Segment> rows, Snapshot& now) {
        use_view(view);
        forget_deleted(file);
        stale.clear();
        if (by_row.size() != rows.size()) {
            by_row.assign(rows.size(), RowCache{});
        }
        now.segments.resize(rows.size());
        frame_order.clear();
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Segment& row = rows[i];
            SegmentState& state = now.segments[i];
            state = {row.name, row.revision, DeviceBox{}};
            if (row.attributes.visibility != Visibility::Visible || row.size == 0) {
                continue;
            }
            frame_order.push_back(&row);
            // No look at the entry itself while the row's revision stays what it was.
            const RowCache& known = known_at(i, row);
            state.bounds = known.bounds; // changed rows' are set below
            if (known.revision != row.revision) {
                changed.push_back({&row, known.entry});
                changed_rows.push_back(i);
            } else if (!known.exact) {
                stale.push_back({&row, known.entry});
                changed_rows.push_back(i);
            }
        }
        fill_changed(file, space, view);
        // The rows' copies follow their entries.
        for (const std::size_t i : changed_rows) {
            by_row[i].take(*by_row[i].entry);
            now.segments[i].bounds = by_row[i].bounds;
        }
        changed_rows.clear();
        pipeline::put_in_drawing_order(frame_order);
    }
    std::vector<const Segment*> frame_order;
    std::vector<std::size_t> changed_positions; // add_changes' scratch space

    void add_changes_of(const Snapshot& from, const Snapshot& to, std::vector<DeviceBox>& damage) {
        add_changes(from, to, damage, changed_positions);
    }

    // refresh's filling of the entries in `changed` and `stale`.
    void fill_changed(const DisplayFile& file, const pipeline::DeviceSpace& space,
                      const View& view) {
        // Many changed segments (an animation that moves them all) make a full redraw, whose
        // bands only need conservative bounds, and the damage of the next frame too: those
        // come without a walk. A few are bounded exactly, for a tight damage; so are the
        // segments left with loose bounds that stayed as they were.
        loose_left = changed.size() >= 64;
        if (loose_left) {
            // On the pool's threads when there are many (each entry its own): an animation
            // moving W6's 1,000 stars spent ~0.3 M instructions a frame here before its bands.
            const unsigned tasks = pool.threads();
            if (tasks > 1 && changed.size() >= parallel_loose) {
                pool.run(tasks, [&](unsigned task) {
                    const std::size_t first = changed.size() * task / tasks;
                    const std::size_t last = changed.size() * (task + 1) / tasks;
                    for (std::size_t i = first; i < last; ++i) {
                        fill_loosely(*changed[i].second, file, space, view, *changed[i].first);
                    }
                });
            } else {
                for (const auto& [row, e] : changed) {
                    fill_loosely(*e, file, space, view, *row);
                }
            }
        } else {
            stale.insert(stale.end(), changed.begin(), changed.end());
        }
        changed.clear();
        const unsigned threads = pool.threads();
        if (stale.size() < 64) {
            for (const auto& [row, e] : stale) {
                fill_exactly(*e, file, space, view, *row);
            }
            return;
        }
        if (threads < 2) {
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
    // Drops the entries of segments no longer in the file (deleted, or renamed: double
    // buffering by rename makes a new name every frame) once they outnumber the live ones, so
    // that the cache and its line art stay in proportion to the display file.
    void forget_deleted(const DisplayFile& file) {
        if (cache.size() <= 2 * file.segments().size() + 64) {
            return;
        }
        for (auto it = cache.begin(); it != cache.end();) {
            if (file.contains(it->first)) {
                ++it;
                continue;
            }
            art_points -= it->second.art.points.size();
            it = cache.erase(it);
        }
        by_row.clear(); // it points at entries
        seen.ready = false;
    }
    std::vector<std::pair<const Segment*, CacheEntry*>> changed;
    static constexpr std::size_t parallel_loose = 512; // segments
    std::vector<std::size_t> changed_rows;             // the rows of changed and stale
    // The cache entry of each row position's name the last time (node pointers of the map
    // stay valid until it is cleared), with a copy of what render_frame reads of it, so that a
    // frame's pass over the rows reads one array instead of a thousand map nodes.
    struct RowCache {
        SegmentName name = 0;
        CacheEntry* entry = nullptr;
        std::uint64_t revision = 0;
        DeviceBox bounds;
        bool raster_operation = false;
        bool exact = true;

        void take(const CacheEntry& e) {
            revision = e.revision;
            bounds = to_box(e.bounds);
            raster_operation = e.raster_operation;
            exact = e.exact;
        }
    };
    std::vector<RowCache> by_row;

    // The cache entry of the row at position i (with its copy), found again only when another
    // name holds the position: no hashing for a display file whose table did not change. by_row
    // must have a place for every row.
    RowCache& known_at(std::size_t i, const Segment& row) {
        RowCache& known = by_row[i];
        if (known.entry == nullptr || known.name != row.name) {
            known.entry = &cache[row.name];
            known.name = row.name;
            known.take(*known.entry);
        }
        return known;
    }
    std::vector<std::pair<const Segment*, CacheEntry*>> stale;

    // A full redraw. In parallel, every thread of the pool draws one band of rows, the bands
    // cut by estimated work, each drawing only the segments whose bounds meet it (`bounds` runs
    // parallel to `order`; conservative bounds will do).
    void draw_full(const DisplayFile& file, const View& view, const pipeline::DeviceSpace& space,
                   std::span<const Segment* const> order, std::span<const DeviceBox> bounds,
                   PixelView target, bool parallel) {
        if (!parallel || pool.threads() <= 1) {
            draw_whole(file, view, space, order, target);
            return;
        }
        draw_in_bands(file, view, space, order, bounds, target, Bounding::Given);
    }

    // One thread draws the frame in bands of recorded geometry (draw_segments_banded: each
    // segment walked once, each band cleared and drawn while it stays in the cache). Cutting
    // the display file itself into bands was measured slower on W6 (3.2 ms whole, 3.9 ms in
    // 4 bands, 5.9 ms in 16: a star crossing a band edge is walked again).
    void draw_whole(const DisplayFile& file, const View& view, const pipeline::DeviceSpace& space,
                    std::span<const Segment* const> order, PixelView target) {
        stats.threads = 1;
        pipeline::draw_segments_banded(file, view.background, space, order, target,
                                       DeviceBox{0, 0, target.width - 1, target.height - 1});
        stats.full = true;
        stats.from_journal = false;
        stats.damaged_rects = 0;
        stats.damaged_pixels = static_cast<std::size_t>(target.width) * target.height;
        stats.segments_drawn = order.size();
    }

    // Given: the bounds are draw_in_bands' `bounds`; Conservative: it finds them itself
    // (bound_range, into order_bounds; find_entries must have run).
    enum class Bounding : std::uint8_t { Given, Conservative };

    // draw_full on the pool's threads as one job (one wake-up of the workers a frame): thread t
    // bounds its share of the segments (Conservative) and adds their estimated work to its own
    // histogram of rows; once all have (a Meeting, whose last comer cuts the bands from the
    // histograms), each draws its band, the segments whose bounds meet it in order. A segment
    // holding a raster operation makes thread 0 draw the frame whole, alone.
    //
    // W6 on two threads, instructions a frame (callgrind): the bounds, the cut and the wake-ups
    // of a job for the bounds and another for the bands were the frame's serial part before.
    void draw_in_bands(const DisplayFile& file, const View& view,
                       const pipeline::DeviceSpace& space, std::span<const Segment* const> order,
                       std::span<const DeviceBox> given, PixelView target, Bounding bounding) {
        const unsigned bands = pool.threads();
        const int height = target.height;
        const std::size_t n = order.size();
        const std::span<const DeviceBox> bounds =
            bounding == Bounding::Given ? given : std::span<const DeviceBox>(order_bounds);
        band_orders.resize(bands);
        band_work.resize(bands);
        band_whole.assign(bands, 0);
        if (band_share.size() != bands) {
            band_share.assign(bands, 1.0 / bands);
        }
        band_seconds.assign(bands, 0.0);
        band_target.resize(bands);
        meeting.reset(bands);
        std::atomic<std::size_t> walks{0};
        pool.run_on_each([&](unsigned band) {
            const std::size_t first = n * band / bands;
            const std::size_t last = n * (band + 1) / bands;
            if (bounding == Bounding::Conservative) {
                band_whole[band] = bound_range(file, space, view, order, first, last) ? 1 : 0;
            }
            add_work(order, bounds, first, last, height, band_work[band]);
            meeting.arrive_and_wait([&] { cut_bands(height, bands); });
            if (std::any_of(band_whole.begin(), band_whole.end(), [](char w) { return w != 0; })) {
                if (band == 0) {
                    pipeline::draw_segments_banded(
                        file, view.background, space, order, target,
                        DeviceBox{0, 0, target.width - 1, target.height - 1});
                    walks += n;
                }
                return;
            }
            // Device rows [y0, y1] of this band; memory rows are filled with the background.
            const int y0 = band_edges[band];
            const int y1 = band_edges[band + 1] - 1;
            std::vector<const Segment*>& mine = band_orders[band];
            mine.clear();
            for (std::size_t i = 0; i < n; ++i) {
                if (bounds[i].y1 >= y0 && bounds[i].y0 <= y1 && !bounds[i].empty()) {
                    mine.push_back(order[i]);
                }
            }
            // Each thread's band is drawn as one thread draws a frame: in bands of recorded
            // geometry that stay in its core's cache when the picture is fill-heavy (W5r on two
            // threads 3.1-3.4 us a rectangle with the band drawn whole, as with one thread).
            pipeline::BandedDraw rows;
            rows.first_row = y0;
            rows.last_row = y1;
            if (y0 <= y1) {
                const auto started = std::chrono::steady_clock::now();
                pipeline::draw_segments_banded(file, view.background, space, mine, target,
                                               DeviceBox{0, y0, target.width - 1, y1}, rows);
                band_seconds[band] =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started)
                        .count();
            }
            walks += mine.size();
        });
        const bool whole =
            std::any_of(band_whole.begin(), band_whole.end(), [](char w) { return w != 0; });
        if (!whole) {
            pipeline::rebalance_bands(band_share, band_seconds, band_target);
        }
        stats.threads = whole ? 1 : bands;
        stats.full = true;
        stats.from_journal = false;
        stats.damaged_rects = 0;
        stats.damaged_pixels = static_cast<std::size_t>(target.width) * target.height;
        stats.segments_drawn = walks.load();
    }

    // One band per thread, cut by estimated work (cut_bands): every band edge costs a second
    // walk of the segments across it and the clipped path for their lines across it. W6 on two
    // threads, instructions of both threads per frame (callgrind; one thread: 12.6 M): 13.9 M
    // with 1 band per thread, 15.6 M with 2, 19.0 M with 4 (the bands used to be 4 per thread,
    // cut evenly, taken from a shared counter to even out uneven bands).
    std::vector<std::vector<const Segment*>> band_orders;
    std::vector<int> band_edges; // band b is device rows [band_edges[b], band_edges[b + 1])
    // Per band's thread, the estimated work of its share of the segments by bins of rows, as
    // differences (bin k's work is the sum of entries 0 … k), and its total in the last entry.
    std::vector<std::vector<double>> band_work;
    std::vector<char> band_whole; // per band's thread: whether its share holds a raster operation
    // Per band, its share of the estimated work (band_balance.hpp), the seconds its drawing
    // took in the last frame (0: not drawn), and rebalance_bands' scratch space.
    std::vector<double> band_share;
    std::vector<double> band_seconds;
    std::vector<double> band_target;
    Meeting meeting;
    static constexpr int bin_rows = 8;

    // Adds the estimated work of order[first, last) to work (see band_work): a segment's work
    // (its instructions and points, and its box's pixels for fills) spread evenly over the rows
    // of its bounds.
    static void add_work(std::span<const Segment* const> order, std::span<const DeviceBox> bounds,
                         std::size_t first, std::size_t last, int height,
                         std::vector<double>& work) {
        const int bins = (height + bin_rows - 1) / bin_rows;
        work.assign(static_cast<std::size_t>(bins) + 2, 0.0);
        double total = 0.0;
        for (std::size_t i = first; i < last; ++i) {
            const DeviceBox& box = bounds[i];
            if (box.empty() || box.y1 < 0 || box.y0 >= height) {
                continue;
            }
            const int from = std::clamp(box.y0, 0, height - 1) / bin_rows;
            const int to = std::clamp(box.y1, 0, height - 1) / bin_rows;
            // Instructions, points, and pixels for fills (a 64x64 box counts as a point).
            const double w = 1.0 + static_cast<double>(order[i]->size) +
                             0.5 * static_cast<double>(order[i]->values_size) +
                             static_cast<double>(area(box)) / 4096.0;
            const double per_bin = w / (to - from + 1);
            work[static_cast<std::size_t>(from)] += per_bin;
            work[static_cast<std::size_t>(to) + 1] -= per_bin;
            total += w;
        }
        work.back() = total;
    }

    // Cuts the rows into `bands` bands of estimated work (band_work of every band's thread) in
    // proportion to band_share (band_balance.hpp: even at first, then as the bands' times say),
    // so that few bands (each band edge costs a second walk of the segments across it and
    // clipped lines) still keep the threads equally busy; on top of the segments' work, a floor
    // for clearing the rows.
    void cut_bands(int height, unsigned bands) {
        band_edges.assign(bands + 1, height);
        band_edges[0] = 0;
        const int bins = (height + bin_rows - 1) / bin_rows;
        if (bands < 2 || bins < 1) {
            for (unsigned b = 0; b <= bands; ++b) {
                band_edges[b] = static_cast<int>(static_cast<long long>(height) * b / bands);
            }
            return;
        }
        double total = 0.0;
        for (const std::vector<double>& work : band_work) {
            total += work.back();
        }
        const double floor = 0.25 * (total > 0.0 ? total : 1.0) / bins;
        // The work of bin k: the running sum of the differences, plus the floor.
        const auto bin_work = [&](int k, double& density) {
            for (const std::vector<double>& work : band_work) {
                density += work[static_cast<std::size_t>(k)];
            }
            return density + floor;
        };
        double running = 0.0;
        double density = 0.0;
        for (int k = 0; k < bins; ++k) {
            running += bin_work(k, density);
        }
        double sum = 0.0;
        density = 0.0;
        unsigned b = 1;
        double reach = running * band_share[0]; // the work below band edge b
        for (int k = 0; k < bins && b < bands; ++k) {
            const double here = bin_work(k, density);
            sum += here;
            while (b < bands && sum >= reach) {
                // Within the bin, where its work (taken as even) reaches the share: a band edge
                // at the bin's end would give the band below it up to a bin too much (W6: the
                // lower band's thread 6.01 M instructions, the upper's 5.88 M).
                const double part = std::clamp(1.0 - (sum - reach) / here, 0.0, 1.0);
                band_edges[b] =
                    std::min(height, k * bin_rows + static_cast<int>(std::lround(part * bin_rows)));
                reach += running * band_share[b++];
            }
        }
    }
    std::vector<DeviceBox> order_bounds;
    std::vector<CacheEntry*> order_entries; // parallel to order_bounds
    // render_frame's lists, kept so that a frame allocates nothing once they have grown: the
    // damage and the snapshot before the last one (reused for the next one).
    std::vector<DeviceBox> frame_damage;
    Snapshot spare;
    // An incremental frame's damaged rectangles with their segments (patch_rows, and their line
    // art or none in patch_art, from `first` on); drawn on the pool's threads when there are
    // several and they cover at least parallel_patch_area pixels (fewer cost less than waking
    // a thread).
    struct Patch {
        DeviceBox box;
        std::size_t first = 0;
        std::size_t count = 0;
    };
    static constexpr long long parallel_patch_area = 32768;
    std::vector<Patch> patches;
    std::vector<const Segment*> patch_rows;
    std::vector<const pipeline::LineArt*> patch_art;
    // order_bounds as four arrays (an empty box as one no rectangle meets), so that the boxes
    // are tested against a damaged rectangle four at a time.
    std::vector<int> bounds_x0, bounds_y0, bounds_x1, bounds_y1;

    // order_bounds, order_entries and the four arrays from the rows' states and entries, in
    // one pass over frame_order (which points into rows); whether any of the segments holds a
    // raster operation.
    bool bounds_in_order(std::span<const Segment> rows, const Snapshot& now) {
        const std::size_t n = frame_order.size();
        order_bounds.resize(n);
        order_entries.resize(n);
        bounds_x0.resize(n);
        bounds_y0.resize(n);
        bounds_x1.resize(n);
        bounds_y1.resize(n);
        row_slot.assign(rows.size(), no_slot);
        slot_priority.resize(n);
        bool whole = false;
        for (std::size_t k = 0; k < n; ++k) {
            const auto i = static_cast<std::size_t>(frame_order[k] - rows.data());
            row_slot[i] = k;
            slot_priority[k] = frame_order[k]->attributes.priority;
            const RowCache& known = by_row[i];
            const DeviceBox b = now.segments[i].bounds;
            order_bounds[k] = b;
            order_entries[k] = known.entry;
            whole |= known.raster_operation;
            set_slot_bounds(k, b);
        }
        return whole;
    }

    // A coarse index of the order's bounds for touching: the frame cut into strips of
    // strip_size columns and strips of strip_size rows, each with a bit set over the order's
    // places (strip_words words) of the segments whose bounds meet it. A damaged rectangle's
    // candidates are the bits of its column strips and of its row strips, in drawing order:
    // a rectangle then visits the few dozen segments near it instead of all the boxes.
    static constexpr int strip_shift = 6;
    DeviceBox strip_frame;
    std::size_t strip_words = 0;
    std::size_t column_strips = 0;
    std::vector<std::uint64_t> strip_bits; // column strips, then row strips, strip_words each

    // The strips of the box (clipped to the frame), as [first, last] column and row strips;
    // false when it misses the frame.
    bool strips_of(const DeviceBox& b, int& c0, int& c1, int& r0, int& r1) const {
        const DeviceBox in = intersect(b, strip_frame);
        if (in.empty()) {
            return false;
        }
        c0 = (in.x0 - strip_frame.x0) >> strip_shift;
        c1 = (in.x1 - strip_frame.x0) >> strip_shift;
        r0 = (in.y0 - strip_frame.y0) >> strip_shift;
        r1 = (in.y1 - strip_frame.y0) >> strip_shift;
        return true;
    }

    // Sets (or clears) place k's bit in the strips its box meets.
    enum class Mark : std::uint8_t { Set, Clear };
    void mark_strips(std::size_t k, const DeviceBox& b, Mark how) {
        int c0 = 0;
        int c1 = -1;
        int r0 = 0;
        int r1 = -1;
        if (b.empty() || !strips_of(b, c0, c1, r0, r1)) {
            return;
        }
        const std::size_t word = k / 64;
        const std::uint64_t bit = std::uint64_t{1} << (k % 64);
        const auto mark = [&](std::size_t strip) {
            std::uint64_t& w = strip_bits[strip * strip_words + word];
            w = how == Mark::Set ? w | bit : w & ~bit;
        };
        for (int c = c0; c <= c1; ++c) {
            mark(static_cast<std::size_t>(c));
        }
        for (int r = r0; r <= r1; ++r) {
            mark(column_strips + static_cast<std::size_t>(r));
        }
    }

    // The strips of the whole order (order_bounds) over the frame's pixels.
    void index_strips(const DeviceBox& frame) {
        strip_frame = frame;
        const std::size_t n = order_bounds.size();
        strip_words = (n + 63) / 64;
        if (frame.empty()) {
            column_strips = 0;
            strip_bits.clear();
            return;
        }
        column_strips = static_cast<std::size_t>((frame.x1 - frame.x0) >> strip_shift) + 1;
        const auto row_strips = static_cast<std::size_t>((frame.y1 - frame.y0) >> strip_shift) + 1;
        strip_bits.assign((column_strips + row_strips) * strip_words, 0);
        for (std::size_t k = 0; k < n; ++k) {
            mark_strips(k, order_bounds[k], Mark::Set);
        }
    }

    // Slot k of the four arrays of touching.
    void set_slot_bounds(std::size_t k, const DeviceBox& b) {
        const bool empty = b.empty();
        bounds_x0[k] = empty ? std::numeric_limits<int>::max() : b.x0;
        bounds_y0[k] = empty ? std::numeric_limits<int>::max() : b.y0;
        bounds_x1[k] = empty ? std::numeric_limits<int>::min() : b.x1;
        bounds_y1[k] = empty ? std::numeric_limits<int>::min() : b.y1;
    }

    // What the last frame saw of its display file, for the next frame to ask the file's
    // journal what changed since (patch_from_journal): set by every render_frame, undone by
    // whatever makes the frame's state another's (the cache cleared, entries dropped,
    // order_bounds rewritten by render).
    struct Seen {
        bool ready = false;
        std::uint64_t epoch = 0;
        std::uint64_t revision = 0;
        // Where its rows were (an address kept as a number: the file may be gone since).
        std::uintptr_t rows = 0;
        std::size_t count = 0;
    };
    Seen seen;
    // Row position -> its place in frame_order (no_slot: not drawn), and each place's priority
    // as it was when the order was made.
    static constexpr std::size_t no_slot = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> row_slot;
    std::vector<double> slot_priority;
    bool loose_left = false; // the last refresh left rows with conservative bounds
    std::vector<std::size_t> journal_rows;

    // The frame's damage from the display file's journal (the rows that changed since the
    // last frame, usually a few of a thousand) instead of refresh's pass over every row, the
    // comparison of two snapshots and bounds_in_order: shown, the order's bounds and the four
    // arrays are patched at the changed rows. False, with shown and the order's state as they
    // were, when the journal cannot say (another file or copy, a created, deleted or renamed
    // segment, too many changes), when rows are left with conservative bounds, or when a
    // changed row would move in the drawing order (its visibility, emptiness or priority
    // changed) or holds a raster operation: the full pass then.
    bool patch_from_journal(const DisplayFile& file, const pipeline::DeviceSpace& space,
                            const View& view, std::span<const Segment> rows,
                            std::vector<DeviceBox>& damage) {
        if (!seen.ready || loose_left || seen.epoch != file.journal_epoch() ||
            seen.rows != reinterpret_cast<std::uintptr_t>(rows.data()) ||
            seen.count != rows.size() || shown.segments.size() != rows.size() ||
            by_row.size() != rows.size() || row_slot.size() != rows.size() ||
            !(strip_frame == space.clip_pixels)) {
            return false;
        }
        const auto listed = file.changes_since(seen.epoch, seen.revision);
        if (!listed || listed->size() >= 64) {
            return false;
        }
        journal_rows.clear();
        for (const std::size_t i : *listed) {
            if (i >= rows.size()) {
                return false;
            }
            const Segment& row = rows[i];
            const SegmentState& state = shown.segments[i];
            if (state.revision == row.revision ||
                std::find(journal_rows.begin(), journal_rows.end(), i) != journal_rows.end()) {
                continue;
            }
            const bool drawn = row.attributes.visibility == Visibility::Visible && row.size > 0;
            const std::size_t slot = row_slot[i];
            if (state.name != row.name || drawn != (slot != no_slot) ||
                (drawn && slot_priority[slot] != row.attributes.priority)) {
                return false;
            }
            journal_rows.push_back(i);
        }
        // As refresh does for these rows. The entries and their rows' copies may change
        // here even if the full pass follows: it reads them as refresh would have left them.
        stale.clear();
        for (const std::size_t i : journal_rows) {
            const Segment& row = rows[i];
            if (row_slot[i] == no_slot) {
                continue;
            }
            const RowCache& known = known_at(i, row);
            if (known.revision != row.revision) {
                changed.push_back({&row, known.entry});
            } else if (!known.exact) {
                stale.push_back({&row, known.entry});
            }
        }
        fill_changed(file, space, view);
        bool raster_operation = false;
        for (const std::size_t i : journal_rows) {
            if (row_slot[i] != no_slot) {
                by_row[i].take(*by_row[i].entry);
                raster_operation |= by_row[i].raster_operation;
            }
        }
        if (raster_operation || loose_left) {
            return false;
        }
        // In row order, as add_changes would add them.
        std::sort(journal_rows.begin(), journal_rows.end());
        for (const std::size_t i : journal_rows) {
            SegmentState& state = shown.segments[i];
            state.revision = rows[i].revision;
            const std::size_t k = row_slot[i];
            if (k == no_slot) {
                continue;
            }
            const DeviceBox b = by_row[i].bounds;
            add_damage(damage, state.bounds);
            add_damage(damage, b);
            mark_strips(k, state.bounds, Mark::Clear);
            mark_strips(k, b, Mark::Set);
            state.bounds = b;
            order_bounds[k] = b;
            order_entries[k] = by_row[i].entry;
            set_slot_bounds(k, b);
        }
        return true;
    }

    // take(k) for each place k of the order whose bounds meet d (not empty), in order. A
    // rectangle meets a few dozen segments of a thousand: inside the frame its candidates come
    // from the strips (index_strips); elsewhere the boxes are tested 16 at a time into a bit
    // mask (SSE2 where there is SSE2), and a group without a hit costs one test.
    template <class Take>
    void touching(const DeviceBox& d, Take&& take_one) {
        const std::size_t n = order_bounds.size();
        const int* x0 = bounds_x0.data();
        const int* y0 = bounds_y0.data();
        const int* x1 = bounds_x1.data();
        const int* y1 = bounds_y1.data();
        // Bit j of the result: box k + j meets d.
        const auto meets = [&](std::size_t k, std::size_t count) {
            std::uint32_t bits = 0;
            for (std::size_t j = 0; j < count; ++j) {
                const bool hit = (x0[k + j] <= d.x1) & (d.x0 <= x1[k + j]) & (y0[k + j] <= d.y1) &
                                 (d.y0 <= y1[k + j]);
                bits |= static_cast<std::uint32_t>(hit) << j;
            }
            return bits;
        };
        const auto take = [&](std::size_t k, std::uint32_t bits) {
            for (; bits != 0; bits &= bits - 1) {
                take_one(k + static_cast<std::size_t>(std::countr_zero(bits)));
            }
        };
        int c0 = 0;
        int c1 = -1;
        int r0 = 0;
        int r1 = -1;
        if (strip_words == (n + 63) / 64 && d.x0 >= strip_frame.x0 && d.x1 <= strip_frame.x1 &&
            d.y0 >= strip_frame.y0 && d.y1 <= strip_frame.y1 && strips_of(d, c0, c1, r0, r1)) {
            // Inside the frame (as damage is): the candidates of the strips, tested exactly.
            const std::uint64_t* columns = strip_bits.data();
            const std::uint64_t* rows = columns + column_strips * strip_words;
            for (std::size_t w = 0; w < strip_words; ++w) {
                std::uint64_t across = 0;
                for (int c = c0; c <= c1; ++c) {
                    across |= columns[static_cast<std::size_t>(c) * strip_words + w];
                }
                std::uint64_t up = 0;
                for (int r = r0; r <= r1; ++r) {
                    up |= rows[static_cast<std::size_t>(r) * strip_words + w];
                }
                for (std::uint64_t bits = across & up; bits != 0; bits &= bits - 1) {
                    const std::size_t i = w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
                    if ((x0[i] <= d.x1) & (d.x0 <= x1[i]) & (y0[i] <= d.y1) & (d.y0 <= y1[i])) {
                        take_one(i);
                    }
                }
            }
            return;
        }
        std::size_t k = 0;
#if defined(__SSE2__)
        const __m128i left = _mm_set1_epi32(d.x0);
        const __m128i bottom = _mm_set1_epi32(d.y0);
        const __m128i right = _mm_set1_epi32(d.x1);
        const __m128i top = _mm_set1_epi32(d.y1);
        // The sign bits of four boxes that miss d: x0 > d.x1, d.x0 > x1, y0 > d.y1 or d.y0 > y1.
        const auto misses = [&](std::size_t i) {
            const auto load = [i](const int* v) {
                __m128i value;
                std::memcpy(&value, v + i, sizeof value);
                return value;
            };
            const __m128i miss = _mm_or_si128(
                _mm_or_si128(_mm_cmpgt_epi32(load(x0), right), _mm_cmpgt_epi32(left, load(x1))),
                _mm_or_si128(_mm_cmpgt_epi32(load(y0), top), _mm_cmpgt_epi32(bottom, load(y1))));
            return static_cast<std::uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(miss)));
        };
        for (; k + 16 <= n; k += 16) {
            const std::uint32_t hit =
                ~(misses(k) | misses(k + 4) << 4 | misses(k + 8) << 8 | misses(k + 12) << 12) &
                0xFFFFu;
            if (hit != 0) {
                take(k, hit);
            }
        }
#endif
        for (; k < n; k += 16) {
            take(k, meets(k, std::min<std::size_t>(16, n - k)));
        }
    }

    // Conservative bounds of the segments in order (each from its cached content box under
    // its transform: no walk, which is what a full frame of moving segments would otherwise
    // pay per segment before drawing), for culling them from bands. The map's entries are
    // found first, on this thread (that may insert them): find_entries; then bound_range on
    // any thread, each segment's in its own entry.
    void find_entries(const DisplayFile& file, const View& view,
                      std::span<const Segment* const> order) {
        use_view(view);
        forget_deleted(file);
        seen.ready = false; // order_bounds and order_entries are now another order's
        const std::size_t n = order.size();
        order_bounds.resize(n);
        order_entries.resize(n);
        // The entries by row position, as refresh finds them.
        const std::span<const Segment> rows = file.segments();
        if (by_row.size() != rows.size()) {
            by_row.assign(rows.size(), RowCache{});
        }
        for (std::size_t i = 0; i < n; ++i) {
            const Segment& row = *order[i];
            order_entries[i] = known_at(static_cast<std::size_t>(&row - rows.data()), row).entry;
        }
    }

    // The bounds of order[first, last) into order_bounds; whether any of them holds a raster
    // operation. A segment whose box cannot be bounded without a walk is walked.
    bool bound_range(const DisplayFile& file, const pipeline::DeviceSpace& space, const View& view,
                     std::span<const Segment* const> order, std::size_t first, std::size_t last) {
        bool whole = false;
        for (std::size_t i = first; i < last; ++i) {
            const Segment& row = *order[i];
            CacheEntry& e = *order_entries[i];
            const auto b = loose_bounds(e, file, space, row);
            whole = whole || e.contents.raster_operation;
            if (!b && (e.revision != row.revision || !e.exact)) {
                fill(e, file, space, view, row);
            }
            order_bounds[i] = to_box(b ? *b : e.bounds);
        }
        return whole;
    }
};

Renderer::Renderer(RenderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const Framebuffer& Renderer::front() const {
    return impl_->picture;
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
        // One thread needs no segment bounds (its bands come from the recorded geometry):
        // skipping them saves a walk of every changed segment.
        s.draw_whole(file, view, *space, order, target.view());
        return;
    }
    s.find_entries(file, view, order);
    s.draw_in_bands(file, view, *space, order, {}, target.view(), Impl::Bounding::Conservative);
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
    Framebuffer& target = s.picture;
    if (target.width() != width || target.height() != height) {
        target.resize(width, height);
        s.shown = {};
    }
    const Snapshot& old = s.shown;
    Snapshot& now = s.spare;
    now.valid = true;
    now.whole = false;
    now.view = view;
    const auto space = pipeline::device_space(view);
    if (!space || width == 0 || height == 0) {
        target.clear(view.background);
        now.segments.clear();
        std::swap(s.shown, now);
        s.seen.ready = false;
        return target;
    }
    const std::span<const Segment> rows = file.segments();
    // The damage: old and new bounds of every segment that changed, appeared or went away:
    // from the display file's journal when it can say, else from a pass over every row.
    std::vector<DeviceBox>& damage = s.frame_damage;
    damage.clear();
    // The last picture can be patched: incremental frames, one shown, under this view.
    const bool follows = s.options.incremental == Incremental::On && old.valid && old.view == view;
    const bool journaled =
        follows && !old.whole && s.patch_from_journal(file, *space, view, rows, damage);
    bool whole = false;
    bool can_patch = journaled;
    if (!journaled) {
        damage.clear();
        s.refresh(file, *space, view, rows, now);
        whole = s.bounds_in_order(rows, now);
        s.index_strips(space->clip_pixels);
        now.whole = whole;
        can_patch = follows && !whole;
        if (can_patch) {
            s.add_changes_of(old, now, damage);
        }
    }
    const std::span<const Segment* const> order = s.frame_order;
    s.seen = {true, file.journal_epoch(), file.revision(),
              reinterpret_cast<std::uintptr_t>(rows.data()), rows.size()};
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
        // in priority order, clipped to it. The segments and their line art are found first,
        // on this thread (finding line art may record it); the rectangles do not overlap
        // (add_damage merges those that do), so they can then be drawn on several threads.
        const PixelView pixels = target.view();
        s.stats = RenderStats{false, 0, 0, 0, journaled, 1};
        s.patches.clear();
        s.patch_rows.clear();
        s.patch_art.clear();
        for (const DeviceBox& d : damage) {
            if (d.empty()) {
                continue;
            }
            const std::size_t first = s.patch_rows.size();
            // Segments that stayed as they were are drawn from their line art, where they have
            // some: only its runs that meet d.
            s.touching(d, [&](std::size_t k) {
                const Segment& row = *order[k];
                Impl::CacheEntry* e = s.order_entries[k];
                s.patch_rows.push_back(&row);
                s.patch_art.push_back(e ? s.art_of(*e, file, *space, view, row) : nullptr);
            });
            const std::size_t count = s.patch_rows.size() - first;
            s.patches.push_back({d, first, count});
            ++s.stats.damaged_rects;
            s.stats.damaged_pixels += static_cast<std::size_t>(area(d));
            s.stats.segments_drawn += count;
        }
        const auto draw_patch = [&](unsigned i) {
            const Impl::Patch& patch = s.patches[i];
            const DeviceBox& d = patch.box;
            // The rectangle's rows lie in different pages of a frame mostly outside the cache
            // (the damage was last drawn long ago): each row is asked for a few rows before
            // it is cleared, so that its misses overlap the clearing of the rows before it
            // (W7 / W6 0.116-0.118 -> 0.098-0.104 in one process, alternated).
            constexpr int rows_ahead = 8;
            const int columns = d.x1 - d.x0 + 1;
            const auto prefetch_row = [&](int y) {
                const std::uint32_t* row = pixels.row(height - 1 - y) + d.x0;
                for (int x = 0; x < columns; x += 16) {
                    __builtin_prefetch(row + x, 1);
                }
                __builtin_prefetch(row + columns - 1, 1);
            };
            for (int y = d.y0; y <= std::min(d.y1, d.y0 + rows_ahead - 1); ++y) {
                prefetch_row(y);
            }
            const std::uint32_t background = view.background.argb;
            int y = d.y0;
            for (; y + rows_ahead <= d.y1; ++y) {
                clear_row(pixels.row(height - 1 - y) + d.x0, columns, background,
                          pixels.row(height - 1 - y - rows_ahead) + d.x0);
            }
            for (; y <= d.y1; ++y) {
                raster::fill_pixels(pixels.row(height - 1 - y) + d.x0, columns, background);
            }
            pipeline::draw_segments(
                file, view.background, *space,
                std::span<const Segment* const>(s.patch_rows).subspan(patch.first, patch.count),
                std::span<const pipeline::LineArt* const>(s.patch_art)
                    .subspan(patch.first, patch.count),
                pixels, d);
        };
        const auto patches = static_cast<unsigned>(s.patches.size());
        if (s.pool.threads() > 1 && patches > 1 && damaged_area >= Impl::parallel_patch_area) {
            s.stats.threads = s.pool.threads();
            s.pool.run(patches, draw_patch);
        } else {
            for (unsigned i = 0; i < patches; ++i) {
                draw_patch(i);
            }
        }
    }
    if (!journaled) {
        std::swap(s.shown, now); // now: the old snapshot, to be reused
    }
    return target;
}

} // namespace df
