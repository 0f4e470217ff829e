// The "plain textbook C++" baseline: a bounds-checked putpixel and the lab-manual algorithms
// written the way a course writes them (octant Bresenham lines, the midpoint circle with 8-way
// symmetry, a scan-line even-odd fill that intersects every edge on every row, nested
// loops for bars), no clipping beyond putpixel's check.
#include "race/painter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace df::bench {

namespace {

class TextbookPainter final : public Painter {
public:
    TextbookPainter()
        : pixels_(static_cast<std::size_t>(frame_width) * frame_height, colors::black.argb) {}

    std::string_view name() const override { return "textbook"; }
    bool supports(PrimitiveKind) const override { return true; }

    void prepare(const Workload& workload) override {
        workload_ = &workload;
        if (workload.kind == PrimitiveKind::Star) {
            scene_ = PixelScene(workload);
            if (workload.id == WorkloadId::W7) {
                draw_whole_scene();
            }
        }
    }

    void run() override {
        const Workload& w = *workload_;
        if (w.kind == PrimitiveKind::Star) {
            scene_.advance();
            if (w.id == WorkloadId::W7) {
                redraw_damage();
            } else {
                draw_whole_scene();
            }
            return;
        }
        clear(w.background.argb);
        switch (w.kind) {
        case PrimitiveKind::Line:
            for (const LineSegment& s : w.lines) {
                line(s.x0, s.y0, s.x1, s.y1, s.color.argb);
            }
            break;
        case PrimitiveKind::Polygon:
            for (const PolygonShape& p : w.polygons) {
                fill_polygon(std::span<const Point>(w.vertices).subspan(p.first, p.count),
                             p.color.argb);
            }
            break;
        case PrimitiveKind::Circle:
            for (const CircleShape& c : w.circles) {
                circle(c.x, c.y, c.radius, c.color.argb);
            }
            break;
        case PrimitiveKind::FilledCircle:
            for (const CircleShape& c : w.circles) {
                fill_circle(c.x, c.y, c.radius, c.color.argb);
            }
            break;
        case PrimitiveKind::Bar:
            for (const RectShape& r : w.rects) {
                for (int y = r.y; y < r.y + r.height; ++y) {
                    for (int x = r.x; x < r.x + r.width; ++x) {
                        putpixel(x, y, r.color.argb);
                    }
                }
            }
            break;
        case PrimitiveKind::Clear:
        case PrimitiveKind::Star:
            break;
        }
    }

    void redraw_scene() override { draw_whole_scene(); }

    PictureView picture() const override {
        return {pixels_.data(), frame_width, frame_height, frame_width};
    }

private:
    void putpixel(int x, int y, std::uint32_t c) {
        if (x >= clip_.x0 && x <= clip_.x1 && y >= clip_.y0 && y <= clip_.y1) {
            pixels_[static_cast<std::size_t>(frame_height - 1 - y) * frame_width +
                    static_cast<std::size_t>(x)] = c;
        }
    }

    void clear(std::uint32_t c) { std::fill(pixels_.begin(), pixels_.end(), c); }

    // Bresenham with the decision variable p = 2·dminor - dmajor, one case per driving axis,
    // walked from the end with the smaller major coordinate (the seed's "from the left/lower
    // end point"), so that a line covers the same pixels whichever way it is given.
    void line(int x0, int y0, int x1, int y1, std::uint32_t c) {
        const bool x_major = std::abs(x1 - x0) >= std::abs(y1 - y0);
        if (x_major ? x1 < x0 : y1 < y0) {
            std::swap(x0, x1);
            std::swap(y0, y1);
        }
        const int dx = std::abs(x1 - x0);
        const int dy = std::abs(y1 - y0);
        const int sx = x1 >= x0 ? 1 : -1;
        const int sy = y1 >= y0 ? 1 : -1;
        int x = x0;
        int y = y0;
        putpixel(x, y, c);
        if (dx >= dy) {
            int p = 2 * dy - dx;
            for (int i = 0; i < dx; ++i) {
                x += sx;
                if (p >= 0) {
                    y += sy;
                    p -= 2 * dx;
                }
                p += 2 * dy;
                putpixel(x, y, c);
            }
        } else {
            int p = 2 * dx - dy;
            for (int i = 0; i < dy; ++i) {
                y += sy;
                if (p >= 0) {
                    x += sx;
                    p -= 2 * dy;
                }
                p += 2 * dx;
                putpixel(x, y, c);
            }
        }
    }

