// DisplayFile: the segment operations of the seed's UNIT 4 (create, close, delete with
// compaction, rename) on one instruction store, with the contract's errors and the strong
// guarantee (a failed call changes nothing).
//
// Invariants: rows_ are in store order and tile the store (row i+1 starts where row i ends);
// the receiving segment (the open one, or segment 0 when none is open) is always rows_.back(),
// so every append goes to the end of the store and of both pools.
#include <df/display_file.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <utility>

namespace df {

namespace {

[[noreturn]] void fail(ErrorCode code, std::string_view message) {
    throw Error(code, std::string(message));
}

void check_finite(double v) {
    if (!std::isfinite(v)) {
        fail(ErrorCode::InvalidCoordinate, "Coordinate is not a finite number");
    }
}

void check_finite(Point p) {
    check_finite(p.x);
    check_finite(p.y);
}

void check_radius(double r) {
    check_finite(r);
    if (r < 0) {
        fail(ErrorCode::InvalidArgument, "Radius must not be negative");
    }
}

// An enum value outside its declared enumerators (only a cast makes one) is refused: the
// interpreter and the script writer would otherwise meet a value they have no meaning for.
template <class Enum>
void check_enumerator(Enum value, Enum last, std::string_view what) {
    if (static_cast<unsigned>(value) > static_cast<unsigned>(last)) {
        fail(ErrorCode::InvalidArgument,
             fmt::format("{} {} is not a valid value", what, static_cast<unsigned>(value)));
    }
}

// Revisions are unique in the process (not per display file), so that an equal revision means
// an equal state even across deleted and re-created segments or copies of a display file: a
// renderer's cache keyed by revision can never be fooled.
// Each thread takes blocks of numbers from one atomic counter, so an append costs no atomic
// operation.
std::uint64_t next_revision() {
    constexpr std::uint64_t block = std::uint64_t{1} << 20;
    static std::atomic<std::uint64_t> counter{0};
    thread_local std::uint64_t next = 0;
    thread_local std::uint64_t end = 0;
    if (next == end) {
        next = counter.fetch_add(block, std::memory_order_relaxed);
        end = next + block;
    }
    return ++next;
}

// A journal epoch, unique in the process.
std::uint64_t next_epoch() {
    static std::atomic<std::uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

} // namespace

// ---- the change journal -----------------------------------------------------------------

DisplayFile::Journal::Journal() : epoch_(next_epoch()) {}

DisplayFile::Journal::Journal(const Journal& other)
    : epoch_(next_epoch()), base_(other.base_), count_(other.count_), rows_(other.rows_),
      after_(other.after_), last_joins_(other.last_joins_) {}

DisplayFile::Journal& DisplayFile::Journal::operator=(const Journal& other) {
    if (this != &other) {
        rows_ = other.rows_;
        after_ = other.after_;
        count_ = other.count_;
        base_ = other.base_;
        last_joins_ = other.last_joins_;
    }
    epoch_ = next_epoch();
    return *this;
}

DisplayFile::Journal::Journal(Journal&& other) noexcept
    : epoch_(next_epoch()), base_(other.base_), count_(other.count_), rows_(std::move(other.rows_)),
      after_(std::move(other.after_)), last_joins_(other.last_joins_) {
    other.epoch_ = next_epoch();
    other.rows_.clear();
    other.after_.clear();
    other.restart(count_ == 0 ? base_ : after_[count_ - 1]);
}

DisplayFile::Journal& DisplayFile::Journal::operator=(Journal&& other) noexcept {
    if (this != &other) {
        base_ = other.base_;
        count_ = other.count_;
        rows_ = std::move(other.rows_);
        after_ = std::move(other.after_);
        last_joins_ = other.last_joins_;
        other.epoch_ = next_epoch();
        other.rows_.clear();
        other.after_.clear();
        other.restart(count_ == 0 ? base_ : after_[count_ - 1]);
    }
    epoch_ = next_epoch();
    return *this;
}

void DisplayFile::Journal::note_making_room(std::size_t row, std::uint64_t revision,
                                            Entry entry) noexcept {
    if (rows_.size() != journal_capacity || after_.size() != journal_capacity) {
        try {
            rows_.resize(journal_capacity);
            after_.resize(journal_capacity);
        } catch (...) {
            rows_.clear();
            after_.clear();
            restart(revision); // without room, nothing older can be answered for
            return;
        }
    }
    if (count_ == journal_capacity) {
        // The oldest half goes: the revision after it becomes the base.
        constexpr std::size_t half = journal_capacity / 2;
        base_ = after_[half - 1];
        std::copy(rows_.begin() + half, rows_.end(), rows_.begin());
        std::copy(after_.begin() + half, after_.end(), after_.begin());
        count_ = half;
    }
    rows_[count_] = row;
    after_[count_] = revision;
    ++count_;
    last_joins_ = entry == Entry::JoinLast;
}

void DisplayFile::Journal::restart(std::uint64_t revision) noexcept {
    count_ = 0;
    base_ = revision;
    last_joins_ = false;
}

std::optional<std::span<const std::size_t>>
DisplayFile::Journal::since(std::uint64_t epoch, std::uint64_t revision) const {
    if (epoch != epoch_) {
        return std::nullopt;
    }
    // Revisions come from per-thread blocks, so they need not rise along the journal: the
    // entry is found by equality, from the newest back (a recent revision is a short search).
    const std::span<const std::size_t> rows(rows_.data(), count_);
    for (std::size_t k = count_; k-- > 0;) {
        if (after_[k] == revision) {
            return rows.subspan(k + 1);
        }
    }
    if (revision == base_) {
        return rows;
    }
    return std::nullopt;
}

// ---- revisions --------------------------------------------------------------------------

void DisplayFile::touch(Segment& row, Entry entry) {
    row.revision = next_revision();
    revision_ = row.revision;
    journal_.note(static_cast<std::size_t>(&row - rows_.data()), revision_, entry);
}

void DisplayFile::touch_contents(Segment& row, Entry entry) {
    touch(row, entry);
    row.contents_revision = row.revision;
}

DisplayFile::DisplayFile() : DisplayFile(Limits{}) {}

DisplayFile::DisplayFile(Limits limits) : limits_(limits) {
    rows_.push_back(Segment{});
    order_.push_back(next_order_);
    index_.emplace(unnamed_segment, next_order_++);
}

std::size_t DisplayFile::position_of(std::uint64_t order) const {
    // A binary search whose halving is a select, not a branch: the names an application sets
    // attributes of come in no order a branch predictor could follow (W6's 1,000 set_transform
    // calls a frame, ten halvings each, half of them mispredicted in std::lower_bound).
    const std::uint64_t* const first = order_.data();
    const std::uint64_t* base = first;
    std::size_t n = order_.size();
    assert(n > 0);
    while (n > 1) {
        const std::size_t half = n / 2;
        base = base[half] <= order ? base + half : base;
        n -= half;
    }
    assert(*base == order);
    return static_cast<std::size_t>(base - first);
}

// ---- segment operations -----------------------------------------------------------------

void DisplayFile::create_segment(SegmentName name) {
    if (open_) {
        fail(ErrorCode::SegmentStillOpen, "Segment is still open");
    }
    if (!is_valid_name(name)) {
        fail(ErrorCode::InvalidName, "Segment name is not a valid name");
    }
    if (contains(name)) {
        fail(ErrorCode::NameExists, "Segment name already exists in name list");
    }
    if (rows_.size() - 1 >= limits_.max_segments) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("Display file has too many segments ({})", limits_.max_segments));
    }
    if (rows_.size() == rows_.capacity()) {
        rows_.reserve(2 * rows_.size() + 8); // may throw; nothing changed yet
    }
    if (order_.size() == order_.capacity()) {
        order_.reserve(2 * order_.size() + 8);
    }
    index_.emplace(name, next_order_);
    Segment row;
    row.name = name;
    row.start = store_.size();
    row.values_start = values_.size();
    row.text_start = text_.size();
    rows_.push_back(row); // cannot throw: reserved
    order_.push_back(next_order_++);
    open_ = name;
    current_ = AttributeState{};
    touch_contents(rows_.back());
    journal_.restart(revision_); // a new row
}

