// SPDX-License-Identifier: Apache-2.0
// The `bumps` pattern's POV-Ray side: the built-in bumps with POV-Ray's turbulence and its
// noise generator, frequency, phase and wave.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void bumps(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    pov_builtin_pattern_block("bumps", "", p, true, a);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "bumps", bumps);

}  // namespace specula
