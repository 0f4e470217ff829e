// Our whole pipeline: the workload recorded into a df::DisplayFile once (untimed), then every
// timed unit draws that display file into a 1920x1080 df::Framebuffer (clear, display-file
// walk, segment transform, clip, raster). One thread ("ours"): df::render; W6 sets every
// segment's transform and renders in full with df::Renderer::render (one thread, so the same
// bands as with more); W7 sets the 10 moved segments' transforms and draws the frame with
// df::Renderer::render_frame, which redraws only the damaged rectangles. Two threads
// ("ours-2t"): df::Renderer::render on two threads for W1–W6, render_frame for W7.
#include "race/painter.hpp"

#include <df/interpreter.hpp>
#include <df/renderer.hpp>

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

} // namespace

std::unique_ptr<Painter> make_our_painter(unsigned threads) {
    return std::make_unique<OurPainter>(threads);
}

} // namespace df::bench