void DisplayFile::close_segment() {
    if (!open_) {
        fail(ErrorCode::NoSegmentOpen, "No segment is open now");
    }
    // Seed CLOSE-SEGMENT steps 2-5: drop whatever segment 0 held and start a fresh, empty
    // segment 0 at the next free position, which is after the segment just closed.
    std::uint64_t& zero_order = index_.at(unnamed_segment);
    const std::size_t zero = position_of(zero_order);
    remove_contents(zero);
    std::rotate(rows_.begin() + static_cast<std::ptrdiff_t>(zero),
                rows_.begin() + static_cast<std::ptrdiff_t>(zero) + 1, rows_.end());
    // The keys of the rows that moved down stay as they are (still increasing); segment 0
    // takes a new, largest key at the end.
    order_.erase(order_.begin() + static_cast<std::ptrdiff_t>(zero));
    order_.push_back(next_order_); // cannot throw: the erase made room
    zero_order = next_order_++;
    Segment& fresh = rows_.back();
    fresh.start = store_.size();
    fresh.values_start = values_.size();
    fresh.text_start = text_.size();
    open_.reset();
    current_ = AttributeState{};
    touch_contents(fresh);
    journal_.restart(revision_); // the rows after segment 0 moved down
}

void DisplayFile::delete_segment(SegmentName name) {
    if (!is_valid_name(name)) {
        fail(ErrorCode::InvalidName, "Segment name is not a valid name");
    }
    if (open_ == name) {
        fail(ErrorCode::DeleteOpenSegment, "Can't delete an open segment");
    }
    const auto found = index_.find(name);
    if (found == index_.end()) {
        fail(ErrorCode::NoSuchSegment, "Segment does not exist");
    }
    const std::size_t position = position_of(found->second);
    remove_contents(position); // seed steps 4-7: shift what follows, lower their starts
    rows_.erase(rows_.begin() + static_cast<std::ptrdiff_t>(position));
    order_.erase(order_.begin() + static_cast<std::ptrdiff_t>(position));
    index_.erase(found);
    revision_ = next_revision();
    journal_.restart(revision_); // the rows after it moved down
}

