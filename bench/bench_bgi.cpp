// The BGI front end's immediate mode: a student's own Bresenham drawing a million pixels with
// putpixel (the issue asks for well under a second), BGI line() calls, and a student's own
// flood fill that reads every pixel back with getpixel. Headless, 640x480 (DETECT).
#include <benchmark/benchmark.h>

#include <graphics.h>

#include <cstdlib>
#include <utility>

namespace {

void open_headless() {
    setenv("DFBGI_HEADLESS", "1", 1);
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
}

// The lab manuals' integer Bresenham, all octants, plotting with putpixel.
long student_bresenham(int x0, int y0, int x1, int y1, int color) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    long plotted = 0;
    while (true) {
        putpixel(x0, y0, color);
        ++plotted;
        if (x0 == x1 && y0 == y1) {
            return plotted;
        }
        const int e2 = 2 * error;
        if (e2 >= dy) {
            error += dy;
            x0 += sx;
        }
        if (e2 <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

// A million pixels: lines across the screen (fans from the corners), then one getpixel so
// that everything is drawn on the page.
void BM_MillionPutpixelBresenham(benchmark::State& state) {
    open_headless();
    for (auto _ : state) {
        cleardevice();
        long plotted = 0;
        int i = 0;
        while (plotted < 1'000'000) {
            const int x = (i * 37) % 640;
            const int y = (i * 53) % 480;
            plotted += student_bresenham(0, (i * 7) % 480, x, y, 1 + i % 15);
            ++i;
        }
        benchmark::DoNotOptimize(getpixel(1, 1));
        state.counters["pixels"] = static_cast<double>(plotted);
    }
}
BENCHMARK(BM_MillionPutpixelBresenham)->Unit(benchmark::kMillisecond);

// 10,000 BGI lines (the library's own Bresenham through the display file).
void BM_TenThousandLines(benchmark::State& state) {
    open_headless();
    for (auto _ : state) {
        cleardevice();
        for (int i = 0; i < 10'000; ++i) {
            setcolor(1 + i % 15);
            line((i * 37) % 640, (i * 11) % 480, (i * 53) % 640, (i * 29) % 480);
        }
        benchmark::DoNotOptimize(getpixel(1, 1));
    }
}
BENCHMARK(BM_TenThousandLines)->Unit(benchmark::kMillisecond);

// A student's flood fill: a scan over a 200x200 box alternating getpixel and putpixel, so
// every read waits for the write before it to be drawn.
void BM_GetpixelPutpixelFill(benchmark::State& state) {
    open_headless();
    for (auto _ : state) {
        cleardevice();
        rectangle(10, 10, 210, 210);
        for (int y = 11; y < 210; ++y) {
            for (int x = 11; x < 210; ++x) {
                if (getpixel(x, y) == BLACK) {
                    putpixel(x, y, RED);
                }
            }
        }
    }
}
BENCHMARK(BM_GetpixelPutpixelFill)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
