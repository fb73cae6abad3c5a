// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the translator, on every scene the loader accepts from arbitrary bytes
// (load, then export to SDL). The export may refuse a scene POV-Ray cannot express with an
// InputError; it must never crash or throw anything else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_outcome.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    specula::fuzz::run_expecting_input_errors_only([&] {
        const specula::Scene scene = specula::load_scene_text(text, "fuzz.json");
        // export_povray_to only plans texture bakes into the folder; it writes nothing.
        (void)specula::export_povray_to(scene, "fuzz-export");
    });
    return 0;
}
