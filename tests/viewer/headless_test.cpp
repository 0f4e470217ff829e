// Headless playback: write_frames writes what draw() shows; the demo animates.
#include <df/viewer/controller.hpp>
#include <df/viewer/demo.hpp>
#include <df/viewer/run.hpp>

#include <df/png.hpp>

#include <catch2/catch.hpp>

#include <filesystem>

using namespace df::viewer;

TEST_CASE("Headless frames are the pictures draw() shows for the same frames",
          "[viewer][headless]") {
    namespace fs = std::filesystem;
    const fs::path directory = fs::path(DF_BINARY_DIR) / "viewer_test_headless";
    fs::remove_all(directory);
    Controller writer(make_demo());
    const auto paths = write_frames(writer, 4, directory.string());
    REQUIRE(paths.size() == 4);
    CHECK(fs::path(paths[3]).filename() == "frame_0003.png");
    Controller shower(make_demo());
    for (std::int64_t k = 3; k >= 0; --k) { // backwards: update depends on t alone
        CAPTURE(k);
        shower.seek(k);
        CHECK(df::read_png(paths[static_cast<std::size_t>(k)]) == shower.draw());
    }
}

TEST_CASE("The thread count changes no pixel of a frame", "[viewer][headless]") {
    Controller one(make_demo(), df::RenderOptions{1, df::Incremental::On});
    Controller two(make_demo(), df::RenderOptions{2, df::Incremental::On});
    for (std::int64_t k = 0; k < 6; ++k) {
        CAPTURE(k);
        one.seek(k);
        two.seek(k);
        CHECK(one.draw() == two.draw());
        if (k == 0) { // the first frame is a full redraw, in bands on the two threads
            CHECK(two.render_stats().full);
            CHECK(two.render_stats().threads == 2);
        }
    }
}

TEST_CASE("The demo moves: consecutive frames differ, and it loops after 8 s",
          "[viewer][headless]") {
    Controller c(make_demo());
    REQUIRE(c.loop_frames() == 240);
    c.seek(0);
    const df::Framebuffer first = c.draw();
    c.seek(1);
    const df::Framebuffer second = c.draw();
    CHECK_FALSE(first == second);
    c.seek(240);
    CHECK(c.frame_index() == 0);
    CHECK(c.draw() == first);
}

TEST_CASE("The demo's segments do what its legend says", "[viewer][headless]") {
    Controller c(make_demo());
    const df::DisplayFile& file = c.file();
    for (df::SegmentName name = 1; name <= 9; ++name) {
        CAPTURE(name);
        CHECK(file.contains(name));
    }
    CHECK_FALSE(file.contains(99)); // the spare is renamed into place every frame
    auto priority = [&](df::SegmentName n) {
        return file.segment(n)->attributes.priority;
    };
    auto visible = [&](df::SegmentName n) {
        return file.segment(n)->attributes.visibility == df::Visibility::Visible;
    };
    c.seek(0);
    c.draw();
    CHECK(priority(5) > priority(6));
    CHECK(visible(7));
    const df::Transform2D blades_at_0 = file.segment(4)->attributes.transform;
    c.seek(75); // 2.5 s
    c.draw();
    CHECK(priority(6) > priority(5));
    CHECK_FALSE(visible(7));
    CHECK_FALSE(file.segment(4)->attributes.transform == blades_at_0);
}
