// SPDX-License-Identifier: Apache-2.0
// The `cells` pattern's POV-Ray side: the built-in cells with POV-Ray's turbulence and
// no noise generator (it reads no Noise), frequency, phase and wave.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void cells(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    pov_builtin_pattern_block("cells", "", p, false, a);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "cells", cells);

}  // namespace specula