void DisplayFile::rename_segment(SegmentName old_name, SegmentName new_name) {
    if (!is_valid_name(old_name) || !is_valid_name(new_name)) {
        fail(ErrorCode::InvalidNames, "Segment names are not valid names");
    }
    if (open_ == old_name || open_ == new_name) {
        fail(ErrorCode::SegmentsStillOpen, "Segments are still open");
    }
    const auto found = index_.find(old_name);
    if (found == index_.end()) {
        fail(ErrorCode::NoSuchSegment, "Segment does not exist");
    }
    if (contains(new_name)) {
        fail(ErrorCode::NameExists, "Segment name already exists");
    }
    // The table row moves to the new name; the instructions stay where they are.
    const std::uint64_t order = found->second;
    const std::size_t position = position_of(order);
    index_.emplace(new_name, order); // may throw; nothing changed yet
    index_.erase(old_name);
    Segment& row = rows_[position];
    row.name = new_name;
    touch(row);
    journal_.restart(revision_); // a name left and another came
}

void DisplayFile::new_frame() {
    const std::size_t zero = position_of(index_.at(unnamed_segment));
    remove_contents(zero);
    if (!open_) {
        current_ = AttributeState{};
    }
    revision_ = next_revision();
    journal_.note(zero, revision_, Entry::New);
}

// Removes a row's instructions and pool values and shifts the rows that follow down.
void DisplayFile::remove_contents(std::size_t position) {
    Segment& row = rows_[position];
    if (row.size == 0 && row.values_size == 0 && row.text_size == 0) {
        return; // seed DELETE step 4: nothing to shift
    }
    const auto first = static_cast<std::ptrdiff_t>(row.start);
    const auto vfirst = static_cast<std::ptrdiff_t>(row.values_start);
    // Trivially copyable elements: each erase is one memmove of what follows.
    store_.erase(store_.begin() + first,
                 store_.begin() + first + static_cast<std::ptrdiff_t>(row.size));
    values_.erase(values_.begin() + vfirst,
                  values_.begin() + vfirst + static_cast<std::ptrdiff_t>(row.values_size));
    text_.erase(row.text_start, row.text_size);
    for (std::size_t i = position + 1; i < rows_.size(); ++i) {
        rows_[i].start -= row.size;
        rows_[i].values_start -= row.values_size;
        rows_[i].text_start -= row.text_size;
    }
    row.size = 0;
    row.values_size = 0;
    row.text_size = 0;
    touch_contents(row);
}

// ---- segment attributes -----------------------------------------------------------------

Segment& DisplayFile::settable_row(SegmentName name) {
    if (!is_valid_name(name)) {
        fail(ErrorCode::InvalidName, "Segment name is not a valid name");
    }
    const auto found = index_.find(name);
    if (found == index_.end()) {
        fail(ErrorCode::NoSuchSegment, "Segment does not exist");
    }
    return rows_[position_of(found->second)];
}

