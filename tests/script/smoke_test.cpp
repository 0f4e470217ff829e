#include <catch2/catch.hpp>
#include <df/script.hpp>
TEST_CASE("smoke") {
    df::Scene s = df::load_scene("dfs 1\ncreate 1\nline 10 10\nclose\n", "t.dfs");
    CHECK(s.file.contains(1));
}
