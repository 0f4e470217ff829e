// The strong guarantee of every public DisplayFile call, tested by a random walk that
// interleaves valid and invalid calls: after each failed call the display file (its ==, its
// printed segment table, its current attributes, its revision and open segment) is exactly
// what it was before.
#include <df/display_file.hpp>
#include <df/print.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15u);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
        return z ^ (z >> 31);
    }
    std::uint64_t below(std::uint64_t n) { return next() % n; }
    bool one_in(std::uint64_t n) { return below(n) == 0; }
};

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Arguments drawn so that most calls are valid and a good share are not.
struct Arguments {
    SplitMix64& random;

    double coordinate() {
        static constexpr std::array<double, 8> odd{
            nan, inf, -inf, 1e300, -1e300, 5e-324, -0.0, std::numeric_limits<double>::max()};
        if (random.one_in(8)) {
            return odd[random.below(odd.size())];
        }
        return static_cast<double>(random.below(2001)) / 4.0 - 250.0;
    }
    df::Point point() { return {coordinate(), coordinate()}; }
    double radius() {
        if (random.one_in(8)) {
            return -1.0;
        }
        return std::abs(coordinate());
    }
    df::SegmentName name() {
        static constexpr std::array<df::SegmentName, 5> odd{
            0, -1, df::max_segment_name + 1, std::numeric_limits<df::SegmentName>::min(),
            df::max_segment_name};
        if (random.one_in(10)) {
            return odd[random.below(odd.size())];
        }
        return static_cast<df::SegmentName>(1 + random.below(8));
    }
    std::vector<df::Point> points() {
        std::vector<df::Point> out(random.below(48)); // the limit below is 40
        for (df::Point& p : out) {
            p = {static_cast<double>(random.below(500)), static_cast<double>(random.below(500))};
        }
        if (!out.empty() && random.one_in(6)) {
            out[random.below(out.size())] = point(); // now and then an odd coordinate
        }
        return out;
    }
    std::uint32_t small(std::uint32_t top) { return static_cast<std::uint32_t>(random.below(top)); }
    df::Color color() { return {static_cast<std::uint32_t>(random.next())}; }
    std::string text() {
        std::string out(random.below(40), 'a'); // the limit below is 30
        for (char& c : out) {
            c = static_cast<char>(random.below(256)); // any bytes: NUL, invalid UTF-8
        }
        return out;
    }
    df::Transform2D transform() {
        double m[6];
        for (double& v : m) {
            v = random.one_in(20) ? nan : static_cast<double>(random.below(9)) - 4.0;
        }
        return df::Transform2D::matrix(m[0], m[1], m[2], m[3], m[4], m[5]);
    }
    template <class Enum>
    Enum choice(int count) {
        return static_cast<Enum>(random.below(static_cast<std::uint64_t>(count)));
    }
};

struct Call {
    std::string name;
    std::function<void(df::DisplayFile&, Arguments&)> run;
};

