// Our whole pipeline: the workload recorded into a df::DisplayFile once (untimed), then every
// timed unit draws that display file into a 1920x1080 df::Framebuffer (clear, display-file
// walk, segment transform, clip, raster). One thread ("ours"): df::render; W6 sets every
// segment's transform and renders in full with df::Renderer::render (one thread, so the same
// bands as with more); W7 sets the 10 moved segments' transforms and draws the frame with
// df::Renderer::render_frame, which redraws only the damaged rectangles. Two threads
// ("ours-2t"): df::Renderer::render on two threads for W1–W6, render_frame for W7.
#include "race/painter.hpp"

#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"

#include <df/interpreter.hpp>
#include <df/renderer.hpp>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <string>

namespace df::bench {

namespace {

class OurPainter final : public Painter {
public:
    explicit OurPainter(unsigned threads)
        : threads_(threads), target_(frame_width, frame_height),
          full_(std::make_unique<Renderer>(RenderOptions{threads, Incremental::Off})) {
        view_.width = frame_width;
        view_.height = frame_height;
    }

    std::string_view name() const override { return threads_ == 1 ? "ours" : "ours-2t"; }
    bool supports(PrimitiveKind) const override { return true; }

    void prepare(const Workload& workload) override {
        view_.background = workload.background;
        shown_ = &target_;
        incremental_ = workload.id == WorkloadId::W7;
        if (workload.kind == PrimitiveKind::Star) {
            state_.emplace(workload);
            file_ = record_scene(workload, *state_);
            if (incremental_) {
                // One thread, like every other column; the first frame is a full redraw.
                renderer_ = std::make_unique<Renderer>(RenderOptions{threads_, Incremental::On});
                shown_ = &renderer_->render_frame(file_, view_);
            }
        } else {
            state_.reset();
            file_ = record_primitives(workload);
        }
    }

    void run() override {
        if (state_) {
            pose_scene(file_, *state_, state_->advance());
        }
        if (incremental_) {
            shown_ = &renderer_->render_frame(file_, view_);
        } else if (threads_ == 1 && !state_) {
            render(file_, view_, target_);
        } else {
            full_->render(file_, view_, target_);
        }
    }

    void redraw_scene() override {
        render(file_, view_, target_);
        shown_ = &target_;
    }

    PictureView picture() const override {
        return {shown_->data(), shown_->width(), shown_->height(), shown_->stride()};
    }

    std::string note() const override {
        if (!incremental_) {
            return {};
        }
        const RenderStats& s = renderer_->last_stats();
        return (s.full ? std::string("last frame a full redraw, ") : std::string()) +
               std::to_string(s.damaged_rects) + " damaged rectangles, " +
               std::to_string(s.damaged_pixels) + " pixels, " + std::to_string(s.segments_drawn) +
               " segment walks in the last frame";
    }

private:
    unsigned threads_;
    DisplayFile file_;
    View view_;
    Framebuffer target_;
    const Framebuffer* shown_ = &target_;
    bool incremental_ = false;
    std::unique_ptr<Renderer> full_;
    std::unique_ptr<Renderer> renderer_;
    std::optional<SceneState> state_;
};

// One thread, one way of laying the frame out, to compare them in one run: "ours-whole" clears
// the frame and draws it whole (pipeline::draw_segments, the plain path); "ours-bands" always
// draws it in bands of DF_BAND_ROWS rows (default: the library's), whatever the picture;
// "ours-in-order" lays it out as df::render does but draws each band's commands in order (no
// front-to-back painting of opaque fills).
class LayoutPainter final : public Painter {
public:
    explicit LayoutPainter(OurLayout layout) : layout_(layout), target_(frame_width, frame_height) {
        view_.width = frame_width;
        view_.height = frame_height;
        if (const char* rows = std::getenv("DF_BAND_ROWS")) {
            how_.band_rows = std::max(1, std::atoi(rows));
        }
        how_.banding =
            layout == OurLayout::InOrder ? pipeline::Banding::Auto : pipeline::Banding::Always;
        if (layout == OurLayout::InOrder) {
            how_.front_to_back_from = std::numeric_limits<double>::infinity();
        }
    }

    std::string_view name() const override {
        switch (layout_) {
        case OurLayout::Whole:
            return "ours-whole";
        case OurLayout::Bands:
            return "ours-bands";
        case OurLayout::InOrder:
            break;
        }
        return "ours-in-order";
    }
    bool supports(PrimitiveKind) const override { return true; }

    void prepare(const Workload& workload) override {
        view_.background = workload.background;
        if (workload.kind == PrimitiveKind::Star) {
            state_.emplace(workload);
            file_ = record_scene(workload, *state_);
        } else {
            state_.reset();
            file_ = record_primitives(workload);
        }
    }

    void run() override {
        if (state_) {
            pose_scene(file_, *state_, state_->advance());
        }
        draw();
    }
    void redraw_scene() override { draw(); }

    PictureView picture() const override {
        return {target_.data(), target_.width(), target_.height(), target_.stride()};
    }

private:
    void draw() {
        const auto space = pipeline::device_space(view_);
        const auto order = pipeline::drawing_order(file_);
        const PixelView frame = target_.view();
        const raster::DeviceBox all{0, 0, frame.width - 1, frame.height - 1};
        if (layout_ == OurLayout::Whole) {
            target_.clear(view_.background);
            pipeline::draw_segments(file_, view_.background, *space, order, frame, all);
        } else {
            pipeline::draw_segments_banded(file_, view_.background, *space, order, frame, all,
                                           how_);
        }
    }

    OurLayout layout_;
    pipeline::BandedDraw how_;
    DisplayFile file_;
    View view_;
    Framebuffer target_;
    std::optional<SceneState> state_;
};

} // namespace

std::unique_ptr<Painter> make_our_painter(unsigned threads) {
    return std::make_unique<OurPainter>(threads);
}

std::unique_ptr<Painter> make_our_layout_painter(OurLayout layout) {
    return std::make_unique<LayoutPainter>(layout);
}

} // namespace df::bench
