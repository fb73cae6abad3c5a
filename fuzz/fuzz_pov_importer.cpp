// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the POV-Ray reader (importer/pov_parser.h), the conversion of every
// material item it declares (importer/pov_to_specula.h) and of its scene items
// (importer/pov_scene_to_specula.h), whose result Specula's scene reader then loads, on
// arbitrary text. Includes resolve
// beside a file that does not exist and on no search path, so only absolute names reach the
// file system, and only regular files are read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_outcome.h"
#include "importer/pov_parser.h"
#include "importer/pov_scene_to_specula.h"
#include "importer/pov_to_specula.h"
#include "sceneio/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    specula::fuzz::run_expecting_input_errors_only([&] {
        specula::pov::Parser p;
        p.parse_text(text, "/nonexistent/fuzz.inc");
        for (const specula::pov::Declared& d : p.declared())
            if (specula::pov::is_material_item(p.globals().at(d.name)))
                (void)specula::pov::to_specula(d.name, p.globals().at(d.name));
        if (p.scene().any()) {
            const nlohmann::json j = specula::pov::scene_to_specula(p.scene(), {});
            (void)specula::load_scene_text(j.dump(), "fuzz.json");
        }
    });
    return 0;
}
