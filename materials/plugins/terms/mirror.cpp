// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `mirror` (term): perfect mirror reflection, with an optional Fresnel coefficient.
 *
 *   I_reflected = kr * W(theta) * I(R),   R = I - 2 (I.N) N
 *
 * | parameter | type   | default         | range | doc                                    |
 * |-----------|--------|-----------------|-------|----------------------------------------|
 * | kr        | colour | [0.5, 0.5, 0.5] | [0, 1] | reflection coefficient (at most all the light) |
 * | fresnel   | bool   | false           |       | scale by W(theta) for the material ior |
 * | schlick   | bool   | false           |       | Schlick's form instead of the exact one |
 *
 * Without Fresnel W = 1. With it, W is the unpolarised reflectance for the material's `ior`
 * (materials/model/fresnel.h), 1 under total internal reflection. Recursion stops at the scene's
 * max_trace_level and below adc_bailout, as POV-Ray's.
 *
 * POV-Ray: `reflection { kr }`, or `reflection { kr fresnel on }` with `interior { ior n }`,
 * which computes the same exact formula (docs/povray-semantics.md 5). Schlick's form has no POV-Ray
 * equivalent: such a material is refused by the exporter, never silently changed.
 */
#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/fresnel.h"

namespace specula {
namespace {

class MirrorTerm final : public TermOf<MirrorTerm> {
  public:
    explicit MirrorTerm(const ParamSet& p)
        : m_kr(p.color_input("kr")), m_fresnel(p.flag("fresnel")), m_schlick(p.flag("schlick")) {}
    // The Fresnel coefficient is evaluated in double in both precisions: only the cosine
    // (and the product with kr) is float on the hot path.
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> reflectivity_at(const SP& sp) const {
        if (!m_fresnel) return sp.input(m_kr);
        const double c = glm::dot(sp.N, sp.V);
        const double w = m_schlick ? fresnel_schlick(c, sp.eta) : fresnel_dielectric(c, sp.eta);
        return sp.input(m_kr) * T(w);
    }

  private:
    ColorInput m_kr;
    bool m_fresnel, m_schlick;
};

std::string check_mirror(const ParamSet& p) {
    if (p.flag("schlick") && !p.flag("fresnel"))
        return "schlick: only meaningful with \"fresnel\": true";
    return "";
}

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "mirror",
        .summary = "Mirror reflection kr * W(theta), W the Fresnel coefficient or 1",
        .doc = "POV-Ray `reflection { kr [fresnel on] }` with `interior { ior }`.",
        .schema = {unit_color("kr", {0.5, 0.5, 0.5}, "reflection coefficient"),
                   flag("fresnel", false,
                        "scale by the dielectric Fresnel coefficient for the ior"),
                   flag("schlick", false, "use Schlick's approximation (no POV-Ray equivalent)")},
        .needs = Need::ReflectionRays,
        .check = check_mirror,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "kr") ? Need::None : Need::ReflectionRays;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(mirror, TermPlugin, MirrorTerm, info)
}  // namespace specula
