// Window-to-viewport set-up, clip boxes, drawing order.
#include "pipeline/device_space.hpp"
#include "pipeline/draw.hpp"

#include <df/viewing.hpp>

#include <algorithm>
#include <cmath>

namespace df::pipeline {

int pixel_of(double v) {
    constexpr double limit = 1073741824.0; // 2^30: far outside any frame, far inside int
    if (!(v > -limit)) {
        return -1073741824;
    }
    if (!(v < limit)) {
        return 1073741824;
    }
    return static_cast<int>(std::floor(v));
}

View within_frame_limit(View view) {
    view.width = std::clamp(view.width, 0, max_frame_dimension);
    view.height = std::clamp(view.height, 0, max_frame_dimension);
    return view;
}

std::optional<DeviceSpace> device_space(const View& view) {
    const auto map = window_to_viewport(view.window_or_frame(), view.viewport_or_frame());
    if (!map) {
        return std::nullopt;
    }
    const double width = std::max(0, view.width);
    const double height = std::max(0, view.height);
    clip::ClipRect rect{0.0, 0.0, width, height};
    if (view.clipping == Clipping::On) {
        // Clipping against the window is clipping against its image, the viewport (the map is
        // an axis-aligned scale and translation).
        const clip::ClipRect viewport = clip::ClipRect::normalised(view.viewport_or_frame());
        rect = {std::max(rect.xmin, viewport.xmin), std::max(rect.ymin, viewport.ymin),
                std::min(rect.xmax, viewport.xmax), std::min(rect.ymax, viewport.ymax)};
    }
    // The pixels whose centres lie in [xmin, xmax) x [ymin, ymax).
    const raster::DeviceBox pixels{
        pixel_of(std::ceil(rect.xmin - 0.5)), pixel_of(std::ceil(rect.ymin - 0.5)),
        pixel_of(std::ceil(rect.xmax - 0.5)) - 1, pixel_of(std::ceil(rect.ymax - 0.5)) - 1};
    return DeviceSpace{*map, pixels, rect};
}

std::vector<const Segment*> drawing_order(const DisplayFile& file) {
    std::vector<const Segment*> order;
    for (const Segment& row : file.segments()) {
        if (row.attributes.visibility == Visibility::Visible && row.size > 0) {
            order.push_back(&row);
        }
    }
    put_in_drawing_order(order);
    return order;
}

void put_in_drawing_order(std::vector<const Segment*>& rows) {
    const auto by_priority = [](const Segment* a, const Segment* b) {
        return a->attributes.priority < b->attributes.priority;
    };
    // Sorted already when priorities are equal or rising: the stable sort would keep it so.
    if (!std::is_sorted(rows.begin(), rows.end(), by_priority)) {
        std::stable_sort(rows.begin(), rows.end(), by_priority);
    }
}

bool has_raster_operation(const SegmentView& segment) {
    for (const Instruction& instruction : segment.instructions) {
        if (std::holds_alternative<op::FloodFill>(instruction) ||
            std::holds_alternative<op::BoundaryFill>(instruction)) {
            return true;
        }
    }
    return false;
}

} // namespace df::pipeline
