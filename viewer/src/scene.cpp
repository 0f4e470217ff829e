// animation_from_scene: a script's Scene played through the viewer's update callback.
#include <df/viewer/scene.hpp>

#include <cmath>
#include <memory>

namespace df::viewer {

Animation animation_from_scene(Scene scene, std::string title) {
    Animation animation;
    animation.title = std::move(title);
    animation.view = scene.view;
    animation.fps = scene.fps > 0.0 && std::isfinite(scene.fps) ? scene.fps : 30.0;
    if (!scene.animated()) {
        animation.file = scene.file;
        return animation;
    }
    const std::size_t frames = std::max<std::size_t>(1, scene.frame_count());
    animation.duration = static_cast<double>(frames) / animation.fps;
    animation.file = scene.state_at(scene.frame_time(0));
    const double fps = animation.fps;
    auto shared = std::make_shared<const Scene>(std::move(scene));
    animation.update = [shared, fps, frames](DisplayFile& file, double t) {
        // t is k / fps for the frame k the viewer shows; round back to k and let the scene say
        // when its frame k is, so that floating point never lands on the frame before.
        const auto k = static_cast<long long>(std::llround(t * fps));
        const std::size_t index = static_cast<std::size_t>(
            std::clamp<long long>(k, 0, static_cast<long long>(frames) - 1));
        file = shared->state_at(shared->frame_time(index));
    };
    return animation;
}

} // namespace df::viewer
