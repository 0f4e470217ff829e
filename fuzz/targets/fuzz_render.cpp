// libFuzzer entry point of the interpreter target (df::fuzz::fuzz_render).
#include "harness.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    df::fuzz::fuzz_render({data, size});
    return 0;
}
