// The interpreter's fuzz target: bytes → a display file made by API calls → df::render into a
// guarded PixelView.
//
// Layout of the input: a header (target size, view size, background, window, viewport,
// clipping), then one API call per opcode byte until the bytes run out, each call reading its
// operands with ByteReader::number() and friends. Invalid calls are as welcome as valid ones.
#include "byte_reader.hpp"
#include "harness.hpp"

#include <df/interpreter.hpp>
#include <df/names.hpp>
#include <df/print.hpp>
#include <df/renderer.hpp>

#include <algorithm>
#include <climits>
#include <string>
#include <vector>

namespace df::fuzz {
namespace {

constexpr std::array<int, 9> target_sizes{0, 1, 2, 3, 7, 8, 16, 31, 64};
constexpr std::array<int, 10> odd_view_sizes{0, 1, -1, 5, 64, 100, 16384, 100000, INT_MIN, INT_MAX};
constexpr std::array<SegmentName, 6> odd_names{
    0, -1, max_segment_name, max_segment_name + 1, INT64_MIN, INT64_MAX};
constexpr std::array<std::uint32_t, 10> line_widths{0, 1, 2, 3, 5, 8, 17, 100, 4096, 4097};
constexpr std::array<std::uint32_t, 9> text_sizes{0, 1, 2, 3, 8, 100, 1000, 1024, 1025};

Limits fuzz_limits() {
    Limits limits;
    limits.max_instructions = 2048;
    limits.max_points_per_primitive = 4096;
    limits.max_text_length = 256;
    return limits;
}

class Decoder {
public:
    Decoder(std::span<const std::uint8_t> data, const FrameCallback& on_frame)
        : in_(data), on_frame_(on_frame) {
        case_.file = DisplayFile(fuzz_limits());
    }

    RenderCase run() {
        header();
        while (!in_.empty()) {
            call();
        }
        return std::move(case_);
    }

private:
    Point point() {
        const double x = in_.number();
        return {x, in_.number()};
    }

    SegmentName name() {
        const std::uint8_t b = in_.byte();
        if (b < 240) {
            return 1 + b % 6;
        }
        return odd_names[b % odd_names.size()];
    }

    // Up to 11 points mostly, up to 2240 now and then, never more than `most`.
    std::vector<Point> points(std::size_t most = 4096) {
        const std::uint8_t b = in_.byte();
        const std::size_t count =
            std::min(most, b < 200 ? b % 12 : static_cast<std::size_t>(b - 199) * 40);
        std::vector<Point> out(count);
        for (Point& p : out) {
            p = in_.empty() && !out.empty() ? out.front() : point();
        }
        return out;
    }

    template <class Enum>
    Enum choice(int valid) {
        // One value past the valid ones, to see it refused.
        return static_cast<Enum>(in_.below(static_cast<std::size_t>(valid) + 1));
    }

    Transform2D transform() {
        switch (in_.below(8)) {
        case 0: {
            double m[6];
            for (double& v : m) {
                v = in_.number();
            }
            return Transform2D::matrix(m[0], m[1], m[2], m[3], m[4], m[5]);
        }
        case 1: {
            const double tx = in_.number();
            return Transform2D::translate(tx, in_.number());
        }
        case 2: {
            const double sx = in_.number();
            const double sy = in_.number();
            return Transform2D::scale_about(sx, sy, point());
        }
        case 3: {
            const double degrees = in_.number();
            return Transform2D::rotate_about(degrees, point());
        }
        case 4: {
            const double a = in_.number();
            const double b = in_.number();
            return Transform2D::reflect_line(a, b, in_.number()).value_or(Transform2D{});
        }
        case 5: {
            const double shx = in_.number();
            const double shy = in_.number();
            return Transform2D::shear(shx, shy, point());
        }
        case 6:
            return Transform2D::reflect_diagonal();
        default: {
            const Transform2D first = transform();
            return first.then(transform());
        }
        }
    }

