// Transformation ops, their composition and interpolation, keyframe and visibility tracks, and
// the Timeline.
#include <df/error.hpp>
#include <df/keyframes.hpp>
#include <df/names.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace df {

namespace {

[[noreturn]] void invalid(const std::string& message) {
    throw Error(ErrorCode::InvalidArgument, message);
}

TransformOp make(TransformKind kind, std::array<double, 6> values = {}) {
    TransformOp op;
    op.kind = kind;
    op.values = values;
    return op;
}

bool has_point(double x, double y) {
    return x != 0.0 || y != 0.0;
}

std::string kinds_text(std::span<const TransformOp> ops) {
    if (ops.empty()) {
        return "nothing";
    }
    std::string out;
    for (const TransformOp& op : ops) {
        if (!out.empty()) {
            out += ", ";
        }
        out += transform_kind_name(op.kind);
    }
    return out;
}

double lerp(double a, double b, double u) {
    // Exact at both ends, so that a keyframe's own time gives its own ops.
    if (u <= 0.0) {
        return a;
    }
    if (u >= 1.0) {
        return b;
    }
    return a + (b - a) * u;
}

} // namespace

TransformOp TransformOp::translate(double tx, double ty) {
    return make(TransformKind::Translate, {tx, ty});
}
TransformOp TransformOp::scale(double sx, double sy, Point about) {
    return make(TransformKind::Scale, {sx, sy, about.x, about.y});
}
TransformOp TransformOp::rotate(double degrees, Point about) {
    return make(TransformKind::Rotate, {degrees, about.x, about.y});
}
TransformOp TransformOp::reflect_x() {
    return make(TransformKind::ReflectX);
}
TransformOp TransformOp::reflect_y() {
    return make(TransformKind::ReflectY);
}
TransformOp TransformOp::reflect_origin() {
    return make(TransformKind::ReflectOrigin);
}
TransformOp TransformOp::reflect_diagonal() {
    return make(TransformKind::ReflectDiagonal);
}
TransformOp TransformOp::reflect_line(double a, double b, double c) {
    return make(TransformKind::ReflectLine, {a, b, c});
}
TransformOp TransformOp::shear(double shx, double shy, Point ref) {
    return make(TransformKind::Shear, {shx, shy, ref.x, ref.y});
}
TransformOp TransformOp::matrix(double a, double b, double c, double d, double e, double f) {
    return make(TransformKind::Matrix, {a, b, c, d, e, f});
}

std::size_t TransformOp::value_count() const {
    switch (kind) {
    case TransformKind::Identity:
    case TransformKind::ReflectX:
    case TransformKind::ReflectY:
    case TransformKind::ReflectOrigin:
    case TransformKind::ReflectDiagonal:
        return 0;
    case TransformKind::Translate:
        return 2;
    case TransformKind::Rotate:
    case TransformKind::ReflectLine:
        return 3;
    case TransformKind::Scale:
    case TransformKind::Shear:
        return 4;
    case TransformKind::Matrix:
        return 6;
    }
    return 0;
}

Transform2D TransformOp::transform() const {
    const auto& v = values;
    switch (kind) {
    case TransformKind::Identity:
        return Transform2D::identity();
    case TransformKind::Translate:
        return Transform2D::translate(v[0], v[1]);
    case TransformKind::Scale:
        // Without a fixed point the plain builder, so that the matrix is exactly the factors.
        return has_point(v[2], v[3]) ? Transform2D::scale_about(v[0], v[1], {v[2], v[3]})
                                     : Transform2D::scale(v[0], v[1]);
    case TransformKind::Rotate:
        return has_point(v[1], v[2]) ? Transform2D::rotate_about(v[0], {v[1], v[2]})
                                     : Transform2D::rotate(v[0]);
    case TransformKind::ReflectX:
        return Transform2D::reflect_x_axis();
    case TransformKind::ReflectY:
        return Transform2D::reflect_y_axis();
    case TransformKind::ReflectOrigin:
        return Transform2D::reflect_origin();
    case TransformKind::ReflectDiagonal:
        return Transform2D::reflect_diagonal();
    case TransformKind::ReflectLine:
        if (const auto t = Transform2D::reflect_line(v[0], v[1], v[2])) {
            return *t;
        }
        invalid("reflect line needs A and B not both zero");
    case TransformKind::Shear:
        return Transform2D::shear(v[0], v[1], {v[2], v[3]});
    case TransformKind::Matrix:
        return Transform2D::matrix(v[0], v[1], v[2], v[3], v[4], v[5]);
    }
    return Transform2D::identity();
}

