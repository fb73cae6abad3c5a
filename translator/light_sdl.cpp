// SPDX-License-Identifier: Apache-2.0
#include "translator/light_sdl.h"

#include "imaging/error.h"
#include "materials/model/attenuation.h"
#include "translator/sdl.h"

namespace specula {

void pov_shadowless(const ParamSet& p, TemplateArgs& a) {
    a.erase("shadows");
    a["shadowless"] = p.flag("shadows") ? "" : "\n  shadowless";
}

// Shadows, and attenuation as POV-Ray's fade plus a colour scale (conventions.h: pov_fade).
void pov_positional_light(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    pov_shadowless(p, a);
    const Attenuation att = read_attenuation(p);
    const std::optional<PovFade> f = pov_fade(att);
    if (!f)
        throw InputError(ctx.where + ": attenuation 1/(" + sdl_number(att.a0) + " + " +
                         sdl_number(att.a1) + " d + " + sdl_number(att.a2) + " d^2)" +
                         (att.has_fade() ? " combined with a fade" : "") +
                         " has no POV-Ray equivalent: POV-Ray's fade expresses one power of d "
                         "with a0 > 0 (docs/povray-mapping.md)");
    for (const char* k : {"fade_distance", "fade_power", "atten_a0", "atten_a1", "atten_a2"})
        a.erase(k);
    a["color"] = sdl_vector(p.vec("color") * f->color_scale);
    a["fade"] = f->power > 0 ? "\n  fade_distance " + sdl_number(f->distance) + " fade_power " +
                                   sdl_number(f->power)
                             : "";
}

}  // namespace specula