    void header() {
        case_.target_width = in_.pick(target_sizes);
        case_.target_height = in_.pick(target_sizes);
        const std::uint8_t flags = in_.byte();
        case_.view.width = flags & 1 ? in_.pick(odd_view_sizes) : case_.target_width;
        case_.view.height = flags & 2 ? in_.pick(odd_view_sizes) : case_.target_height;
        case_.view.background = Color{in_.u32()};
        if (flags & 4) {
            const double x0 = in_.number();
            const double y0 = in_.number();
            const double x1 = in_.number();
            case_.view.window = Box{x0, y0, x1, in_.number()};
        }
        if (flags & 8) {
            const double x0 = in_.number();
            const double y0 = in_.number();
            const double x1 = in_.number();
            case_.view.viewport = Box{x0, y0, x1, in_.number()};
        }
        case_.view.clipping = flags & 16 ? Clipping::Off : Clipping::On;
    }

    // One API call; a df::Error must leave the display file exactly as it was.
    void call() {
        const std::size_t opcode = in_.below(42);
        if (opcode == 41) {
            if (on_frame_) {
                on_frame_(case_);
            }
            return;
        }
        DisplayFile& f = case_.file;
        const DisplayFile before = f;
        const AttributeState attributes = f.current_attributes();
        const std::uint64_t revision = f.revision();
        ++case_.calls;
        try {
            apply(f, opcode);
        } catch (const Error& error) {
            ++case_.refused;
            if (!(f == before) || !(f.current_attributes() == attributes) ||
                f.revision() != revision ||
                format_segment_table(f) != format_segment_table(before)) {
                fuzz_failure(std::string("a refused call changed the display file: ") +
                             error.what());
            }
        }
    }