void DisplayFile::set_visibility(SegmentName name, Visibility visibility) {
    Segment& row = settable_row(name);
    check_enumerator(visibility, Visibility::Visible, "Visibility");
    row.attributes.visibility = visibility;
    touch(row);
}

void DisplayFile::set_highlighting(SegmentName name, Highlighting highlighting) {
    Segment& row = settable_row(name);
    check_enumerator(highlighting, Highlighting::On, "Highlighting");
    row.attributes.highlighting = highlighting;
    touch(row);
}

void DisplayFile::set_priority(SegmentName name, double priority) {
    Segment& row = settable_row(name);
    if (!(priority >= 0.0 && priority <= 1.0)) {
        fail(ErrorCode::InvalidPriority, "Segment priority is outside [0,1]");
    }
    row.attributes.priority = priority;
    touch(row);
}

void DisplayFile::set_detectability(SegmentName name, Detectability detectability) {
    Segment& row = settable_row(name);
    check_enumerator(detectability, Detectability::Detectable, "Detectability");
    row.attributes.detectability = detectability;
    touch(row);
}

void DisplayFile::set_transform(SegmentName name, const Transform2D& transform) {
    Segment& row = settable_row(name);
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) {
            check_finite(transform.at(r, c));
        }
    }
    row.attributes.transform = transform;
    touch(row);
}

// ---- appending --------------------------------------------------------------------------

void DisplayFile::append(const Instruction& instruction) {
    if (store_.size() >= limits_.max_instructions) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("Display file is full ({} instructions)", limits_.max_instructions));
    }
    store_.push_back(instruction); // strong guarantee of push_back
    Segment& row = rows_.back();
    ++row.size;
    // Building a segment appends many instructions to it in a row: one entry for all.
    touch_contents(row, Entry::JoinLast);
}

template <class Op>
void DisplayFile::append_pooled(Op op, PoolRef Op::*field, std::span<const double> values) {
    for (double v : values) {
        check_finite(v);
    }
    Segment& row = rows_.back();
    const std::size_t old_size = values_.size();
    if (row.values_size + values.size() > 0xFFFFFFFFu) {
        fail(ErrorCode::LimitExceeded, "Segment holds too many coordinates");
    }
    op.*field = PoolRef{static_cast<std::uint32_t>(row.values_size),
                        static_cast<std::uint32_t>(values.size())};
    values_.insert(values_.end(), values.begin(), values.end());
    try {
        append(op);
    } catch (...) {
        values_.resize(old_size);
        throw;
    }
    row.values_size += values.size();
}

template <class Op>
void DisplayFile::append_points(Op op, PoolRef Op::*field, std::span<const Point> points,
                                std::size_t minimum, std::string_view what) {
    if (points.size() < minimum) {
        fail(ErrorCode::InvalidArgument, fmt::format("{} needs at least {} points", what, minimum));
    }
    if (points.size() > limits_.max_points_per_primitive) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("{} has more than {} points", what, limits_.max_points_per_primitive));
    }
    std::vector<double> flat;
    flat.reserve(points.size() * 2);
    for (const Point& p : points) {
        flat.push_back(p.x);
        flat.push_back(p.y);
    }
    append_pooled(op, field, flat);
}

// ---- attributes -------------------------------------------------------------------------
// Each is recorded only when it changes the receiving segment's current state.

void DisplayFile::set_color(Color color) {
    if (current_.color == color) {
        return;
    }
    append(op::SetColor{color});
    current_.color = color;
}

void DisplayFile::set_line_style(LineStyle style, std::uint16_t pattern) {
    check_enumerator(style, LineStyle::Pattern, "Line style");
    if (style != LineStyle::Pattern) {
        pattern = 0xFFFF; // only a user style has a pattern of its own
    }
    if (current_.line_style == style && current_.line_pattern == pattern) {
        return;
    }
    append(op::SetLineStyle{style, pattern});
    current_.line_style = style;
    current_.line_pattern = pattern;
}

void DisplayFile::set_line_width(std::uint32_t width) {
    if (width < 1) {
        fail(ErrorCode::InvalidArgument, "Line width must be at least 1");
    }
    if (width > limits_.max_line_width) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("Line width is more than {}", limits_.max_line_width));
    }
    if (current_.line_width == width) {
        return;
    }
    append(op::SetLineWidth{width});
    current_.line_width = width;
}

