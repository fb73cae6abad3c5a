// SPDX-License-Identifier: Apache-2.0
// What POV-Ray's light sources share in the export: `shadowless`, and attenuation written as
// POV-Ray's fade plus a colour scale (conventions.h: pov_fade).
#pragma once

#include "translator/pov_impl.h"

namespace specula {

/// {{shadowless}} from the `shadows` flag, which it spends.
void pov_shadowless(const ParamSet& p, TemplateArgs& a);

/// A point-like light's derivation: {{shadowless}}, its colour scaled and {{fade}}; InputError
/// naming ctx.where for an attenuation POV-Ray's fade cannot express.
void pov_positional_light(const ParamSet& p, const PovContext& ctx, TemplateArgs& a);

}  // namespace specula
