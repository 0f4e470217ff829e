// fuzz_failure: how every harness reports a broken property.
#include "harness.hpp"

#include <cstdio>
#include <cstdlib>

namespace df::fuzz {

void fuzz_failure(std::string_view what) {
    std::fprintf(stderr, "fuzz failure: %.*s\n", static_cast<int>(what.size()), what.data());
    std::abort();
}

} // namespace df::fuzz
