// Cairo on a 1920x1080 ARGB32 image surface, aliased (CAIRO_ANTIALIAS_NONE) or antialiased
// (the default), drawing each workload the way a Cairo application would: one source color,
// one path and one stroke or fill per primitive. Cairo's y runs down: a device point (x, y) of
// ours is (x, H - y) here; a point that names pixel (x, y) is that pixel's centre
// (x + 0.5, H - 1 - y + 0.5), since a 1-pixel stroke is centred on its path.
#include "race/painter.hpp"

#include <cairo.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace df::bench {

namespace {

constexpr double h = frame_height;

class CairoPainter final : public Painter {
public:
    explicit CairoPainter(CairoAntialias antialias)
        : antialias_(antialias),
          surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, frame_width, frame_height)),
          cr_(cairo_create(surface_)) {
        if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
            throw std::runtime_error("cairo: cannot create the image surface");
        }
        cairo_set_antialias(cr_, antialias == CairoAntialias::None ? CAIRO_ANTIALIAS_NONE
                                                                   : CAIRO_ANTIALIAS_DEFAULT);
        cairo_set_line_width(cr_, 1.0);
        cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
        // Miter joins would add spikes of up to 5 pixels at the stars' sharp vertices, which
        // the other implementations' 1-pixel polylines do not have.
        cairo_set_line_join(cr_, CAIRO_LINE_JOIN_BEVEL);
    }
    ~CairoPainter() override {
        cairo_destroy(cr_);
        cairo_surface_destroy(surface_);
    }
    CairoPainter(const CairoPainter&) = delete;
    CairoPainter& operator=(const CairoPainter&) = delete;

    std::string_view name() const override {
        return antialias_ == CairoAntialias::None ? "cairo" : "cairo-aa";
    }
    bool supports(PrimitiveKind) const override { return true; }

    void prepare(const Workload& workload) override {
        workload_ = &workload;
        if (workload.kind == PrimitiveKind::Star) {
            scene_ = PixelScene(workload);
            if (workload.id == WorkloadId::W7) {
                draw_whole_scene();
                cairo_surface_flush(surface_);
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
            cairo_surface_flush(surface_);
            return;
        }
        clear();
        switch (w.kind) {
        case PrimitiveKind::Line:
            for (const LineSegment& s : w.lines) {
                set_color(s.color);
                cairo_move_to(cr_, s.x0 + 0.5, h - s.y0 - 0.5);
                cairo_line_to(cr_, s.x1 + 0.5, h - s.y1 - 0.5);
                cairo_stroke(cr_);
            }
            break;
        case PrimitiveKind::Polygon:
            for (const PolygonShape& p : w.polygons) {
                set_color(p.color);
                const Point* v = w.vertices.data() + p.first;
                cairo_move_to(cr_, v[0].x, h - v[0].y);
                for (std::uint32_t k = 1; k < p.count; ++k) {
                    cairo_line_to(cr_, v[k].x, h - v[k].y);
                }
                cairo_close_path(cr_);
                cairo_fill(cr_);
            }
            break;
        case PrimitiveKind::Circle:
        case PrimitiveKind::FilledCircle:
            for (const CircleShape& c : w.circles) {
                set_color(c.color);
                // A 1-pixel stroke at radius r covers r ± 0.5, as a midpoint circle does; the
                // filled circle of the others is that outline and its inside, so r + 0.5.
                const double radius = w.kind == PrimitiveKind::Circle ? c.radius : c.radius + 0.5;
                cairo_arc(cr_, c.x + 0.5, h - c.y - 0.5, radius, 0.0, 2.0 * std::numbers::pi);
                if (w.kind == PrimitiveKind::Circle) {
                    cairo_stroke(cr_);
                } else {
                    cairo_fill(cr_);
                }
            }
            break;
        case PrimitiveKind::Bar:
            for (const RectShape& r : w.rects) {
                set_color(r.color);
                cairo_rectangle(cr_, r.x, h - r.y - r.height, r.width, r.height);
                cairo_fill(cr_);
            }
            break;
        case PrimitiveKind::Clear:
        case PrimitiveKind::Star:
            break;
        }
        cairo_surface_flush(surface_);
    }

    void redraw_scene() override {
        draw_whole_scene();
        cairo_surface_flush(surface_);
    }

    PictureView picture() const override {
        const std::ptrdiff_t stride = cairo_image_surface_get_stride(surface_) / 4;
        // ARGB32 rows are 4-byte aligned, so the data may be read as 32-bit pixels.
        const void* data = cairo_image_surface_get_data(surface_);
        return {static_cast<const std::uint32_t*>(data), frame_width, frame_height, stride};
    }

private:
    void set_color(Color c) {
        cairo_set_source_rgb(cr_, c.red() / 255.0, c.green() / 255.0, c.blue() / 255.0);
    }

    void clear() {
        set_color(workload_->background);
        cairo_set_operator(cr_, CAIRO_OPERATOR_SOURCE);
        cairo_paint(cr_);
        cairo_set_operator(cr_, CAIRO_OPERATOR_OVER);
    }

    void draw_object(std::size_t i) {
        set_color(scene_.color(i));
        const auto outline = scene_.outline(i);
        cairo_move_to(cr_, outline[0].x + 0.5, h - outline[0].y - 0.5);
        // The outline repeats its first point last; close_path joins it instead.
        for (std::size_t k = 1; k + 1 < outline.size(); ++k) {
            cairo_line_to(cr_, outline[k].x + 0.5, h - outline[k].y - 0.5);
        }
        cairo_close_path(cr_);
        cairo_stroke(cr_);
    }

    void draw_whole_scene() {
        clear();
        for (std::size_t i = 0; i < scene_.size(); ++i) {
            draw_object(i);
        }
    }

    // W7: clip to the union of the damaged boxes, clear it, redraw the objects touching it.
    void redraw_damage() {
        const auto damage = scene_.damage();
        if (damage.empty()) {
            return;
        }
        cairo_save(cr_);
        // Damaged boxes overlap: under even-odd the overlaps would fall out of the clip.
        cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
        for (const PixelBox& d : damage) {
            cairo_rectangle(cr_, d.x0, h - 1 - d.y1, d.x1 - d.x0 + 1, d.y1 - d.y0 + 1);
        }
        cairo_clip(cr_);
        clear();
        for (std::size_t i = 0; i < scene_.size(); ++i) {
            for (const PixelBox& d : damage) {
                if (scene_.box(i).intersects(d)) {
                    draw_object(i);
                    break;
                }
            }
        }
        cairo_restore(cr_);
    }

    CairoAntialias antialias_;
    cairo_surface_t* surface_;
    cairo_t* cr_;
    const Workload* workload_ = nullptr;
    PixelScene scene_;
};

} // namespace

std::unique_ptr<Painter> make_cairo_painter(CairoAntialias antialias) {
    return std::make_unique<CairoPainter>(antialias);
}

std::string cairo_version() {
    return cairo_version_string();
}

} // namespace df::bench
