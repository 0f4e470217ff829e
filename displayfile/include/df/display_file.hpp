// DisplayFile: one store of instructions grouped into segments, the segment table, and the
// segment operations of ../shared/spec/segments.md (the seed's UNIT 4 algorithms).
#pragma once

#include <df/attributes.hpp>
#include <df/error.hpp>
#include <df/geometry.hpp>
#include <df/instruction.hpp>
#include <df/transform.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace df {

// 0 is the unnamed segment; user names are 1 … 2^31-1.
using SegmentName = std::int64_t;
inline constexpr SegmentName unnamed_segment = 0;
inline constexpr SegmentName max_segment_name = 2147483647;

constexpr bool is_valid_name(SegmentName name) {
    return name >= 1 && name <= max_segment_name;
}

// One row of the segment table.
struct Segment {
    SegmentName name = 0;
    std::size_t start = 0; // index of the first instruction in the store
    std::size_t size = 0;  // number of instructions
    SegmentAttributes attributes;
    // Where the segment's operand pools begin (its PoolRefs are relative to these).
    std::size_t values_start = 0;
    std::size_t values_size = 0;
    std::size_t text_start = 0;
    std::size_t text_size = 0;
    // Changes whenever the segment's contents or attributes do; unique in the process, so an
    // equal revision means an equal segment.
    std::uint64_t revision = 0;
    // Changes whenever the segment's instructions do (not its attributes); unique in the
    // process like revision, so that what depends only on the contents (their world-space
    // box) can be cached across transform changes.
    std::uint64_t contents_revision = 0;
};

// A read-only view of one segment's instructions and operands, for the interpreter.
struct SegmentView {
    const Segment* segment = nullptr;
    std::span<const Instruction> instructions;
    std::span<const double> values;
    std::string_view text;

    std::span<const double> operator[](PoolRef ref) const {
        return values.subspan(ref.first, ref.count);
    }
    std::string_view chars(PoolRef ref) const { return text.substr(ref.first, ref.count); }
};

// Limits a display file enforces (LimitExceeded when passed); raise them for big scenes.
struct Limits {
    std::size_t max_instructions = std::size_t{1} << 28;
    // Named segments (segment 0 not counted). A delete shifts the table rows after it (the
    // seed's compaction), so a delete costs O(segments); this bounds it, and the table's memory.
    std::size_t max_segments = std::size_t{1} << 20;
    std::size_t max_points_per_primitive = std::size_t{1} << 24;
    std::size_t max_text_length = std::size_t{1} << 20;
    std::uint32_t max_line_width = 4096;
    std::uint32_t max_text_size = 1024;
};

class DisplayFile {
public:
    DisplayFile();
    explicit DisplayFile(Limits limits);

    // Segment operations. Each either succeeds or throws df::Error and changes nothing.
    void create_segment(SegmentName name);
    void close_segment();
    void delete_segment(SegmentName name);
    void rename_segment(SegmentName old_name, SegmentName new_name);
    void new_frame(); // clears the unnamed segment 0

    void set_visibility(SegmentName name, Visibility visibility);
    void set_highlighting(SegmentName name, Highlighting highlighting);
    void set_priority(SegmentName name, double priority);
    void set_detectability(SegmentName name, Detectability detectability);
    void set_transform(SegmentName name, const Transform2D& transform);

    // Attributes, recorded into the open segment (or segment 0) when they change its state.
    void set_color(Color color);
    void set_line_style(LineStyle style, std::uint16_t pattern = 0xFFFF);
    void set_line_width(std::uint32_t width);
    void set_fill(FillStyle style, Color color, std::uint64_t pattern = 0);
    void set_line_algorithm(LineAlgorithm algorithm);
    void set_text_size(std::uint32_t scale);
    void set_text_direction(TextDirection direction);
    void set_marker(MarkerType type);
    void set_pick_id(std::int32_t id);

    // Primitives, in world coordinates, recorded into the open segment (or segment 0).
    void move(Point to);
    void line(Point to);
    void point(Point at);
    void polyline(std::span<const Point> points);
    void polygon(std::span<const Point> points);
    void rect(Point corner1, Point corner2);
    void bar(Point corner1, Point corner2);
    void circle(Point center, double radius);
    void fill_circle(Point center, double radius);
    void ellipse(Point center, double radius_x, double radius_y);
    void fill_ellipse(Point center, double radius_x, double radius_y);
    void arc(Point center, double radius, double start_degrees, double end_degrees);
    void elliptical_arc(Point center, double radius_x, double radius_y, double start_degrees,
                        double end_degrees);
    void pie_slice(Point center, double radius, double start_degrees, double end_degrees);
    void sector(Point center, double radius_x, double radius_y, double start_degrees,
                double end_degrees);
    void bezier(std::span<const Point> control_points);
    void bspline(std::uint32_t order, std::span<const Point> control_points);
    void hermite(Point p0, Point p1, Point tangent0, Point tangent1);
    void text(Point top_left, std::string_view chars);
    void mark(Point at);
    void flood_fill(Point seed);
    void boundary_fill(Point seed, Color border);

    // Capacity for this many more instructions (and pool values), so that building a large
    // display file does not reallocate as it grows.
    void reserve(std::size_t instructions, std::size_t values = 0);

