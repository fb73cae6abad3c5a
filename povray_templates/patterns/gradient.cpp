// SPDX-License-Identifier: Apache-2.0
// The `gradient` pattern's POV-Ray side: its wave keyword.
#include "materials/mapping/wave.h"
#include "translator/pov_derive.h"

namespace specula {
namespace {

void gradient(const ParamSet& p, const PovContext&, TemplateArgs& a) {
    a["wave"] = pov_wave_keyword(Wave(p).shape);
}

}  // namespace

SPECULA_POV_DERIVE(Pattern, "gradient", gradient);

}  // namespace specula
