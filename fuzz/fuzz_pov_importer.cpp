// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the POV-Ray reader (importer/pov_parser.h) and the conversion of every
// material item it declares (importer/pov_to_specula.h), on arbitrary text. Includes resolve
// beside a file that does not exist and on no search path, so only absolute names reach the
// file system, and only regular files are read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_outcome.h"
#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    specula::fuzz::run_expecting_input_errors_only([&] {
        specula::pov::Parser p;
        p.parse_text(text, "/nonexistent/fuzz.inc");
        for (const specula::pov::Declared& d : p.declared())
            if (specula::pov::is_material_item(p.globals().at(d.name)))
                (void)specula::pov::to_specula(d.name, p.globals().at(d.name));
    });
    return 0;
}