    void apply(DisplayFile& f, std::size_t opcode) {
        switch (opcode) {
        case 0:
            return f.create_segment(name());
        case 1:
            return f.close_segment();
        case 2:
            return f.delete_segment(name());
        case 3: {
            const SegmentName old_name = name();
            return f.rename_segment(old_name, name());
        }
        case 4:
            return f.new_frame();
        case 5: {
            const SegmentName n = name();
            return f.set_visibility(n, choice<Visibility>(2));
        }
        case 6: {
            const SegmentName n = name();
            return f.set_highlighting(n, choice<Highlighting>(2));
        }
        case 7: {
            const SegmentName n = name();
            return f.set_priority(n, in_.byte() < 200 ? in_.byte() / 255.0 : in_.number());
        }
        case 8: {
            const SegmentName n = name();
            return f.set_detectability(n, choice<Detectability>(2));
        }
        case 9: {
            const SegmentName n = name();
            return f.set_transform(n, transform());
        }
        case 10:
            return f.set_color(Color{in_.u32()});
        case 11: {
            const LineStyle style = choice<LineStyle>(5);
            return f.set_line_style(style, in_.u16());
        }
        case 12:
            return f.set_line_width(in_.pick(line_widths));
        case 13: {
            const FillStyle style = choice<FillStyle>(14);
            const Color color{in_.u32()};
            return f.set_fill(style, color, in_.u64());
        }
        case 14:
            return f.set_line_algorithm(choice<LineAlgorithm>(2));
        case 15:
            return f.set_text_size(in_.pick(text_sizes));
        case 16:
            return f.set_text_direction(choice<TextDirection>(2));
        case 17:
            return f.set_marker(choice<MarkerType>(5));
        case 18:
            return f.set_pick_id(static_cast<std::int32_t>(in_.byte()));
        case 19:
            return f.move(point());
        case 20:
            return f.line(point());
        case 21:
            return f.point(point());
        case 22:
            return f.polyline(points());
        case 23:
            return f.polygon(points());
        case 24: {
            const Point a = point();
            return f.rect(a, point());
        }
        case 25: {
            const Point a = point();
            return f.bar(a, point());
        }
        case 26: {
            const Point c = point();
            return f.circle(c, in_.number());
        }
        case 27: {
            const Point c = point();
            return f.fill_circle(c, in_.number());
        }
        case 28: {
            const Point c = point();
            const double rx = in_.number();
            return f.ellipse(c, rx, in_.number());
        }
        case 29: {
            const Point c = point();
            const double rx = in_.number();
            return f.fill_ellipse(c, rx, in_.number());
        }
        case 30: {
            const Point c = point();
            const double r = in_.number();
            const double start = in_.number();
            return f.arc(c, r, start, in_.number());
        }
        case 31: {
            const Point c = point();
            const double rx = in_.number();
            const double ry = in_.number();
            const double start = in_.number();
            return f.elliptical_arc(c, rx, ry, start, in_.number());
        }
        case 32: {
            const Point c = point();
            const double r = in_.number();
            const double start = in_.number();
            return f.pie_slice(c, r, start, in_.number());
        }
        case 33: {
            const Point c = point();
            const double rx = in_.number();
            const double ry = in_.number();
            const double start = in_.number();
            return f.sector(c, rx, ry, start, in_.number());
        }
        case 34:
            // A Bézier of degree n costs n² per subdivision: one of degree 2000 takes 50 ms at
            // -O2 (within the flattener's work bound) but 10-40 s here under ASan and coverage,
            // which would stall the fuzzer. hostile_test.cpp draws such a curve instead.
            return f.bezier(points(64));
        case 35: {
            const std::uint32_t order = in_.byte() % 9;
            return f.bspline(order, points());
        }
        case 36: {
            const Point p0 = point();
            const Point p1 = point();
            const Point t0 = point();
            return f.hermite(p0, p1, t0, point());
        }
        case 37: {
            const Point at = point();
            std::string chars(in_.below(32), '\0');
            for (char& c : chars) {
                c = static_cast<char>(in_.byte());
            }
            return f.text(at, chars);
        }
        case 38:
            return f.mark(point());
        case 39:
            return f.flood_fill(point());
        default: {
            const Point seed = point();
            return f.boundary_fill(seed, Color{in_.u32()});
        }
        }
    }

