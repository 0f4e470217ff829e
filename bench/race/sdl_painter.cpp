// SDL2's software renderer (SDL_CreateSoftwareRenderer on an ARGB8888 surface, no video
// subsystem needed) where it has the primitive: SDL_RenderDrawLine(s) for lines and polylines,
// SDL_RenderDrawPoints for circle outlines (midpoint circle), SDL_RenderFillRects of
// one-row spans for filled circles, SDL_RenderFillRect for bars; no even-odd polygons. SDL's y
// runs down: pixel (x, y) of ours is pixel (x, H - 1 - y) here.
#include "race/painter.hpp"

#include <SDL.h>

#include <stdexcept>
#include <string>

namespace df::bench {

namespace {

constexpr int h = frame_height;

class SdlPainter final : public Painter {
public:
    SdlPainter()
        : surface_(SDL_CreateRGBSurfaceWithFormat(0, frame_width, frame_height, 32,
                                                  SDL_PIXELFORMAT_ARGB8888)) {
        if (surface_ == nullptr) {
            throw std::runtime_error(std::string("SDL_CreateRGBSurfaceWithFormat: ") +
                                     SDL_GetError());
        }
        renderer_ = SDL_CreateSoftwareRenderer(surface_);
        if (renderer_ == nullptr) {
            SDL_FreeSurface(surface_);
            throw std::runtime_error(std::string("SDL_CreateSoftwareRenderer: ") + SDL_GetError());
        }
        SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_NONE);
    }
    ~SdlPainter() override {
        SDL_DestroyRenderer(renderer_);
        SDL_FreeSurface(surface_);
    }
    SdlPainter(const SdlPainter&) = delete;
    SdlPainter& operator=(const SdlPainter&) = delete;

    std::string_view name() const override { return "sdl2"; }
    bool supports(PrimitiveKind kind) const override { return kind != PrimitiveKind::Polygon; }

    void prepare(const Workload& workload) override {
        workload_ = &workload;
        if (workload.kind == PrimitiveKind::Star) {
            scene_ = PixelScene(workload);
            if (workload.id == WorkloadId::W7) {
                draw_whole_scene();
                SDL_RenderFlush(renderer_);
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
            SDL_RenderFlush(renderer_);
            return;
        }
        clear();
        switch (w.kind) {
        case PrimitiveKind::Line:
            for (const LineSegment& s : w.lines) {
                set_color(s.color);
                SDL_RenderDrawLine(renderer_, s.x0, h - 1 - s.y0, s.x1, h - 1 - s.y1);
            }
            break;
        case PrimitiveKind::Circle:
            for (const CircleShape& c : w.circles) {
                set_color(c.color);
                points_.clear();
                const int cx = c.x;
                const int cy = h - 1 - c.y;
                circle_octant(c.radius, [&](int x, int y) {
                    points_.insert(points_.end(), {{cx + x, cy + y},
                                                   {cx - x, cy + y},
                                                   {cx + x, cy - y},
                                                   {cx - x, cy - y},
                                                   {cx + y, cy + x},
                                                   {cx - y, cy + x},
                                                   {cx + y, cy - x},
                                                   {cx - y, cy - x}});
                });
                SDL_RenderDrawPoints(renderer_, points_.data(), static_cast<int>(points_.size()));
            }
            break;
        case PrimitiveKind::FilledCircle:
            for (const CircleShape& c : w.circles) {
                set_color(c.color);
                spans_.clear();
                const int cx = c.x;
                const int cy = h - 1 - c.y;
                circle_spans(c.radius, half_widths_, [&](int dy, int half) {
                    spans_.push_back({cx - half, cy + dy, 2 * half + 1, 1});
                });
                SDL_RenderFillRects(renderer_, spans_.data(), static_cast<int>(spans_.size()));
            }
            break;
        case PrimitiveKind::Bar:
            for (const RectShape& r : w.rects) {
                set_color(r.color);
                const SDL_Rect rect{r.x, h - r.y - r.height, r.width, r.height};
                SDL_RenderFillRect(renderer_, &rect);
            }
            break;
        case PrimitiveKind::Polygon:
        case PrimitiveKind::Clear:
        case PrimitiveKind::Star:
            break;
        }
        SDL_RenderFlush(renderer_);
    }

    void redraw_scene() override {
        draw_whole_scene();
        SDL_RenderFlush(renderer_);
    }

    PictureView picture() const override {
        return {static_cast<const std::uint32_t*>(surface_->pixels), frame_width, frame_height,
                surface_->pitch / 4};
    }

private:
    void set_color(Color c) {
        SDL_SetRenderDrawColor(renderer_, c.red(), c.green(), c.blue(), 255);
    }

    void clear() {
        set_color(workload_->background);
        SDL_RenderClear(renderer_);
    }

    void draw_object(std::size_t i) {
        set_color(scene_.color(i));
        const auto outline = scene_.outline(i);
        points_.clear();
        for (const PixelPoint& p : outline) {
            points_.push_back({p.x, h - 1 - p.y});
        }
        SDL_RenderDrawLines(renderer_, points_.data(), static_cast<int>(points_.size()));
    }

    void draw_whole_scene() {
        clear();
        for (std::size_t i = 0; i < scene_.size(); ++i) {
            draw_object(i);
        }
    }

    // W7: SDL has one clip rectangle at a time, so each damaged box is redrawn on its own.
    // SDL_RenderClear ignores the clip rectangle; a filled rectangle clears the box.
    void redraw_damage() {
        for (const PixelBox& d : scene_.damage()) {
            const SDL_Rect rect{d.x0, h - 1 - d.y1, d.x1 - d.x0 + 1, d.y1 - d.y0 + 1};
            SDL_RenderSetClipRect(renderer_, &rect);
            set_color(workload_->background);
            SDL_RenderFillRect(renderer_, &rect);
            for (std::size_t i = 0; i < scene_.size(); ++i) {
                if (scene_.box(i).intersects(d)) {
                    draw_object(i);
                }
            }
        }
        SDL_RenderSetClipRect(renderer_, nullptr);
    }

    SDL_Surface* surface_;
    SDL_Renderer* renderer_ = nullptr;
    const Workload* workload_ = nullptr;
    PixelScene scene_;
    std::vector<SDL_Point> points_;
    std::vector<SDL_Rect> spans_;
    std::vector<int> half_widths_;
};

} // namespace

std::unique_ptr<Painter> make_sdl_painter() {
    return std::make_unique<SdlPainter>();
}

std::string sdl_version() {
    SDL_version v;
    SDL_GetVersion(&v);
    return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

} // namespace df::bench
