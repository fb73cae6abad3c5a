// SPDX-License-Identifier: Apache-2.0
// The `mirror` term's POV-Ray side: the reflection block's minimum, `fresnel on` for the exact
// Fresnel mirror, falloff, exponent and metallic where they are not POV-Ray's defaults;
// Schlick's approximation has no POV-Ray form and is refused.
#include "imaging/error.h"
#include "translator/pov_derive.h"
#include "translator/sdl.h"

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
    // Without kr_min POV-Ray's single-colour forms already mean Specula's derived minimum.
    a["min"] = p.has("kr_min") ? "rgb " + sdl_vector(p.vec("kr_min")) + ", " : "";
    a.erase("kr_min");
    const auto unless = [&](const char* name, double neutral) {
        const double v = p.number(name);
        return v == neutral ? std::string() : std::string(" ") + name + " " + sdl_number(v);
    };
    a["falloff"] = unless("falloff", 1);
    a["exponent"] = unless("exponent", 1);
    a["metallic"] = unless("metallic", 0);
}

}  // namespace

SPECULA_POV_DERIVE(Term, "mirror", mirror);

}  // namespace specula
