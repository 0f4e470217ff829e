// The WinBGIm extensions added to complete the API: BMP (and PNG) image files, mouse handlers
// and the mouse queue status, refreshing on and off, the stream overloads, the error box.
#include "bgi_checks.hpp"
#include "bmp.hpp"

#include <df/png.hpp>

#include <catch2/catch.hpp>
#include <splitmix64.hpp>

#include <climits>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

using bgi_test::art;

namespace {

std::string scratch_path(const std::string& name) {
    return std::string(DF_BINARY_DIR) + "/tests/bgi_winbgim_" + name;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

void le16(std::vector<std::uint8_t>& b, std::uint32_t v) {
    b.push_back(static_cast<std::uint8_t>(v & 0xFF));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void le32(std::vector<std::uint8_t>& b, std::uint32_t v) {
    le16(b, v & 0xFFFF);
    le16(b, v >> 16);
}

// A BMP file header and BITMAPINFOHEADER, by hand, for the reader's tests.
std::vector<std::uint8_t> bmp_header(std::int32_t width, std::int32_t height, std::uint32_t bits,
                                     std::uint32_t compression, std::uint32_t table_entries,
                                     std::uint32_t pixels_at) {
    std::vector<std::uint8_t> b{'B', 'M'};
    le32(b, 0);
    le32(b, 0);
    le32(b, pixels_at);
    le32(b, 40);
    le32(b, static_cast<std::uint32_t>(width));
    le32(b, static_cast<std::uint32_t>(height));
    le16(b, 1);
    le16(b, bits);
    le32(b, compression);
    le32(b, 0);
    le32(b, 0);
    le32(b, 0);
    le32(b, table_entries);
    le32(b, 0);
    return b;
}

int clicks_seen = 0;
int last_click_x = -1, last_click_y = -1;
void count_click(int x, int y) {
    ++clicks_seen;
    last_click_x = x;
    last_click_y = y;
    putpixel(x, y, LIGHTRED); // a handler may draw
}

} // namespace

TEST_CASE("BMP: a 24-bit file written and read back gives the same pixels, any size") {
    const std::uint64_t seed = 0x5EED0B0Bu;
    for (int round = 0; round < 20; ++round) {
        CAPTURE(seed, round);
        df_test::SplitMix64 generator{seed + static_cast<std::uint64_t>(round)};
        const int w = 1 + static_cast<int>(generator.next() % 13);
        const int h = 1 + static_cast<int>(generator.next() % 7);
        df::Framebuffer picture(w, h);
        for (int r = 0; r < h; ++r) {
            for (int x = 0; x < w; ++x) {
                picture.data()[r * picture.stride() + x] =
                    0xFF000000u | static_cast<std::uint32_t>(generator.next() & 0xFFFFFFu);
            }
        }
        const auto bytes = df::bgi::encode_bmp(picture);
        CHECK(bytes.size() == 54 + static_cast<std::size_t>((w * 3 + 3) / 4 * 4 * h));
        std::string why;
        const auto back = df::bgi::decode_bmp(bytes, why);
        REQUIRE(back);
        CHECK(*back == picture);
        // Every shorter prefix is refused, never read past its end.
        for (std::size_t n = 0; n < bytes.size(); n += 7) {
            CHECK_FALSE(df::bgi::decode_bmp(std::span(bytes.data(), n), why));
        }
    }
}

TEST_CASE("BMP: 1-, 4- and 8-bit colour tables, top-down rows and 32-bit bit fields are read") {
    std::string why;
    {
        // 3 x 2, 1 bit: bottom row 1 0 1, top row 0 1 1; table black, white.
        auto b = bmp_header(3, 2, 1, 0, 2, 62);
        le32(b, 0x000000);
        le32(b, 0xFFFFFF);
        for (std::uint8_t row : {0b10100000, 0b01100000}) {
            b.insert(b.end(), {row, 0, 0, 0});
        }
        const auto p = df::bgi::decode_bmp(b, why);
        REQUIRE(p);
        CHECK(p->at(0, 1) == 0xFFFFFFFFu);
        CHECK(p->at(1, 1) == 0xFF000000u);
        CHECK(p->at(0, 0) == 0xFF000000u);
        CHECK(p->at(2, 0) == 0xFFFFFFFFu);
    }
    {
        // 2 x 2, 4 bits, top-down (negative height): indices 1 2 / 2 1.
        auto b = bmp_header(2, -2, 4, 0, 3, 54 + 12);
        le32(b, 0x000000);
        le32(b, 0xFF0000);
        le32(b, 0x0000FF);
        b.insert(b.end(), {0x12, 0, 0, 0, 0x21, 0, 0, 0});
        const auto p = df::bgi::decode_bmp(b, why);
        REQUIRE(p);
        CHECK(p->at(0, 0) == 0xFFFF0000u);
        CHECK(p->at(1, 0) == 0xFF0000FFu);
        CHECK(p->at(0, 1) == 0xFF0000FFu);
    }
    {
        // 1 x 1, 8 bits, index 200 of a full table.
        auto b = bmp_header(1, 1, 8, 0, 0, 54 + 1024);
        for (std::uint32_t i = 0; i < 256; ++i) {
            le32(b, i * 0x010101u);
        }
        b.insert(b.end(), {200, 0, 0, 0});
        const auto p = df::bgi::decode_bmp(b, why);
        REQUIRE(p);
        CHECK(p->at(0, 0) == 0xFFC8C8C8u);
    }
    {
        // 1 x 1, 32 bits, BI_BITFIELDS with the BGRA masks after the header.
        auto b = bmp_header(1, 1, 32, 3, 0, 66);
        le32(b, 0x00FF0000u);
        le32(b, 0x0000FF00u);
        le32(b, 0x000000FFu);
        b.insert(b.end(), {0x30, 0x20, 0x10, 0x00});
        const auto p = df::bgi::decode_bmp(b, why);
        REQUIRE(p);
        CHECK(p->at(0, 0) == 0xFF102030u);
    }
    CHECK_FALSE(df::bgi::decode_bmp(bmp_header(1, 1, 8, 1, 0, 54), why)); // RLE8
    CHECK(why.find("compressed") != std::string::npos);
    CHECK_FALSE(df::bgi::decode_bmp(bmp_header(100000, 1, 24, 0, 0, 54), why));
    CHECK_FALSE(df::bgi::decode_bmp(bmp_header(1, 1, 16, 0, 0, 54), why));
    CHECK_FALSE(df::bgi::decode_bmp(std::vector<std::uint8_t>{'P', 'K'}, why));
}

TEST_CASE("writeimagefile and readimagefile: a BMP round trip keeps the colour indices") {
    bgi_test::open_graphics();
    setfillstyle(SOLID_FILL, RED);
    bar(1, 1, 3, 2);
    putpixel(2, 1, YELLOW);
    putpixel(4, 3, COLOR(10, 20, 30));
    const std::string picture = art(0, 0, 4, 3);
    const std::string path = scratch_path("round_trip.bmp");
    writeimagefile(path.c_str(), 0, 0, 4, 3);
    CHECK(graphresult() == grOk);
    const auto bytes = file_bytes(path);
    REQUIRE(bytes.size() == 54 + 16 * 4);
    CHECK(bytes[0] == 'B');
    cleardevice();
    readimagefile(path.c_str(), 10, 10);
    CHECK(art(10, 10, 14, 13) == picture);
    CHECK(getpixel(12, 11) == YELLOW);
    CHECK(getpixel(14, 13) == static_cast<unsigned>(COLOR(10, 20, 30)));
    // Scaled into a rectangle twice the size: each pixel becomes 2 x 2.
    readimagefile(path.c_str(), 100, 100, 109, 107);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 10; ++x) {
            CAPTURE(x, y);
            CHECK(getpixel(100 + x, 100 + y) == getpixel(10 + x / 2, 10 + y / 2));
        }
    }
    // Viewport-relative, and clipped to the viewport.
    setviewport(200, 200, 201, 300, 1);
    readimagefile(path.c_str(), 0, 0);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    CHECK(art(200, 201, 203, 201) == ".4..\n"); // columns 202, 203 are clipped
}

