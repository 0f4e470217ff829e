// Tests of the golden-image harness itself, through compare_golden in a scratch directory:
// a missing golden fails unless updating, a mismatch writes the actual and diff images.
#include "golden.hpp"

#include <df/png.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using df::Framebuffer;
using df::test::compare_golden;
using df::test::GoldenPaths;
using df::test::GoldenStatus;
using df::test::GoldenTolerance;
using df::test::UpdateGolden;

namespace {

// A fresh pair of golden and output directories for one test.
GoldenPaths scratch_paths(const std::string& test) {
    const auto root = std::filesystem::path(DF_BINARY_DIR) / "golden-test-scratch" / test;
    std::filesystem::remove_all(root);
    return {root / "golden", root / "out"};
}

Framebuffer checkerboard(int width, int height) {
    Framebuffer framebuffer(width, height);
    for (int r = 0; r < height; ++r) {
        for (int x = 0; x < width; ++x) {
            framebuffer.view().at(x, r) = (x + r) % 2 == 0 ? 0xFF336699u : 0x80FFFFFFu;
        }
    }
    return framebuffer;
}

const std::string regenerate = "UPDATE_GOLDEN=1 ctest -R example";

} // namespace

TEST_CASE("A missing golden fails without UPDATE_GOLDEN and says how to create it", "[golden]") {
    const GoldenPaths paths = scratch_paths("missing");
    const Framebuffer image = checkerboard(4, 3);
    const auto result =
        compare_golden("area/scene", image, paths, UpdateGolden::No, {}, regenerate);
    CHECK(result.status == GoldenStatus::Missing);
    CHECK_FALSE(result.passed());
    CHECK_THAT(result.message, Catch::Contains("missing") && Catch::Contains(regenerate));
    CHECK_FALSE(std::filesystem::exists(paths.golden_dir / "area/scene.png"));
    // The actual image is written so that it can be looked at before creating the golden.
    CHECK(df::read_png((paths.output_dir / "area/scene.actual.png").string()) == image);
}

TEST_CASE("With UPDATE_GOLDEN a missing golden is created, and then matches", "[golden]") {
    const GoldenPaths paths = scratch_paths("create");
    const Framebuffer image = checkerboard(5, 5);
    const auto created = compare_golden("scene", image, paths, UpdateGolden::Yes, {}, regenerate);
    CHECK(created.status == GoldenStatus::Created);
    CHECK(created.passed());
    CHECK(df::read_png((paths.golden_dir / "scene.png").string()) == image);
    const auto again = compare_golden("scene", image, paths, UpdateGolden::No, {}, regenerate);
    CHECK(again.status == GoldenStatus::Match);
    CHECK(again.passed());
    CHECK(again.differing_pixels == 0);
}

TEST_CASE("A mismatch fails with the count, the first pixel, and writes actual and diff images",
          "[golden]") {
    const GoldenPaths paths = scratch_paths("mismatch");
    const Framebuffer expected = checkerboard(6, 4);
    REQUIRE(compare_golden("scene", expected, paths, UpdateGolden::Yes, {}, regenerate).passed());
    Framebuffer actual = expected;
    actual.view().at(2, 1) = 0xFF000000u;
    actual.view().at(5, 3) = 0xFF000001u;
    const auto result = compare_golden("scene", actual, paths, UpdateGolden::No, {}, regenerate);
    CHECK(result.status == GoldenStatus::Mismatch);
    CHECK_FALSE(result.passed());
    CHECK(result.differing_pixels == 2);
    CHECK_THAT(result.message,
               Catch::Contains("2 of 24 pixels") &&
                   Catch::Contains("x=2, row 1 from the top (device y=2): expected 0x80FFFFFF, "
                                   "actual 0xFF000000") &&
                   Catch::Contains(regenerate));
    CHECK(df::read_png((paths.output_dir / "scene.actual.png").string()) == actual);
    const Framebuffer diff = df::read_png((paths.output_dir / "scene.diff.png").string());
    REQUIRE(diff.width() == 6);
    REQUIRE(diff.height() == 4);
    CHECK(diff.at(2, 1) == 0xFFFF0000u);
    CHECK(diff.at(5, 3) == 0xFFFF0000u);
    CHECK(diff.at(0, 0) == 0xFF112233u); // 0x336699 dimmed to a third, opaque
    CHECK(diff.at(1, 0) == 0xFF555555u); // 0xFFFFFF
    // The golden itself is left alone.
    CHECK(df::read_png((paths.golden_dir / "scene.png").string()) == expected);
}

