// libFuzzer entry point: any bytes as a file handed to `phonglab compare` (an image or a ties file).
// A broken promise aborts, so libFuzzer keeps the input as a crash; ASan and UBSan report memory
// errors and undefined behaviour on the way.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "compare_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string problem = phonglab::fuzz::compare_inputs_problem({reinterpret_cast<const char*>(data), size}, false);
    if (!problem.empty()) {
        std::fprintf(stderr, "compare fuzzer: %s\n", problem.c_str());
        std::abort();
    }
    return 0;
}