    ByteReader in_;
    const FrameCallback& on_frame_;
    RenderCase case_;
};

constexpr int guard = 16;

std::uint32_t garbage_at(std::size_t i, std::uint32_t garbage) {
    return static_cast<std::uint32_t>((i + 1) * 0x9E3779B1u) ^ garbage;
}

} // namespace

RenderCase decode_render_case(std::span<const std::uint8_t> data, const FrameCallback& on_frame) {
    return Decoder(data, on_frame).run();
}

std::string describe(const RenderCase& c) {
    const auto box = [](const std::optional<Box>& b) {
        return b ? format_number(b->xmin) + " " + format_number(b->ymin) + " " +
                       format_number(b->xmax) + " " + format_number(b->ymax)
                 : std::string("none");
    };
    std::string out =
        "target " + std::to_string(c.target_width) + "x" + std::to_string(c.target_height) +
        ", view " + std::to_string(c.view.width) + "x" + std::to_string(c.view.height) +
        ", background " + color_name(c.view.background) + ", window " + box(c.view.window) +
        ", viewport " + box(c.view.viewport) + ", clip " +
        (c.view.clipping == Clipping::On ? "on" : "off") + "\n" + std::to_string(c.calls) +
        " calls, " + std::to_string(c.refused) + " refused\n" + format_segment_table(c.file);
    for (const Segment& row : c.file.segments()) {
        out += "segment " + std::to_string(row.name) + ":\n" + format_listing(c.file, row.name);
    }
    return out;
}

Framebuffer render_guarded(const DisplayFile& file, const View& view, int width, int height,
                           std::uint32_t garbage) {
    const std::ptrdiff_t stride = width + 2 * guard + static_cast<int>(garbage % 3);
    const std::ptrdiff_t rows = height + 2 * guard;
    std::vector<std::uint32_t> memory(static_cast<std::size_t>(stride * rows));
    for (std::size_t i = 0; i < memory.size(); ++i) {
        memory[i] = garbage_at(i, garbage);
    }
    const PixelView target{memory.data() + guard * stride + guard, width, height, stride};
    render(file, view, target);

    Framebuffer picture(width, height);
    for (std::ptrdiff_t r = 0; r < rows; ++r) {
        for (std::ptrdiff_t x = 0; x < stride; ++x) {
            const std::size_t i = static_cast<std::size_t>(r * stride + x);
            const bool inside = r >= guard && r < guard + height && x >= guard && x < guard + width;
            if (inside) {
                picture.data()[(r - guard) * width + (x - guard)] = memory[i];
            } else if (memory[i] != garbage_at(i, garbage)) {
                fuzz_failure("render wrote outside its target, at memory row " +
                             std::to_string(r - guard) + " column " + std::to_string(x - guard) +
                             " of a " + std::to_string(width) + "x" + std::to_string(height) +
                             " target");
            }
        }
    }
    return picture;
}

namespace {

// The frame the Framebuffer paths allocate, in pixels; they are only exercised for small ones.
long long frame_area(const View& view) {
    return static_cast<long long>(std::clamp(view.width, 0, max_frame_dimension)) *
           std::clamp(view.height, 0, max_frame_dimension);
}

constexpr long long max_checked_area = 1 << 16;

// The Renderer's frame (banded on two threads, incremental when it can) equals df::render.
void check_renderer_frame(Renderer& renderer, const RenderCase& c) {
    if (frame_area(c.view) > max_checked_area) {
        return;
    }
    const Framebuffer& frame = renderer.render_frame(c.file, c.view);
    Framebuffer expected;
    render(c.file, c.view, expected);
    if (!(frame == expected)) {
        fuzz_failure("Renderer::render_frame differs from df::render (" +
                     std::string(renderer.last_stats().full ? "full" : "incremental") + " redraw)");
    }
}

} // namespace

void fuzz_render(std::span<const std::uint8_t> data) {
    Renderer renderer(RenderOptions{2, Incremental::On});
    const FrameCallback on_frame = [&](const RenderCase& c) {
        check_renderer_frame(renderer, c);
    };
    const RenderCase c = decode_render_case(data, on_frame);
    check_renderer_frame(renderer, c);
    const Framebuffer first = render_guarded(c.file, c.view, c.target_width, c.target_height, 1);
    const Framebuffer second =
        render_guarded(c.file, c.view, c.target_width, c.target_height, 0xC0FFEE);
    if (!(first == second)) {
        fuzz_failure("render's picture depends on what the target held before");
    }
    // The Framebuffer overload allocates view.width x view.height: only for small views here.
    if (frame_area(c.view) <= max_checked_area) {
        Framebuffer framebuffer(3, 5);
        render(c.file, c.view, framebuffer);
        if (framebuffer.width() != std::clamp(c.view.width, 0, max_frame_dimension) ||
            framebuffer.height() != std::clamp(c.view.height, 0, max_frame_dimension)) {
            fuzz_failure("render(Framebuffer&) did not size the target to the view");
        }
        if (c.view.width == c.target_width && c.view.height == c.target_height &&
            !(framebuffer == first)) {
            fuzz_failure("render into a Framebuffer differs from render into a PixelView");
        }
    }
    for (const Segment& row : c.file.segments()) {
        (void)segment_bounds(c.file, c.view, row.name);
    }
    (void)pick(c.file, c.view, Point{c.target_width / 2.0, c.target_height / 2.0}, 2.0);
    (void)pick(c.file, c.view, Point{-1e300, 1e300}, 1e300);
}

} // namespace df::fuzz