    // Queries.
    std::optional<Segment> segment(SegmentName name) const;
    bool contains(SegmentName name) const { return index_.contains(name); }
    // The rows in store order. New segments always start at the free index, so for named
    // segments this is creation order: equal priorities are drawn in this order.
    std::span<const Segment> segments() const { return rows_; }
    std::optional<SegmentName> open_segment() const { return open_; }
    SegmentView view(SegmentName name) const; // throws NoSuchSegment
    SegmentView view(const Segment& row) const;
    std::span<const Instruction> instructions() const { return store_; }
    std::size_t free_index() const { return store_.size(); }
    // The attribute state at the end of the receiving segment (what the next primitive gets).
    const AttributeState& current_attributes() const { return current_; }
    // Changes on every successful mutating call: a cheap "did anything change" for viewers.
    std::uint64_t revision() const { return revision_; }

    // The change journal, for incremental redraw: which rows may have changed since an earlier
    // revision of this object, so that a renderer need not compare every row each frame.
    // journal_epoch() names this object's history: it is new (unique in the process) for every
    // DisplayFile constructed, copied or moved into, and for one moved from, so a stamp
    // (epoch, revision) taken from one object never matches another.
    std::uint64_t journal_epoch() const { return journal_.epoch(); }
    // The positions in segments() of every row whose revision changed since this object's
    // revision `revision` under `epoch` (oldest change first; a row may be listed more than
    // once, and a listed row may not have changed: compare revisions); row positions and the
    // table's rows are then those of that revision. std::nullopt when the journal cannot say:
    // another epoch, a revision it never saw or no longer remembers (it keeps the last
    // journal_capacity changes, and forgets the half oldest when full; appends to one segment
    // in a row count as one change, which answers for the last of them only), or a change of
    // the table since (a segment created, closed, deleted or renamed: the journal restarts).
    // The span lasts until the next mutating call.
    std::optional<std::span<const std::size_t>> changes_since(std::uint64_t epoch,
                                                              std::uint64_t revision) const {
        return journal_.since(epoch, revision);
    }
    static constexpr std::size_t journal_capacity = 256;
    const Limits& limits() const { return limits_; }

    // Equal segment tables (names, starts, sizes, attributes, order) and instructions.
    friend bool operator==(const DisplayFile& a, const DisplayFile& b);

private:
    // The rows touched since a base revision, one entry per change (appends to one segment in
    // a row share an entry, which then holds the last revision).
    enum class Entry : std::uint8_t { New, JoinLast };
    class Journal {
    public:
        Journal();
        Journal(const Journal& other); // the same entries under a new epoch
        Journal& operator=(const Journal& other);
        Journal(Journal&& other) noexcept; // both sides get a new epoch
        Journal& operator=(Journal&& other) noexcept;
        ~Journal() = default;

        std::uint64_t epoch() const { return epoch_; }
        // Row `row` changed, and the file's revision is now `revision`; JoinLast: into the last
        // entry when it is the same row's and was noted JoinLast too (its revision is then no
        // longer answered for).
        // Inline, since every append notes: a few instructions while the journal has room.
        void note(std::size_t row, std::uint64_t revision, Entry entry) noexcept {
            if (entry == Entry::JoinLast && last_joins_ && rows_[count_ - 1] == row) {
                after_[count_ - 1] = revision;
                return;
            }
            if (count_ < rows_.size()) {
                rows_[count_] = row;
                after_[count_] = revision;
                ++count_;
                last_joins_ = entry == Entry::JoinLast;
                return;
            }
            note_making_room(row, revision, entry);
        }
        // Nothing before `revision` is known any more.
        void restart(std::uint64_t revision) noexcept;
        std::optional<std::span<const std::size_t>> since(std::uint64_t epoch,
                                                          std::uint64_t revision) const;

    private:
        void note_making_room(std::size_t row, std::uint64_t revision, Entry entry) noexcept;

        std::uint64_t epoch_ = 0;
        std::uint64_t base_ = 0; // the revision before the first entry
        // The entries, oldest first: count_ of them in two arrays of journal_capacity (allocated
        // at the first change): row positions, and the file's revision after each change.
        std::size_t count_ = 0;
        std::vector<std::size_t> rows_;
        std::vector<std::uint64_t> after_;
        bool last_joins_ = false; // the last entry (there is one) takes JoinLast notes of its row
    };

    Segment& settable_row(SegmentName name);
    void touch(Segment& row, Entry entry = Entry::New);
    void touch_contents(Segment& row, Entry entry = Entry::New);
    void remove_contents(std::size_t position);
    std::size_t position_of(std::uint64_t order) const;
    void append(const Instruction& instruction);
    // Appends values to the pool and op (with op.*field referring to them) to the store, or
    // neither.
    template <class Op>
    void append_pooled(Op op, PoolRef Op::*field, std::span<const double> values);
    template <class Op>
    void append_points(Op op, PoolRef Op::*field, std::span<const Point> points,
                       std::size_t minimum, std::string_view what);

    Limits limits_;
    std::vector<Instruction> store_;
    std::vector<double> values_;
    std::string text_;
    std::vector<Segment> rows_; // store order
    // A key per row, strictly increasing along rows_: a row only ever joins at the end
    // (create, close) and leaves (delete), so the keys stay sorted and the index maps a name to
    // its row's key, found by binary search. A delete then needs no re-indexing of the rows
    // after it (it was O(segments) hash updates per delete).
    std::vector<std::uint64_t> order_;
    std::uint64_t next_order_ = 0;
    std::unordered_map<SegmentName, std::uint64_t> index_; // name → its row's key in order_
    std::optional<SegmentName> open_;
    AttributeState current_; // of the receiving segment
    std::uint64_t revision_ = 0;
    Journal journal_;
};

} // namespace df
