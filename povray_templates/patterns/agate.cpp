// SPDX-License-Identifier: Apache-2.0
// The `agate` pattern's POV-Ray side: POV-Ray's turbulence, whose octaves, omega and lambda
// agate reads even without a turbulence amount.
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void agate(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    pov_builtin_pattern_args(p, ctx, a);
    a["turbulence"] = pov_turbulence_modifiers(p, true);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "agate", agate);

}  // namespace specula