TEST_CASE("A size mismatch fails and marks the pixels outside the overlap", "[golden]") {
    const GoldenPaths paths = scratch_paths("size");
    REQUIRE(compare_golden("scene", checkerboard(4, 4), paths, UpdateGolden::Yes, {}, regenerate)
                .passed());
    const auto result =
        compare_golden("scene", checkerboard(5, 4), paths, UpdateGolden::No, {}, regenerate);
    CHECK(result.status == GoldenStatus::Mismatch);
    CHECK(result.differing_pixels == 4);
    CHECK_THAT(result.message, Catch::Contains("size: expected 4x4, actual 5x4"));
    const Framebuffer diff = df::read_png((paths.output_dir / "scene.diff.png").string());
    CHECK(diff.width() == 5);
    CHECK(diff.at(4, 2) == 0xFFFF0000u);
}

TEST_CASE("With UPDATE_GOLDEN a differing golden is rewritten", "[golden]") {
    const GoldenPaths paths = scratch_paths("update");
    REQUIRE(compare_golden("scene", checkerboard(3, 3), paths, UpdateGolden::Yes, {}, regenerate)
                .passed());
    Framebuffer changed = checkerboard(3, 3);
    changed.clear(df::colors::red);
    const auto result = compare_golden("scene", changed, paths, UpdateGolden::Yes, {}, regenerate);
    CHECK(result.status == GoldenStatus::Updated);
    CHECK(result.passed());
    CHECK(df::read_png((paths.golden_dir / "scene.png").string()) == changed);
}

TEST_CASE("A tolerance passes small differences only with a reason", "[golden]") {
    const GoldenPaths paths = scratch_paths("tolerance");
    const Framebuffer expected = checkerboard(4, 4);
    REQUIRE(compare_golden("scene", expected, paths, UpdateGolden::Yes, {}, regenerate).passed());
    Framebuffer actual = expected;
    actual.view().at(0, 0) = 0xFF33669Au; // blue off by 1
    actual.view().at(3, 3) = 0xFF000000u; // way off
    CHECK(compare_golden("scene", actual, paths, UpdateGolden::No, {1, 1, "test"}, regenerate)
              .passed());
    CHECK_FALSE(compare_golden("scene", actual, paths, UpdateGolden::No, {1, 0, "test"}, regenerate)
                    .passed());
    CHECK_FALSE(compare_golden("scene", actual, paths, UpdateGolden::No, {0, 1, "test"}, regenerate)
                    .passed());
    const auto unexplained =
        compare_golden("scene", actual, paths, UpdateGolden::No, {255, 100, ""}, regenerate);
    CHECK(unexplained.status == GoldenStatus::Unusable);
    CHECK_THAT(unexplained.message, Catch::Contains("needs a reason"));
}

TEST_CASE("An unreadable golden fails, and names escaping the golden directory are refused",
          "[golden]") {
    const GoldenPaths paths = scratch_paths("unreadable");
    std::filesystem::create_directories(paths.golden_dir);
    {
        std::ofstream junk(paths.golden_dir / "scene.png");
        junk << "not a png";
    }
    const auto result =
        compare_golden("scene", checkerboard(2, 2), paths, UpdateGolden::No, {}, regenerate);
    CHECK(result.status == GoldenStatus::Unusable);
    CHECK_THAT(result.message, Catch::Contains("unreadable") && Catch::Contains("not a PNG"));
    for (const std::string name : {"", "../x", "/abs", "a/../b", "a//b", "a b", "x/"}) {
        CAPTURE(name);
        CHECK(compare_golden(name, checkerboard(2, 2), paths, UpdateGolden::Yes, {}, regenerate)
                  .status == GoldenStatus::Unusable);
    }
}