std::vector<Call> every_call() {
    using df::DisplayFile;
    using A = Arguments;
    return {
        {"create_segment",
         [](DisplayFile& f, A& a) {
             f.create_segment(a.name());
         }},
        {"close_segment",
         [](DisplayFile& f, A&) {
             f.close_segment();
         }},
        {"delete_segment",
         [](DisplayFile& f, A& a) {
             f.delete_segment(a.name());
         }},
        {"rename_segment",
         [](DisplayFile& f, A& a) {
             f.rename_segment(a.name(), a.name());
         }},
        {"new_frame",
         [](DisplayFile& f, A&) {
             f.new_frame();
         }},
        {"set_visibility",
         [](DisplayFile& f, A& a) {
             f.set_visibility(a.name(), a.choice<df::Visibility>(2));
         }},
        {"set_highlighting",
         [](DisplayFile& f, A& a) {
             f.set_highlighting(a.name(), a.choice<df::Highlighting>(2));
         }},
        {"set_priority",
         [](DisplayFile& f, A& a) {
             const double p = a.random.one_in(4) ? a.coordinate() : a.small(1001) / 1000.0;
             f.set_priority(a.name(), p);
         }},
        {"set_detectability",
         [](DisplayFile& f, A& a) {
             f.set_detectability(a.name(), a.choice<df::Detectability>(2));
         }},
        {"set_transform",
         [](DisplayFile& f, A& a) {
             f.set_transform(a.name(), a.transform());
         }},
        {"set_color",
         [](DisplayFile& f, A& a) {
             f.set_color(a.color());
         }},
        {"set_line_style",
         [](DisplayFile& f, A& a) {
             f.set_line_style(a.choice<df::LineStyle>(5),
                              static_cast<std::uint16_t>(a.small(65536)));
         }},
        {"set_line_width",
         [](DisplayFile& f, A& a) {
             f.set_line_width(a.small(70));
         }},
        {"set_fill",
         [](DisplayFile& f, A& a) {
             f.set_fill(a.choice<df::FillStyle>(14), a.color(), a.random.next());
         }},
        {"set_line_algorithm",
         [](DisplayFile& f, A& a) {
             f.set_line_algorithm(a.choice<df::LineAlgorithm>(2));
         }},
        {"set_text_size",
         [](DisplayFile& f, A& a) {
             f.set_text_size(a.small(20));
         }},
        {"set_text_direction",
         [](DisplayFile& f, A& a) {
             f.set_text_direction(a.choice<df::TextDirection>(2));
         }},
        {"set_marker",
         [](DisplayFile& f, A& a) {
             f.set_marker(a.choice<df::MarkerType>(5));
         }},
        {"set_pick_id",
         [](DisplayFile& f, A& a) {
             f.set_pick_id(static_cast<std::int32_t>(a.small(4)));
         }},
        {"move",
         [](DisplayFile& f, A& a) {
             f.move(a.point());
         }},
        {"line",
         [](DisplayFile& f, A& a) {
             f.line(a.point());
         }},
        {"point",
         [](DisplayFile& f, A& a) {
             f.point(a.point());
         }},
        {"polyline",
         [](DisplayFile& f, A& a) {
             f.polyline(a.points());
         }},
        {"polygon",
         [](DisplayFile& f, A& a) {
             f.polygon(a.points());
         }},
        {"rect",
         [](DisplayFile& f, A& a) {
             f.rect(a.point(), a.point());
         }},
        {"bar",
         [](DisplayFile& f, A& a) {
             f.bar(a.point(), a.point());
         }},
        {"circle",
         [](DisplayFile& f, A& a) {
             f.circle(a.point(), a.radius());
         }},
        {"fill_circle",
         [](DisplayFile& f, A& a) {
             f.fill_circle(a.point(), a.radius());
         }},
        {"ellipse",
         [](DisplayFile& f, A& a) {
             f.ellipse(a.point(), a.radius(), a.radius());
         }},
        {"fill_ellipse",
         [](DisplayFile& f, A& a) {
             f.fill_ellipse(a.point(), a.radius(), a.radius());
         }},
        {"arc",
         [](DisplayFile& f, A& a) {
             f.arc(a.point(), a.radius(), a.coordinate(), a.coordinate());
         }},
        {"elliptical_arc",
         [](DisplayFile& f, A& a) {
             f.elliptical_arc(a.point(), a.radius(), a.radius(), a.coordinate(), a.coordinate());
         }},
        {"pie_slice",
         [](DisplayFile& f, A& a) {
             f.pie_slice(a.point(), a.radius(), a.coordinate(), a.coordinate());
         }},
        {"sector",
         [](DisplayFile& f, A& a) {
             f.sector(a.point(), a.radius(), a.radius(), a.coordinate(), a.coordinate());
         }},
        {"bezier",
         [](DisplayFile& f, A& a) {
             f.bezier(a.points());
         }},
        {"bspline",
         [](DisplayFile& f, A& a) {
             f.bspline(a.small(8), a.points());
         }},
        {"hermite",
         [](DisplayFile& f, A& a) {
             f.hermite(a.point(), a.point(), a.point(), a.point());
         }},
        {"text",
         [](DisplayFile& f, A& a) {
             f.text(a.point(), a.text());
         }},
        {"mark",
         [](DisplayFile& f, A& a) {
             f.mark(a.point());
         }},
        {"flood_fill",
         [](DisplayFile& f, A& a) {
             f.flood_fill(a.point());
         }},
        {"boundary_fill",
         [](DisplayFile& f, A& a) {
             f.boundary_fill(a.point(), a.color());
         }},
        {"reserve",
         [](DisplayFile& f, A& a) {
             f.reserve(a.small(64), a.small(256));
         }},
    };
}

