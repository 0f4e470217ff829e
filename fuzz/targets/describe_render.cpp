// describe_render FILE…: prints what each render fuzz input decodes to, then renders it once
// through the harness and prints how long that took (to read and reproduce a fuzzer finding).
#include "harness.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                              std::istreambuf_iterator<char>()};
        std::printf("== %s (%zu bytes)\n%s", argv[i], bytes.size(),
                    df::fuzz::describe(df::fuzz::decode_render_case(bytes)).c_str());
        const auto start = std::chrono::steady_clock::now();
        df::fuzz::fuzz_render(bytes);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        std::printf("fuzz_render took %.3f s\n", took.count());
    }
}