    void circle(int cx, int cy, int r, std::uint32_t c) {
        circle_octant(r, [&](int x, int y) {
            putpixel(cx + x, cy + y, c);
            putpixel(cx - x, cy + y, c);
            putpixel(cx + x, cy - y, c);
            putpixel(cx - x, cy - y, c);
            putpixel(cx + y, cy + x, c);
            putpixel(cx - y, cy + x, c);
            putpixel(cx + y, cy - x, c);
            putpixel(cx - y, cy - x, c);
        });
    }

    void fill_circle(int cx, int cy, int r, std::uint32_t c) {
        circle_spans(r, half_widths_, [&](int dy, int half) {
            for (int x = cx - half; x <= cx + half; ++x) {
                putpixel(x, cy + dy, c);
            }
        });
    }

    // Even-odd at pixel centres: on row j (centre j + 0.5) every edge crossing the centre line
    // gives an x; sorted, they pair up into spans of the pixels whose centres lie in [xl, xr).
    void fill_polygon(std::span<const Point> v, std::uint32_t c) {
        double ymin = v[0].y;
        double ymax = v[0].y;
        for (const Point& p : v) {
            ymin = std::min(ymin, p.y);
            ymax = std::max(ymax, p.y);
        }
        const int j0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
        const int j1 = std::min(frame_height - 1, static_cast<int>(std::floor(ymax - 0.5)));
        for (int j = j0; j <= j1; ++j) {
            const double yc = j + 0.5;
            crossings_.clear();
            for (std::size_t k = 0; k < v.size(); ++k) {
                const Point& a = v[k];
                const Point& b = v[(k + 1) % v.size()];
                if ((a.y <= yc) != (b.y <= yc)) {
                    crossings_.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
                }
            }
            std::sort(crossings_.begin(), crossings_.end());
            for (std::size_t k = 0; k + 1 < crossings_.size(); k += 2) {
                const double xl = std::clamp(crossings_[k], -1.0, frame_width + 1.0);
                const double xr = std::clamp(crossings_[k + 1], -1.0, frame_width + 1.0);
                const int i0 = static_cast<int>(std::ceil(xl - 0.5));
                const int i1 = static_cast<int>(std::ceil(xr - 0.5)) - 1;
                for (int i = i0; i <= i1; ++i) {
                    putpixel(i, j, c);
                }
            }
        }
    }

    void draw_object(std::size_t i) {
        const auto outline = scene_.outline(i);
        const std::uint32_t c = scene_.color(i).argb;
        for (std::size_t k = 0; k + 1 < outline.size(); ++k) {
            line(outline[k].x, outline[k].y, outline[k + 1].x, outline[k + 1].y, c);
        }
    }

    void draw_whole_scene() {
        clear(workload_->background.argb);
        for (std::size_t i = 0; i < scene_.size(); ++i) {
            draw_object(i);
        }
    }

    // W7: each damaged box is cleared and every object touching it redrawn, clipped to it.
    void redraw_damage() {
        for (const PixelBox& d : scene_.damage()) {
            clip_ = d;
            for (int y = d.y0; y <= d.y1; ++y) {
                for (int x = d.x0; x <= d.x1; ++x) {
                    putpixel(x, y, workload_->background.argb);
                }
            }
            for (std::size_t i = 0; i < scene_.size(); ++i) {
                if (scene_.box(i).intersects(d)) {
                    draw_object(i);
                }
            }
        }
        clip_ = whole_frame;
    }

    static constexpr PixelBox whole_frame{0, 0, frame_width - 1, frame_height - 1};

    std::vector<std::uint32_t> pixels_;
    PixelBox clip_ = whole_frame;
    const Workload* workload_ = nullptr;
    PixelScene scene_;
    std::vector<double> crossings_;
    std::vector<int> half_widths_;
};

} // namespace

std::unique_ptr<Painter> make_textbook_painter() {
    return std::make_unique<TextbookPainter>();
}

} // namespace df::bench
