// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the validation case-file reader (case.json, validation/suite.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_outcome.h"
#include "validation/suite.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    specula::fuzz::run_expecting_input_errors_only(
        [&] { (void)specula::parse_case(text, "fuzz/case.json", "fuzz"); });
    return 0;
}
