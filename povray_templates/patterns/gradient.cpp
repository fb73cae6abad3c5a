// SPDX-License-Identifier: Apache-2.0
// The `gradient` pattern's POV-Ray side: its wave keyword and POV-Ray's turbulence.
#include "materials/mapping/wave.h"
#include "translator/pov_derive.h"
#include "translator/procedural_sdl.h"

namespace specula {
namespace {

void gradient(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a["wave"] = pov_wave_keyword(Wave(p).shape);
    for (const ParamSpec& s : Turbulence::params())
        a.erase(s.name);
    a["turbulence"] = pov_turbulence_modifiers(p);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "gradient", gradient);

}  // namespace specula
