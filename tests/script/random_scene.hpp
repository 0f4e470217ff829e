// A generator of random display files and views for property tests: every primitive, every
// attribute and segment operation (creates, closes, deletes, renames, new frames, open segments
// left open), with awkward numbers (-0, subnormals, 1e300, long fractions) and texts (quotes,
// backslashes, control bytes, UTF-8 and invalid bytes). Failing calls are part of the mix and
// change nothing.
#pragma once

#include <df/display_file.hpp>
#include <df/view.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace df_test {

// splitmix64 (the workloads' generator).
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // In [0, n).
    std::uint64_t below(std::uint64_t n) { return next() % n; }
    int between(int low, int high) {
        return low + static_cast<int>(below(static_cast<std::uint64_t>(high - low + 1)));
    }
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    bool chance(double p) { return unit() < p; }

    // A coordinate: mostly screen-sized, sometimes awkward.
    double coordinate() {
        switch (below(10)) {
        case 0:
            return -0.0;
        case 1: {
            // Any finite double from random bits.
            double v = 0;
            do {
                const std::uint64_t bits = next();
                std::memcpy(&v, &bits, sizeof v);
            } while (!std::isfinite(v));
            return v;
        }
        case 2:
            return unit() * 1e-300;
        case 3:
            return static_cast<double>(between(-1000, 1000)) / 7.0;
        default:
            return static_cast<double>(between(-100, 900));
        }
    }
    double size() { return chance(0.1) ? 0.0 : unit() * 300.0; }
    double angle() {
        return chance(0.5) ? static_cast<double>(between(-720, 720)) : unit() * 360.0;
    }
    df::Point point() { return {coordinate(), coordinate()}; }
    std::vector<df::Point> points(std::size_t low, std::size_t high) {
        std::vector<df::Point> out(low + below(high - low + 1));
        for (df::Point& p : out) {
            p = point();
        }
        return out;
    }
    df::Color color() {
        if (chance(0.5)) {
            return df::bgi_palette[below(16)].color;
        }
        return df::Color{static_cast<std::uint32_t>(next())};
    }
    std::string text() {
        static const char* const pieces[] = {"a",
                                             "Hello",
                                             " ",
                                             "\"",
                                             "\\",
                                             "\n",
                                             "\t",
                                             "\r",
                                             "\x01",
                                             "\x7f",
                                             "#",
                                             "\xc3\xa9",
                                             "\xe2\x82\xac",
                                             "\xff",
                                             "\xc3",
                                             "\xf0\x9f\x98\x80",
                                             "\xed\xa0\x80"};
        std::string out;
        const std::uint64_t n = below(8);
        for (std::uint64_t i = 0; i < n; ++i) {
            out += pieces[below(std::size(pieces))];
        }
        return out;
    }
    df::SegmentName name() {
        if (chance(0.05)) {
            return static_cast<df::SegmentName>(between(-2, 0)); // invalid
        }
        if (chance(0.05)) {
            return df::max_segment_name;
        }
        return between(1, 12);
    }

private:
    std::uint64_t state_;
};

inline df::Transform2D random_transform(Random& r) {
    using T = df::Transform2D;
    switch (r.below(6)) {
    case 0:
        return T::translate(r.coordinate(), r.coordinate());
    case 1:
        return T::rotate_about(r.angle(), r.point());
    case 2:
        return T::scale_about(r.unit() * 3, r.unit() * 3, r.point());
    case 3:
        return T::shear(r.unit(), r.unit(), r.point());
    case 4:
        return T::matrix(r.coordinate(), r.coordinate(), r.coordinate(), r.coordinate(),
                         r.coordinate(), r.coordinate());
    default:
        return T::reflect_diagonal().then(T::translate(1.5, -2.25));
    }
}

