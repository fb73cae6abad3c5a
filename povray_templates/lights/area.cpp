// SPDX-License-Identifier: Apache-2.0
// The `area` light's POV-Ray side: a positional light's, and `jitter`.
#include "translator/light_sdl.h"
#include "translator/pov_derive.h"

namespace specula {
namespace {

void area(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    pov_positional_light(p, ctx, a);
    // POV-Ray's jitter is unseeded (docs/povray-semantics.md 3.1): its `seed` has no
    // SDL form.
    a.erase("seed");
    a["jitter"] = p.flag("jitter") ? "\n  jitter" : "";
}

}  // namespace

SPECULA_POV_DERIVE(Light, "area", area);

}  // namespace specula