TEST_CASE("writeimagefile: the whole screen by default, the visual page, PNG by the name") {
    bgi_test::open_graphics();
    setcolor(GREEN);
    line(0, 0, 639, 479);
    const std::string bmp = scratch_path("whole.bmp");
    writeimagefile(bmp.c_str());
    std::string why;
    const auto whole = df::bgi::decode_bmp(file_bytes(bmp), why);
    REQUIRE(whole);
    CHECK(whole->width() == 640);
    CHECK(whole->height() == 480);
    CHECK(whole->at(639, 479) == 0xFF00AA00u); // GREEN as it shows
    setactivepage(1);
    const std::string png = scratch_path("visual.png");
    writeimagefile(png.c_str(), 0, 0, INT_MAX, INT_MAX, 0);
    const df::Framebuffer visual = df::read_png(png);
    CHECK(visual == *whole);
    writeimagefile(png.c_str(), 0, 0, INT_MAX, INT_MAX, 1); // the empty active page
    CHECK(df::read_png(png).at(639, 479) == 0xFF000000u);
    writeimagefile(nullptr);
    CHECK(graphresult() == grError);
}

TEST_CASE("readimagefile: a missing or unreadable file is an error and draws nothing") {
    bgi_test::open_graphics();
    readimagefile(scratch_path("no_such_file.bmp").c_str());
    CHECK(graphresult() == grFileNotFound);
    const std::string junk = scratch_path("junk.bmp");
    put_bytes(junk, {'B', 'M', 1, 2, 3});
    readimagefile(junk.c_str());
    CHECK(graphresult() == grError);
    CHECK(getpixel(0, 0) == BLACK);
    printimage(); // no printer: accepted, prints nothing
}

