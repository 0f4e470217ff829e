// PixelScene: the W6/W7 objects as device pixels at their current pose, and the damage boxes.
#include "race/painter.hpp"

#include <algorithm>
#include <cmath>

namespace df::bench {

PixelScene::PixelScene(const Workload& workload)
    : workload_(&workload), state_(std::in_place, workload),
      points_per_object_(workload.objects.empty() ? 0 : workload.objects.front().outline.size()),
      points_(points_per_object_ * workload.objects.size()), boxes_(workload.objects.size()) {
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
        place(i);
    }
}

std::span<const PixelPoint> PixelScene::outline(std::size_t object) const {
    return std::span<const PixelPoint>(points_).subspan(object * points_per_object_,
                                                        points_per_object_);
}

void PixelScene::place(std::size_t object) {
    const Transform2D t = state_->transform(object);
    const auto& outline = workload_->objects[object].outline;
    PixelPoint* out = points_.data() + object * points_per_object_;
    PixelBox box{frame_width, frame_height, -1, -1};
    for (std::size_t k = 0; k < points_per_object_; ++k) {
        const Point p = t.apply(outline[k]);
        // The scene stays within 60 pixels of the frame, so the casts are safe.
        const PixelPoint q{static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
        out[k] = q;
        box.x0 = std::min(box.x0, q.x);
        box.y0 = std::min(box.y0, q.y);
        box.x1 = std::max(box.x1, q.x);
        box.y1 = std::max(box.y1, q.y);
    }
    boxes_[object] = {box.x0 - 2, box.y0 - 2, box.x1 + 2, box.y1 + 2};
}

void PixelScene::advance() {
    damage_.clear();
    for (const std::size_t i : state_->advance()) {
        PixelBox d = boxes_[i];
        place(i);
        const PixelBox& now = boxes_[i];
        d = {std::min(d.x0, now.x0), std::min(d.y0, now.y0), std::max(d.x1, now.x1),
             std::max(d.y1, now.y1)};
        d = {std::max(d.x0, 0), std::max(d.y0, 0), std::min(d.x1, frame_width - 1),
             std::min(d.y1, frame_height - 1)};
        if (!d.empty()) {
            damage_.push_back(d);
        }
    }
}

} // namespace df::bench