void DisplayFile::set_fill(FillStyle style, Color color, std::uint64_t pattern) {
    check_enumerator(style, FillStyle::Pattern, "Fill style");
    if (style != FillStyle::Pattern) {
        pattern = 0;
    }
    if (current_.fill_style == style && current_.fill_color == color &&
        current_.fill_pattern == pattern) {
        return;
    }
    append(op::SetFill{style, color, pattern});
    current_.fill_style = style;
    current_.fill_color = color;
    current_.fill_pattern = pattern;
}

void DisplayFile::set_line_algorithm(LineAlgorithm algorithm) {
    check_enumerator(algorithm, LineAlgorithm::Dda, "Line algorithm");
    if (current_.line_algorithm == algorithm) {
        return;
    }
    append(op::SetLineAlgorithm{algorithm});
    current_.line_algorithm = algorithm;
}

void DisplayFile::set_text_size(std::uint32_t scale) {
    if (scale < 1) {
        fail(ErrorCode::InvalidArgument, "Text size must be at least 1");
    }
    if (scale > limits_.max_text_size) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("Text size is more than {}", limits_.max_text_size));
    }
    if (current_.text_size == scale) {
        return;
    }
    append(op::SetTextSize{scale});
    current_.text_size = scale;
}

void DisplayFile::set_text_direction(TextDirection direction) {
    check_enumerator(direction, TextDirection::Vertical, "Text direction");
    if (current_.text_direction == direction) {
        return;
    }
    append(op::SetTextDirection{direction});
    current_.text_direction = direction;
}

void DisplayFile::set_marker(MarkerType type) {
    check_enumerator(type, MarkerType::Cross, "Marker type");
    if (current_.marker == type) {
        return;
    }
    append(op::SetMarker{type});
    current_.marker = type;
}

void DisplayFile::set_pick_id(std::int32_t id) {
    if (current_.pick_id == id) {
        return;
    }
    append(op::SetPickId{id});
    current_.pick_id = id;
}

// ---- primitives -------------------------------------------------------------------------

void DisplayFile::move(Point to) {
    check_finite(to);
    append(op::Move{to});
}

void DisplayFile::line(Point to) {
    check_finite(to);
    append(op::Line{to});
}

void DisplayFile::point(Point at) {
    check_finite(at);
    append(op::Dot{at});
}

void DisplayFile::polyline(std::span<const Point> points) {
    append_points(op::Polyline{}, &op::Polyline::points, points, 2, "polyline");
}

void DisplayFile::polygon(std::span<const Point> points) {
    append_points(op::Polygon{}, &op::Polygon::points, points, 3, "polygon");
}

void DisplayFile::rect(Point corner1, Point corner2) {
    const double v[] = {corner1.x, corner1.y, corner2.x, corner2.y};
    append_pooled(op::Rect{}, &op::Rect::corners, v);
}

void DisplayFile::bar(Point corner1, Point corner2) {
    const double v[] = {corner1.x, corner1.y, corner2.x, corner2.y};
    append_pooled(op::Bar{}, &op::Bar::corners, v);
}

void DisplayFile::circle(Point center, double radius) {
    check_finite(center);
    check_radius(radius);
    append(op::Circle{center, radius});
}

void DisplayFile::fill_circle(Point center, double radius) {
    check_finite(center);
    check_radius(radius);
    append(op::FillCircle{center, radius});
}

void DisplayFile::ellipse(Point center, double radius_x, double radius_y) {
    check_finite(center);
    check_radius(radius_x);
    check_radius(radius_y);
    const double v[] = {center.x, center.y, radius_x, radius_y};
    append_pooled(op::Ellipse{}, &op::Ellipse::params, v);
}

void DisplayFile::fill_ellipse(Point center, double radius_x, double radius_y) {
    check_finite(center);
    check_radius(radius_x);
    check_radius(radius_y);
    const double v[] = {center.x, center.y, radius_x, radius_y};
    append_pooled(op::FillEllipse{}, &op::FillEllipse::params, v);
}

void DisplayFile::arc(Point center, double radius, double start_degrees, double end_degrees) {
    check_finite(center);
    check_radius(radius);
    const double v[] = {center.x, center.y, radius, start_degrees, end_degrees};
    append_pooled(op::Arc{}, &op::Arc::params, v);
}

void DisplayFile::elliptical_arc(Point center, double radius_x, double radius_y,
                                 double start_degrees, double end_degrees) {
    check_finite(center);
    check_radius(radius_x);
    check_radius(radius_y);
    const double v[] = {center.x, center.y, radius_x, radius_y, start_degrees, end_degrees};
    append_pooled(op::EllipticalArc{}, &op::EllipticalArc::params, v);
}