// Everything a caller can observe about a display file.
struct Observed {
    df::DisplayFile file;
    std::string table;
    df::AttributeState attributes;
    std::uint64_t revision;
    std::optional<df::SegmentName> open;

    explicit Observed(const df::DisplayFile& f)
        : file(f), table(df::format_segment_table(f)), attributes(f.current_attributes()),
          revision(f.revision()), open(f.open_segment()) {}
};

bool same(const Observed& before, const df::DisplayFile& after) {
    return after == before.file && df::format_segment_table(after) == before.table &&
           after.current_attributes() == before.attributes && after.revision() == before.revision &&
           after.open_segment() == before.open;
}

} // namespace

TEST_CASE("Every DisplayFile call that fails leaves the display file exactly as it was",
          "[reliability][strong-guarantee]") {
    // Small limits, so that the walk runs into each of them again and again.
    df::Limits limits;
    limits.max_instructions = 300;
    limits.max_points_per_primitive = 40;
    limits.max_text_length = 30;
    limits.max_line_width = 64;
    limits.max_text_size = 16;

    const std::vector<Call> calls = every_call();
    std::map<std::string, int> succeeded;
    std::map<std::string, std::map<std::string, int>> failed; // call → error code → count
    for (const std::uint64_t seed : {20240601u, 1u, 2u, 3u}) {
        SplitMix64 random{seed};
        Arguments arguments{random};
        df::DisplayFile file(limits);
        for (int step = 0; step < 6000; ++step) {
            const Call& call = calls[random.below(calls.size())];
            const Observed before(file);
            try {
                call.run(file, arguments);
                ++succeeded[call.name];
            } catch (const df::Error& error) {
                ++failed[call.name][std::string(df::error_code_name(error.code()))];
                if (!same(before, file)) {
                    CAPTURE(seed, step, call.name, error.what());
                    FAIL("the failed call changed the display file");
                }
            }
        }
    }
    // The walk is only worth something if it reached every call both ways (those that can
    // fail) and every error code of the contract.
    std::map<std::string, int> codes;
    for (const Call& call : calls) {
        CAPTURE(call.name);
        CHECK(succeeded[call.name] > 0);
        for (const auto& [code, count] : failed[call.name]) {
            codes[code] += count;
        }
    }
    for (const char* never_fails : {"new_frame", "reserve"}) {
        CHECK(failed[never_fails].empty());
    }
    for (const char* code :
         {"SegmentStillOpen", "InvalidName", "NameExists", "NoSegmentOpen", "DeleteOpenSegment",
          "NoSuchSegment", "InvalidNames", "SegmentsStillOpen", "InvalidPriority",
          "InvalidCoordinate", "InvalidArgument", "LimitExceeded"}) {
        CAPTURE(code);
        CHECK(codes[code] > 0);
    }
    for (const char* can_fail : {"create_segment", "close_segment", "polygon", "text", "bspline",
                                 "set_line_width", "set_transform", "circle"}) {
        CAPTURE(can_fail);
        CHECK(!failed[can_fail].empty());
    }
}
