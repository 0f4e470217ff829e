// The SDL shell with the dummy video driver: the frames the window presents (read back from
// the renderer) are the headless frames; without a video driver it says so and fails.
#include <df/viewer/controller.hpp>
#include <df/viewer/demo.hpp>
#include <df/viewer/run.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>

using namespace df::viewer;

namespace {

// SDL reads SDL_VIDEODRIVER when the video subsystem starts; set it for one test only.
class VideoDriver {
public:
    explicit VideoDriver(const char* name) {
        if (const char* old = std::getenv("SDL_VIDEODRIVER")) {
            old_ = old;
            had_ = true;
        }
        setenv("SDL_VIDEODRIVER", name, 1);
    }
    VideoDriver(const VideoDriver&) = delete;
    VideoDriver& operator=(const VideoDriver&) = delete;
    ~VideoDriver() {
        if (had_) {
            setenv("SDL_VIDEODRIVER", old_.c_str(), 1);
        } else {
            unsetenv("SDL_VIDEODRIVER");
        }
    }

private:
    std::string old_;
    bool had_ = false;
};

} // namespace

TEST_CASE("With the dummy video driver the window presents exactly the headless frames",
          "[viewer][window]") {
    VideoDriver driver("dummy");
    std::map<std::int64_t, df::Framebuffer> presented;
    RunOptions options;
    options.frames = 6;
    options.program_name = "viewer_tests";
    options.on_present = [&](std::int64_t frame, const df::Framebuffer& shown) {
        presented.insert_or_assign(frame, shown);
    };
    Controller window(make_demo());
    REQUIRE(run_window(window, options) == 0);
    REQUIRE(presented.size() >= 2); // the demo moves, so frames were played, not one repeated
    Controller headless(make_demo());
    for (const auto& [frame, shown] : presented) {
        CAPTURE(frame);
        headless.seek(frame);
        CHECK(shown == headless.draw());
    }
}

TEST_CASE("With overlays up, the window and headless still agree", "[viewer][window]") {
    VideoDriver driver("dummy");
    Animation demo = make_demo();
    demo.overlays.table = true;
    demo.overlays.help = true;
    std::map<std::int64_t, df::Framebuffer> presented;
    RunOptions options;
    options.frames = 2;
    options.on_present = [&](std::int64_t frame, const df::Framebuffer& shown) {
        presented.insert_or_assign(frame, shown);
    };
    Controller window(demo);
    REQUIRE(run_window(window, options) == 0);
    REQUIRE_FALSE(presented.empty());
    Controller headless(demo);
    for (const auto& [frame, shown] : presented) {
        CAPTURE(frame);
        headless.seek(frame);
        CHECK(shown == headless.draw());
    }
}

TEST_CASE("Without a usable video driver run_window fails with exit_no_display",
          "[viewer][window]") {
    VideoDriver driver("no-such-driver");
    Controller c(make_demo());
    RunOptions options;
    options.program_name = "viewer_tests";
    CHECK(run_window(c, options) == exit_no_display);
}