void DisplayFile::pie_slice(Point center, double radius, double start_degrees, double end_degrees) {
    check_finite(center);
    check_radius(radius);
    const double v[] = {center.x, center.y, radius, start_degrees, end_degrees};
    append_pooled(op::PieSlice{}, &op::PieSlice::params, v);
}

void DisplayFile::sector(Point center, double radius_x, double radius_y, double start_degrees,
                         double end_degrees) {
    check_finite(center);
    check_radius(radius_x);
    check_radius(radius_y);
    const double v[] = {center.x, center.y, radius_x, radius_y, start_degrees, end_degrees};
    append_pooled(op::Sector{}, &op::Sector::params, v);
}

void DisplayFile::bezier(std::span<const Point> control_points) {
    append_points(op::Bezier{}, &op::Bezier::points, control_points, 2, "bezier");
}

void DisplayFile::bspline(std::uint32_t order, std::span<const Point> control_points) {
    if (order < 2 || order > control_points.size()) {
        for (const Point& p : control_points) {
            check_finite(p);
        }
        fail(ErrorCode::InvalidArgument,
             "bspline order must be between 2 and the number of control points");
    }
    append_points(op::BSpline{order, {}}, &op::BSpline::points, control_points, 2, "bspline");
}

void DisplayFile::hermite(Point p0, Point p1, Point tangent0, Point tangent1) {
    const double v[] = {p0.x, p0.y, p1.x, p1.y, tangent0.x, tangent0.y, tangent1.x, tangent1.y};
    append_pooled(op::Hermite{}, &op::Hermite::params, v);
}

void DisplayFile::text(Point top_left, std::string_view chars) {
    check_finite(top_left);
    if (chars.size() > limits_.max_text_length) {
        fail(ErrorCode::LimitExceeded,
             fmt::format("Text is longer than {} bytes", limits_.max_text_length));
    }
    Segment& row = rows_.back();
    if (row.text_size + chars.size() > 0xFFFFFFFFu) {
        fail(ErrorCode::LimitExceeded, "Segment holds too much text");
    }
    const std::size_t old_size = text_.size();
    const op::Text instruction{top_left, PoolRef{static_cast<std::uint32_t>(row.text_size),
                                                 static_cast<std::uint32_t>(chars.size())}};
    text_.append(chars);
    try {
        append(instruction);
    } catch (...) {
        text_.resize(old_size);
        throw;
    }
    row.text_size += chars.size();
}

void DisplayFile::mark(Point at) {
    check_finite(at);
    append(op::Mark{at});
}

void DisplayFile::flood_fill(Point seed) {
    check_finite(seed);
    append(op::FloodFill{seed});
}

void DisplayFile::boundary_fill(Point seed, Color border) {
    check_finite(seed);
    append(op::BoundaryFill{seed, border});
}

void DisplayFile::reserve(std::size_t instructions, std::size_t values) {
    store_.reserve(store_.size() + instructions);
    values_.reserve(values_.size() + values);
}

// ---- queries ----------------------------------------------------------------------------

std::optional<Segment> DisplayFile::segment(SegmentName name) const {
    const auto found = index_.find(name);
    if (found == index_.end()) {
        return std::nullopt;
    }
    return rows_[position_of(found->second)];
}

SegmentView DisplayFile::view(SegmentName name) const {
    const auto found = index_.find(name);
    if (found == index_.end()) {
        fail(ErrorCode::NoSuchSegment, "Segment does not exist");
    }
    return view(rows_[position_of(found->second)]);
}

SegmentView DisplayFile::view(const Segment& row) const {
    return SegmentView{&row, std::span<const Instruction>(store_).subspan(row.start, row.size),
                       std::span<const double>(values_).subspan(row.values_start, row.values_size),
                       std::string_view(text_).substr(row.text_start, row.text_size)};
}

bool operator==(const DisplayFile& a, const DisplayFile& b) {
    if (a.open_ != b.open_ || a.rows_.size() != b.rows_.size() || a.store_ != b.store_ ||
        a.values_ != b.values_ || a.text_ != b.text_) {
        return false;
    }
    for (std::size_t i = 0; i < a.rows_.size(); ++i) {
        const Segment& x = a.rows_[i];
        const Segment& y = b.rows_[i];
        if (x.name != y.name || x.start != y.start || x.size != y.size ||
            !(x.attributes == y.attributes) || x.values_size != y.values_size ||
            x.text_size != y.text_size) {
            return false;
        }
    }
    return true;
}

} // namespace df
