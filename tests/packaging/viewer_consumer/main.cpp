// Uses the installed viewer: a spinning square as an animation, run with the flags every
// example takes (the test runs it with --headless --frames 3 -o DIR).
#include <df/viewer/run.hpp>

int main(int argc, char** argv) {
    df::viewer::Animation animation;
    animation.title = "consumer";
    animation.view.width = 64;
    animation.view.height = 64;
    animation.file.create_segment(1);
    animation.file.rect({-10, -10}, {10, 10});
    animation.file.close_segment();
    animation.duration = 1.0;
    animation.update = [](df::DisplayFile& file, double t) {
        file.set_transform(1, df::Transform2D::translate(32, 32) * df::Transform2D::rotate(t * 90));
    };
    return df::viewer::run(argc, argv, std::move(animation), "A consumer of the installed viewer.");
}