std::string_view transform_kind_name(TransformKind kind) {
    switch (kind) {
    case TransformKind::Identity:
        return "identity";
    case TransformKind::Translate:
        return "translate";
    case TransformKind::Scale:
        return "scale";
    case TransformKind::Rotate:
        return "rotate";
    case TransformKind::ReflectX:
        return "reflect x";
    case TransformKind::ReflectY:
        return "reflect y";
    case TransformKind::ReflectOrigin:
        return "reflect origin";
    case TransformKind::ReflectDiagonal:
        return "reflect diagonal";
    case TransformKind::ReflectLine:
        return "reflect line";
    case TransformKind::Shear:
        return "shear";
    case TransformKind::Matrix:
        return "matrix";
    }
    return "?";
}

Transform2D compose(std::span<const TransformOp> ops) {
    if (ops.empty()) {
        return Transform2D::identity();
    }
    // Starting from the first op rather than from the identity keeps a single op exact.
    Transform2D result = ops.front().transform();
    for (const TransformOp& op : ops.subspan(1)) {
        result = result.then(op.transform());
    }
    return result;
}

std::string format_ops(std::span<const TransformOp> ops) {
    std::string out;
    for (const TransformOp& op : ops) {
        if (!out.empty()) {
            out += ' ';
        }
        out += transform_kind_name(op.kind);
        const auto& v = op.values;
        // The optional points are written only when given, as the script would.
        std::size_t count = op.value_count();
        if ((op.kind == TransformKind::Scale || op.kind == TransformKind::Shear) &&
            !has_point(v[2], v[3])) {
            count = 2;
        }
        if (op.kind == TransformKind::Rotate && !has_point(v[1], v[2])) {
            count = 1;
        }
        for (std::size_t i = 0; i < count; ++i) {
            if (i == 2 && op.kind == TransformKind::Scale) {
                out += " about";
            } else if (i == 1 && op.kind == TransformKind::Rotate) {
                out += " about";
            } else if (i == 2 && op.kind == TransformKind::Shear) {
                out += " ref";
            }
            out += ' ';
            out += format_number(v[i]);
        }
    }
    return out;
}

std::string_view ease_name(Ease ease) {
    return ease == Ease::InOut ? "inout" : "linear";
}

std::optional<Ease> parse_ease(std::string_view word) {
    if (word == "linear") {
        return Ease::Linear;
    }
    if (word == "inout") {
        return Ease::InOut;
    }
    return std::nullopt;
}

double ease_fraction(Ease ease, double u) {
    if (!(u > 0.0)) {
        return 0.0;
    }
    if (u >= 1.0) {
        return 1.0;
    }
    if (ease == Ease::InOut) {
        return u * u * (3.0 - 2.0 * u);
    }
    return u;
}

bool ops_compatible(std::span<const TransformOp> a, std::span<const TransformOp> b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const TransformOp& x, const TransformOp& y) { return x.kind == y.kind; });
}

std::vector<TransformOp> interpolate_ops(std::span<const TransformOp> a,
                                         std::span<const TransformOp> b, double u) {
    std::vector<TransformOp> out(a.begin(), a.end());
    if (!ops_compatible(a, b)) {
        return u >= 1.0 ? std::vector<TransformOp>(b.begin(), b.end()) : out;
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i].kind == TransformKind::ReflectLine) {
            // An interpolated line may degenerate (a = b = 0): the line steps instead.
            if (u >= 1.0) {
                out[i] = b[i];
            }
            continue;
        }
        for (std::size_t k = 0; k < out[i].values.size(); ++k) {
            out[i].values[k] = lerp(a[i].values[k], b[i].values[k], u);
        }
    }
    return out;
}

// ---- KeyframeTrack --------------------------------------------------------------------------

