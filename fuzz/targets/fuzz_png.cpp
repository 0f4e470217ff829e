// libFuzzer entry point of the PNG reader target (df::fuzz::fuzz_png).
#include "harness.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    df::fuzz::fuzz_png({data, size});
    return 0;
}
