// A windmill: geometry built once, animated by its segments' attributes (retained mode).
#include <df/viewer.hpp>

#include <array>

int main(int argc, char** argv) {
    using df::Point;
    using df::Transform2D;
    using df::viewer::Ease;

    df::viewer::Animation animation;
    animation.title = "windmill";
    animation.view.width = 400;
    animation.view.height = 300;
    animation.fps = 30;
    animation.duration = 4.0; // seconds; playback loops

    df::DisplayFile& file = animation.file;
    file.create_segment(1); // the tower, never changed
    file.set_fill(df::FillStyle::Solid, df::colors::brown);
    const std::array<Point, 4> tower{{{180, 0}, {220, 0}, {210, 180}, {190, 180}}};
    file.polygon(tower);
    file.close_segment();

    file.create_segment(2); // the sails, turned about the hub by their transformation
    file.set_fill(df::FillStyle::Solid, df::colors::white);
    file.bar({196, 180}, {204, 280});
    file.bar({200, 176}, {300, 184});
    file.bar({196, 80}, {204, 180});
    file.bar({100, 176}, {200, 184});
    file.close_segment();
    file.set_detectability(2, df::Detectability::Detectable); // a click picks it

    file.create_segment(3); // a lamp that blinks
    file.set_fill(df::FillStyle::Solid, df::colors::yellow);
    file.fill_circle({200, 150}, 6);
    file.close_segment();

    // A keyframe track: the sails speed up and slow down again (ease in-out), one turn a loop.
    const auto angle = df::viewer::Track<double>{}.key(0.0, 0.0).key(4.0, -360.0, Ease::InOut);

    animation.update = [angle](df::DisplayFile& f, double t) {
        f.set_transform(2, Transform2D::rotate_about(angle.at(t), {200, 180}));
        f.set_visibility(3, static_cast<int>(t * 2) % 2 == 0 ? df::Visibility::Visible
                                                             : df::Visibility::Invisible);
    };

    // A window, or PNG frames with --headless --frames N -o DIR; --help lists the controls.
    return df::viewer::run(argc, argv, std::move(animation), "A windmill.");
}
