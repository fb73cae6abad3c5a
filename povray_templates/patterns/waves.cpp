// SPDX-License-Identifier: Apache-2.0
// The `waves` pattern's POV-Ray side: the built-in waves with POV-Ray's turbulence and
// no noise generator (it reads no Noise), frequency, phase and wave.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void waves(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    pov_builtin_pattern_block("waves", "", p, false, a);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "waves", waves);

}  // namespace specula
