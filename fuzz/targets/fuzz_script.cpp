// libFuzzer entry point of the .dfs script target (df::fuzz::fuzz_script).
#include "harness.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    df::fuzz::fuzz_script({data, size});
    return 0;
}
