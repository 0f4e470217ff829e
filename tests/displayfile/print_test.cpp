// The segment table printed like the seed's figure, and the instruction listing.
#include <df/display_file.hpp>
#include <df/names.hpp>
#include <df/print.hpp>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("The segment table prints one row per segment with the seed's columns") {
    df::DisplayFile file;
    file.create_segment(1);
    file.line({1, 1});
    file.close_segment();
    file.create_segment(2);
    file.set_transform(2, df::Transform2D::scale(2, 3).then(df::Transform2D::translate(5, 6)));
    const std::string table = df::format_segment_table(file);
    CHECK(table.find("Segment name  Segment start  Segment size  Visibility   Scale x   Scale y") ==
          0);
    CHECK(table.find("           1              0             1  ON                 1         1"
                     "         0         0         0         0  OFF        OFF") !=
          std::string::npos);
    CHECK(table.find("         2 *              1             0  ON                 2         3"
                     "         0         5         6") != std::string::npos);
    CHECK(table.find("0 (unnamed)") != std::string::npos);
    CHECK(table.find("free index: 1") != std::string::npos);
}

TEST_CASE("A sheared transformation is printed as its matrix") {
    df::DisplayFile file;
    file.create_segment(1);
    file.set_transform(1, df::Transform2D::shear(0.5, 0));
    CHECK(df::format_segment_table(file).find("matrix 1 0.5 0 0 1 0") != std::string::npos);
}

TEST_CASE("The listing shows index, opcode name and operands of each instruction") {
    df::DisplayFile file;
    file.point({0, 0});
    file.create_segment(4);
    file.set_color(df::colors::light_red);
    file.circle({10.5, -2}, 3);
    CHECK(df::format_listing(file, 4) == "segment 4 (start 1, size 2)\n"
                                         "       1  color        lightred\n"
                                         "       2  circle       10.5 -2 3\n");
}

TEST_CASE("Script words and colors read back what they print") {
    for (const auto& entry : df::bgi_palette) {
        CHECK(df::parse_color(df::color_name(entry.color)) == entry.color);
    }
    CHECK(df::color_name(df::Color{0xFF123456u}) == "#123456");
    CHECK(df::parse_color("#123456") == df::Color{0xFF123456u});
    CHECK(df::color_name(df::Color{0x80123456u}) == "#12345680");
    CHECK(df::parse_color("#12345680") == df::Color{0x80123456u});
    CHECK_FALSE(df::parse_color("#12345"));
    CHECK_FALSE(df::parse_color("purple"));
    CHECK(df::parse_fill_style(df::fill_style_name(df::FillStyle::CloseDot)) ==
          df::FillStyle::CloseDot);
    CHECK(df::parse_line_style("center") == df::LineStyle::Center);
    CHECK(df::format_number(0.1) == "0.1");
    CHECK(df::format_number(1e300) == "1e+300");
    CHECK(df::quote_text("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
}