void KeyframeTrack::add(double time, std::vector<TransformOp> ops, Ease ease) {
    if (!std::isfinite(time)) {
        invalid("keyframe time is not a finite number");
    }
    for (const TransformOp& op : ops) {
        for (double v : op.values) {
            if (!std::isfinite(v)) {
                throw Error(ErrorCode::InvalidCoordinate, "Coordinate is not a finite number");
            }
        }
        (void)op.transform(); // throws for a degenerate reflect line
    }
    const auto at = std::upper_bound(keys_.begin(), keys_.end(), time,
                                     [](double t, const Keyframe& k) { return t < k.time; });
    const auto check = [&](const Keyframe& other) {
        if (other.time != time && !ops_compatible(other.ops, ops)) {
            invalid(fmt::format("keyframe at {} has ops ({}) that do not match the keyframe at {} "
                                "({}): interpolation needs ops of the same kind in the same order",
                                format_number(time), kinds_text(ops), format_number(other.time),
                                kinds_text(other.ops)));
        }
    };
    if (at != keys_.begin()) {
        check(*(at - 1));
    }
    if (at != keys_.end()) {
        check(*at);
    }
    keys_.insert(at, Keyframe{time, std::move(ops), ease});
}

std::vector<TransformOp> KeyframeTrack::ops_at(double t) const {
    if (keys_.empty()) {
        return {};
    }
    const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                       [](double x, const Keyframe& k) { return x < k.time; });
    if (next == keys_.begin()) {
        return keys_.front().ops;
    }
    if (next == keys_.end()) {
        return keys_.back().ops;
    }
    const Keyframe& from = *(next - 1);
    const Keyframe& to = *next;
    const double u = ease_fraction(to.ease, (t - from.time) / (to.time - from.time));
    return interpolate_ops(from.ops, to.ops, u);
}

Transform2D KeyframeTrack::at(double t) const {
    return compose(ops_at(t));
}

// ---- VisibilityTrack ------------------------------------------------------------------------

void VisibilityTrack::add(double time, Visibility visibility) {
    if (!std::isfinite(time)) {
        invalid("keyframe time is not a finite number");
    }
    const auto at =
        std::upper_bound(switches_.begin(), switches_.end(), time,
                         [](double t, const VisibilitySwitch& s) { return t < s.time; });
    switches_.insert(at, VisibilitySwitch{time, visibility});
}

std::optional<Visibility> VisibilityTrack::at(double t) const {
    const auto next =
        std::upper_bound(switches_.begin(), switches_.end(), t,
                         [](double x, const VisibilitySwitch& s) { return x < s.time; });
    if (next == switches_.begin()) {
        return std::nullopt;
    }
    return (next - 1)->visibility;
}

// ---- Timeline -------------------------------------------------------------------------------

void Timeline::add_key(SegmentName segment, double time, std::vector<TransformOp> ops, Ease ease) {
    if (!is_valid_name(segment)) {
        throw Error(ErrorCode::InvalidName, "Segment name is not a valid name");
    }
    // KeyframeTrack::add changes nothing when it fails; only a track made for it is undone.
    const auto [track, made] = transforms_.try_emplace(segment);
    try {
        track->second.add(time, std::move(ops), ease);
    } catch (...) {
        if (made) {
            transforms_.erase(track);
        }
        throw;
    }
}

void Timeline::add_visibility(SegmentName segment, double time, Visibility visibility) {
    if (!is_valid_name(segment)) {
        throw Error(ErrorCode::InvalidName, "Segment name is not a valid name");
    }
    if (!std::isfinite(time)) {
        invalid("keyframe time is not a finite number");
    }
    visibilities_[segment].add(time, visibility);
}

double Timeline::end_time() const {
    double end = 0.0;
    for (const auto& [name, track] : transforms_) {
        end = std::max(end, track.end_time());
    }
    for (const auto& [name, track] : visibilities_) {
        end = std::max(end, track.end_time());
    }
    return end;
}

void Timeline::apply(double t, DisplayFile& file) const {
    for (const auto& [name, track] : transforms_) {
        if (!file.contains(name)) {
            continue;
        }
        try {
            file.set_transform(name, track.at(t));
        } catch (const Error&) {
            // An interpolated matrix that overflows keeps the segment's transformation.
        }
    }
    for (const auto& [name, track] : visibilities_) {
        if (!file.contains(name)) {
            continue;
        }
        if (const auto visibility = track.at(t)) {
            file.set_visibility(name, *visibility);
        }
    }
}

} // namespace df