TEST_CASE("registermousehandler: the handler sees each scripted click, one click a delay") {
    bgi_test::open_graphics();
    df::bgi::state().input.clear_unhandled();
    clicks_seen = 0;
    registermousehandler(WM_LBUTTONDOWN, count_click);
    df::bgi::state().input.push_click({10, 20, df::bgi::Button::Left});
    df::bgi::state().input.push_click({30, 40, df::bgi::Button::Left});
    df::bgi::state().input.push_click({50, 60, df::bgi::Button::Right});
    delay(10);
    CHECK(clicks_seen == 1);
    CHECK(last_click_x == 10);
    CHECK(last_click_y == 20);
    CHECK(mousex() == 30); // mousex pumps: the second click's turn
    CHECK(clicks_seen == 2);
    delay(10);
    CHECK(clicks_seen == 2); // a right click: no handler for it
    CHECK(getpixel(30, 40) == LIGHTRED);
    // The clicks are queued as well (WinBGIm does both) unless the kind is not queued.
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 1);
    setmousequeuestatus(WM_LBUTTONDOWN, 0);
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 0);
    df::bgi::state().input.push_click({70, 80, df::bgi::Button::Left});
    delay(10);
    CHECK(clicks_seen == 3);
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 0);
    CHECK(ismouseclick(WM_LBUTTONUP) == 1);
    setmousequeuestatus(WM_LBUTTONDOWN, 1);
    registermousehandler(WM_LBUTTONDOWN, nullptr);
    df::bgi::state().input.push_click({90, 90, df::bgi::Button::Left});
    delay(10);
    CHECK(clicks_seen == 3);
    CHECK(ismouseclick(WM_LBUTTONDOWN) == 1);
    clearmouseclick(WM_LBUTTONDOWN);
    clearmouseclick(WM_LBUTTONUP);
    clearmouseclick(WM_RBUTTONDOWN);
    clearmouseclick(WM_RBUTTONUP);
    df::bgi::state().input.clear_unhandled();
}

TEST_CASE("setrefreshingbgi(0): delay no longer presents; refreshallbgi does") {
    bgi_test::open_graphics();
    df::bgi::State& s = df::bgi::state();
    putpixel(1, 1, WHITE);
    std::uint64_t frames = s.frames_presented();
    delay(5);
    CHECK(s.frames_presented() == frames + 1);
    CHECK(getrefreshingbgi() == 1);
    setrefreshingbgi(0);
    CHECK(getrefreshingbgi() == 0);
    frames = s.frames_presented();
    const unsigned long clock = dfbgi_now_ms();
    putpixel(2, 1, WHITE);
    delay(5);
    kbhit();
    CHECK(s.frames_presented() == frames);
    CHECK(dfbgi_now_ms() >= clock + 5); // the clock still moves
    refreshallbgi();
    CHECK(s.frames_presented() == frames + 1);
    putpixel(3, 1, WHITE);
    refreshbgi(0, 0, 10, 10);
    CHECK(s.frames_presented() == frames + 2);
    setrefreshingbgi(1);
    CHECK(isresizeevent() == 0);
    clearresizeevent();
    showerrorbox("showerrorbox writes this line on stderr");
}

TEST_CASE("outstream and outstreamxy take another stream than bgiout") {
    bgi_test::open_graphics();
    std::ostringstream mine;
    mine << "abc";
    outstreamxy(0, 0, mine);
    CHECK(mine.str().empty());
    moveto(0, 20);
    mine << "de";
    outstream(mine);
    CHECK(getx() == 16);
    bool inked = false;
    for (int x = 0; x < 24; ++x) {
        for (int y = 0; y < 28; ++y) {
            inked = inked || getpixel(x, y) != 0;
        }
    }
    CHECK(inked);
}