// One random call on the display file; df::Error from it is swallowed (the call changed nothing).
inline void random_operation(Random& r, df::DisplayFile& f) {
    try {
        switch (r.below(44)) {
        case 0:
        case 1:
        case 2:
            f.create_segment(r.name());
            break;
        case 3:
        case 4:
        case 5:
            f.close_segment();
            break;
        case 6:
            f.delete_segment(r.name());
            break;
        case 7:
            f.rename_segment(r.name(), r.name());
            break;
        case 8:
            f.new_frame();
            break;
        case 9:
            f.set_visibility(r.name(),
                             r.chance(0.5) ? df::Visibility::Visible : df::Visibility::Invisible);
            break;
        case 10:
            f.set_highlighting(r.name(),
                               r.chance(0.5) ? df::Highlighting::On : df::Highlighting::Off);
            break;
        case 11:
            f.set_priority(r.name(), r.chance(0.2) ? 1.0 : r.unit() * 1.1);
            break;
        case 12:
            f.set_detectability(r.name(), r.chance(0.5) ? df::Detectability::Detectable
                                                        : df::Detectability::Undetectable);
            break;
        case 13:
            f.set_transform(r.name(), random_transform(r));
            break;
        case 14:
            f.set_color(r.color());
            break;
        case 15:
            f.set_line_style(static_cast<df::LineStyle>(r.below(5)),
                             static_cast<std::uint16_t>(r.next()));
            break;
        case 16:
            f.set_line_width(static_cast<std::uint32_t>(r.between(0, 9)));
            break;
        case 17:
            f.set_fill(static_cast<df::FillStyle>(r.below(14)), r.color(), r.next());
            break;
        case 18:
            f.set_line_algorithm(static_cast<df::LineAlgorithm>(r.below(2)));
            break;
        case 19:
            f.set_text_size(static_cast<std::uint32_t>(r.between(0, 4)));
            break;
        case 20:
            f.set_text_direction(static_cast<df::TextDirection>(r.below(2)));
            break;
        case 21:
            f.set_marker(static_cast<df::MarkerType>(r.below(5)));
            break;
        case 22:
            f.set_pick_id(static_cast<std::int32_t>(r.next()));
            break;
        case 23:
            f.move(r.point());
            break;
        case 24:
            f.line(r.point());
            break;
        case 25:
            f.point(r.point());
            break;
        case 26:
            f.polyline(r.points(1, 6));
            break;
        case 27:
            f.polygon(r.points(2, 7));
            break;
        case 28:
            f.rect(r.point(), r.point());
            break;
        case 29:
            f.bar(r.point(), r.point());
            break;
        case 30:
            f.circle(r.point(), r.size());
            break;
        case 31:
            f.fill_circle(r.point(), r.size());
            break;
        case 32:
            f.ellipse(r.point(), r.size(), r.size());
            break;
        case 33:
            f.fill_ellipse(r.point(), r.size(), r.size());
            break;
        case 34:
            f.arc(r.point(), r.size(), r.angle(), r.angle());
            break;
        case 35:
            f.elliptical_arc(r.point(), r.size(), r.size(), r.angle(), r.angle());
            break;
        case 36:
            f.pie_slice(r.point(), r.size(), r.angle(), r.angle());
            break;
        case 37:
            f.sector(r.point(), r.size(), r.size(), r.angle(), r.angle());
            break;
        case 38:
            f.bezier(r.points(1, 6));
            break;
        case 39: {
            const auto points = r.points(2, 7);
            f.bspline(static_cast<std::uint32_t>(r.between(1, 5)), points);
            break;
        }
        case 40:
            f.hermite(r.point(), r.point(), r.point(), r.point());
            break;
        case 41:
            f.text(r.point(), r.text());
            break;
        case 42:
            f.mark(r.point());
            break;
        default:
            if (r.chance(0.5)) {
                f.flood_fill(r.point());
            } else {
                f.boundary_fill(r.point(), r.color());
            }
            break;
        }
    } catch (const df::Error&) {
    }
}

inline df::DisplayFile random_display_file(Random& r, int operations) {
    df::DisplayFile f;
    for (int i = 0; i < operations; ++i) {
        random_operation(r, f);
    }
    return f;
}

// A view the script can express: size 1…16384, windows and viewports of non-zero extent.
inline df::View random_view(Random& r) {
    df::View v;
    v.width = r.between(1, 1200);
    v.height = r.between(1, 900);
    v.background = r.color();
    const auto box = [&] {
        df::Box b{r.coordinate(), r.coordinate(), r.coordinate(), r.coordinate()};
        // Non-zero extent, also where x + 1 == x.
        if (b.xmin == b.xmax) {
            b.xmax = b.xmin == 0.0 ? 1.0 : -b.xmin;
        }
        if (b.ymin == b.ymax) {
            b.ymax = b.ymin == 0.0 ? -1.0 : -b.ymin;
        }
        return b;
    };
    if (r.chance(0.5)) {
        v.window = box();
    }
    if (r.chance(0.5)) {
        v.viewport = box();
    }
    v.clipping = r.chance(0.5) ? df::Clipping::On : df::Clipping::Off;
    return v;
}

} // namespace df_test
