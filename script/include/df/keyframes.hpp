// Keyframe animation of segments: transformation ops (the script's `translate`, `rotate` …) as
// values that can be interpolated, keyframe tracks with linear or ease-in-out timing, steps of
// visibility, and the Timeline that sets a display file's segments to their state at a time.
#pragma once

#include <df/attributes.hpp>
#include <df/display_file.hpp>
#include <df/geometry.hpp>
#include <df/transform.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace df {

// The script's transformation words. Scale and Rotate carry their fixed point ("about"), Shear
// its reference point ("ref"); (0, 0) when the script gives none.
enum class TransformKind : std::uint8_t {
    Identity,
    Translate,       // tx ty
    Scale,           // sx sy x y
    Rotate,          // degrees x y
    ReflectX,        // about the x axis
    ReflectY,        // about the y axis
    ReflectOrigin,   //
    ReflectDiagonal, // about the line y = x
    ReflectLine,     // a b c: the line a x + b y + c = 0
    Shear,           // shx shy xref yref
    Matrix,          // a b c d e f: x' = a x + b y + c, y' = d x + e y + f
};

// One transformation op with its numbers in script order (unused ones are 0).
struct TransformOp {
    TransformKind kind = TransformKind::Identity;
    std::array<double, 6> values{};

    static TransformOp identity() { return {}; }
    static TransformOp translate(double tx, double ty);
    static TransformOp scale(double sx, double sy, Point about = {});
    static TransformOp rotate(double degrees, Point about = {});
    static TransformOp reflect_x();
    static TransformOp reflect_y();
    static TransformOp reflect_origin();
    static TransformOp reflect_diagonal();
    static TransformOp reflect_line(double a, double b, double c);
    static TransformOp shear(double shx, double shy, Point ref = {});
    static TransformOp matrix(double a, double b, double c, double d, double e, double f);

    // How many of values the kind uses.
    std::size_t value_count() const;
    // The op as a matrix, through the Transform2D builders. A reflect line with a = b = 0 has
    // none: it throws df::Error (InvalidArgument).
    Transform2D transform() const;

    friend bool operator==(const TransformOp&, const TransformOp&) = default;
};

// The script word of a kind ("translate", "reflect x" …).
std::string_view transform_kind_name(TransformKind kind);

// The ops applied left to right (the first op first): ops[0].then(ops[1])…; identity if empty.
// Throws df::Error for a degenerate reflect line.
Transform2D compose(std::span<const TransformOp> ops);

// The ops as the script writes them: "translate 10 0 rotate 45 about 5 5"; numbers printed with
// format_number, so reading the text back gives the same ops exactly.
std::string format_ops(std::span<const TransformOp> ops);

// Timing of the motion between two keyframes.
enum class Ease : std::uint8_t {
    Linear, // constant speed
    InOut,  // slow in and slow out: smoothstep, 3u² − 2u³ (zero speed at both keyframes)
};

std::string_view ease_name(Ease ease);
std::optional<Ease> parse_ease(std::string_view word);

// The eased fraction of an interval: u in [0, 1] (clamped) to [0, 1].
double ease_fraction(Ease ease, double u);

// Ops of the same kinds in the same order, so that they can be interpolated.
bool ops_compatible(std::span<const TransformOp> a, std::span<const TransformOp> b);

// The ops between a and b (compatible) at the eased fraction u: every number of every op is
// interpolated linearly (translations, angles in degrees — so 0 to 720 is two turns —, scale
// factors, fixed points, shear factors, matrix entries), except a reflect line, which keeps a's
// line until u reaches 1.
std::vector<TransformOp> interpolate_ops(std::span<const TransformOp> a,
                                         std::span<const TransformOp> b, double u);

struct Keyframe {
    double time = 0.0; // seconds
    std::vector<TransformOp> ops;
    Ease ease = Ease::Linear; // the timing of the motion from the previous keyframe to this one
    friend bool operator==(const Keyframe&, const Keyframe&) = default;
};

// A segment's image transformation over time, given by keyframes. Between two keyframes the
// ops are interpolated with the later keyframe's ease; before the first and after the last the
// nearest keyframe holds. Two keyframes at the same time make a jump: the later one holds from
// that time on.
class KeyframeTrack {
public:
    // Adds a keyframe (after any already at the same time). Throws df::Error (InvalidArgument),
    // changing nothing, when time is not finite, an op is degenerate, or the ops do not match
    // the kinds of a neighbouring keyframe at a different time.
    void add(double time, std::vector<TransformOp> ops, Ease ease = Ease::Linear);

    std::span<const Keyframe> keys() const { return keys_; }
    bool empty() const { return keys_.empty(); }
    double start_time() const { return keys_.empty() ? 0.0 : keys_.front().time; }
    double end_time() const { return keys_.empty() ? 0.0 : keys_.back().time; }

    // The interpolated ops at time t (empty if the track is).
    std::vector<TransformOp> ops_at(double t) const;
    // Their composition.
    Transform2D at(double t) const;

    friend bool operator==(const KeyframeTrack&, const KeyframeTrack&) = default;

private:
    std::vector<Keyframe> keys_; // by time; equal times in the order added
};

struct VisibilitySwitch {
    double time = 0.0;
    Visibility visibility = Visibility::Visible;
    friend bool operator==(const VisibilitySwitch&, const VisibilitySwitch&) = default;
};

// Visibility switching at given times (a step function). Before the first switch the track has
// no say: the segment keeps the visibility it has.
class VisibilityTrack {
public:
    // Throws df::Error (InvalidArgument) when time is not finite.
    void add(double time, Visibility visibility);
    std::span<const VisibilitySwitch> switches() const { return switches_; }
    bool empty() const { return switches_.empty(); }
    double end_time() const { return switches_.empty() ? 0.0 : switches_.back().time; }
    // The visibility of the last switch at or before t, if any.
    std::optional<Visibility> at(double t) const;

    friend bool operator==(const VisibilityTrack&, const VisibilityTrack&) = default;

private:
    std::vector<VisibilitySwitch> switches_; // by time; equal times in the order added
};

// The keyframe tracks of a scene, by segment name.
class Timeline {
public:
    // Throw df::Error: InvalidName for a name that is not a user name (segment 0's attributes
    // cannot be set), InvalidArgument as KeyframeTrack::add and VisibilityTrack::add.
    void add_key(SegmentName segment, double time, std::vector<TransformOp> ops,
                 Ease ease = Ease::Linear);
    void add_visibility(SegmentName segment, double time, Visibility visibility);

    const std::map<SegmentName, KeyframeTrack>& transform_tracks() const { return transforms_; }
    const std::map<SegmentName, VisibilityTrack>& visibility_tracks() const {
        return visibilities_;
    }
    bool empty() const { return transforms_.empty() && visibilities_.empty(); }
    // The latest keyframe or switch time (0 when empty).
    double end_time() const;

    // Sets every tracked segment that exists in file to its transformation and visibility at
    // time t. Segments the file does not hold are skipped; never throws df::Error.
    void apply(double t, DisplayFile& file) const;

    friend bool operator==(const Timeline&, const Timeline&) = default;

private:
    std::map<SegmentName, KeyframeTrack> transforms_;
    std::map<SegmentName, VisibilityTrack> visibilities_;
};

} // namespace df
