// SPDX-License-Identifier: Apache-2.0
// The `mirror` term's POV-Ray side: `fresnel on` for the exact Fresnel mirror; Schlick's
// approximation has no POV-Ray form and is refused.
#include "imaging/error.h"
#include "translator/pov_derive.h"

namespace specula {
namespace {

void mirror(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    if (p.flag("schlick"))
        throw InputError(ctx.where +
                         "/schlick: Schlick's Fresnel approximation has no "
                         "POV-Ray equivalent (POV-Ray's fresnel is the exact formula); "
                         "use \"schlick\": false to export");
    a.erase("schlick");
    a["fresnel"] = p.flag("fresnel") ? " fresnel on" : "";
}

}  // namespace

SPECULA_POV_DERIVE(Term, "mirror", mirror);

}  // namespace specula
