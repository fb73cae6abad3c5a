// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the JSON scene loader (sceneio/scene_json.h) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_outcome.h"
#include "sceneio/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    specula::fuzz::run_expecting_input_errors_only(
        [&] { (void)specula::load_scene_text(text, "fuzz.json"); });
    return 0;
}
