// dfview: plays a .dfs scene, or the built-in demo, in a window or headless into PNG frames.
#include "command_line.hpp"

#include <df/viewer/demo.hpp>
#include <df/viewer/run.hpp>
#include <df/viewer/scene.hpp>

#include <fmt/core.h>

#include <string>

int main(int argc, char** argv) {
    using namespace df::viewer;
    const std::string name = program_name(argc, argv, "dfview");
    CLI::App app{"dfview: plays a display-file scene (.dfs) in a window, or the built-in demo "
                 "when no scene is given; --headless writes the frames as PNG files instead.",
                 name};
    std::string scene;
    app.add_option("SCENE", scene, "a .dfs scene (none: the built-in demo)");
    RunFlags flags;
    add_run_flags(app, flags);
    Animation demo = make_demo();
    app.footer(controls_text(demo) +
               "\nExamples:\n  dfview                      play the demo\n"
               "  dfview --headless --frames 60 -o frames   write frames/frame_0000.png ...\n");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }
    if (scene.empty()) {
        return run(std::move(demo), flags.to_options(name));
    }
    try {
        Animation animation = animation_from_scene(df::load_scene_file(scene), "dfview: " + scene);
        return run(std::move(animation), flags.to_options(name));
    } catch (const df::ScriptError& error) {
        std::string text = error.what();
        if (!text.empty() && text.back() != '\n') {
            text += '\n';
        }
        fmt::print(stderr, "{}", text);
        return 1;
    }
}
