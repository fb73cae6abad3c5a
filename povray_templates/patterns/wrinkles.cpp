// SPDX-License-Identifier: Apache-2.0
// The `wrinkles` pattern's POV-Ray side: the built-in wrinkles with POV-Ray's turbulence and
// its noise generator, frequency, phase and wave.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void wrinkles(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    pov_builtin_pattern_block("wrinkles", "", p, true, a);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "wrinkles", wrinkles);

}  // namespace specula
