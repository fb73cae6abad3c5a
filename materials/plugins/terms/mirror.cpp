// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `mirror` (term): mirror reflection, POV-Ray's whole reflection block.
 *
 *   I_reflected = rho * I(R)^(1/exponent),   R = I - 2 (I.N) N,   c = N.V
 *   rho = F(c) kr + (1 - F(c)) kr_min   with fresnel, F the dielectric coefficient
 *   rho = w kr + (1 - w) kr_min,  w = (1 - c)^falloff   without (rho = kr when kr_min = kr)
 *   rho *= 1 + metallic (1 - F'(c)) (C - 1)   with metallic, F' POV-Ray's empirical curve
 *
 * | parameter | type   | default         | range      | doc                                  |
 * |-----------|--------|-----------------|------------|--------------------------------------|
 * | kr        | colour | [0.5, 0.5, 0.5] | [0, 1]     | reflection (the maximum, at grazing) |
 * | kr_min    | colour | derived         | [0, 1]     | the minimum, facing the viewer       |
 * | fresnel   | bool   | false           |            | blend by the Fresnel coefficient     |
 * | schlick   | bool   | false           |            | Schlick's form instead of the exact  |
 * | falloff   | number | 1               | (0, 1e3]   | exponent of the blend without fresnel |
 * | exponent  | number | 1               | (0, 1e3]   | the mirrored colour to 1/exponent    |
 * | metallic  | number | 0               | [0, 1]     | tint by the surface colour           |
 *
 * kr_min is kr without fresnel (a constant mirror) and 0 with it, as POV-Ray's single-colour
 * forms. W is the unpolarised reflectance for the material's `ior` (materials/model/fresnel.h),
 * 1 under total internal reflection, where rho = kr. The mirror ray weighs (against
 * adc_bailout) max(max3(kr), max3(kr_min)) without fresnel and max3(rho) before the metallic
 * tint with it, as POV-Ray's. Recursion stops at max_trace_level and below adc_bailout.
 *
 * POV-Ray: `reflection { kr_min, kr fresnel on falloff F exponent E metallic M }` with
 * `interior { ior n }`, the same formulas (docs/povray-semantics.md 5), including its exact
 * ends of the blend (w below 1e-10 gives kr_min, within 1e-10 of 1 gives kr); N.V is clamped
 * to [0, 1] there, which only a bumped normal tipped past the viewer ever leaves. Schlick's form
 * has no POV-Ray equivalent: such a material is refused by the exporter, never changed. The
 * plain mirror (no kr_min, falloff 1, no metallic) keeps its shorter form.
 */
#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/fresnel.h"
#include "materials/model/metallic.h"

namespace specula {
namespace {

// The Fresnel coefficient is evaluated in double in both precisions: only the cosine (and the
// product with kr) is float on the hot path.
template <class SP>
double fresnel_of(const SP& sp, bool schlick) {
    const double c = glm::dot(sp.N, sp.V);
    return schlick ? fresnel_schlick(c, sp.eta) : fresnel_dielectric(c, sp.eta);
}

class PlainMirror final : public TermOf<PlainMirror> {
  public:
    explicit PlainMirror(const ParamSet& p)
        : m_kr(p.color_input("kr")), m_fresnel(p.flag("fresnel")), m_schlick(p.flag("schlick")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> reflectivity_at(const SP& sp) const {
        if (!m_fresnel) return sp.input(m_kr);
        return sp.input(m_kr) * T(fresnel_of(sp, m_schlick));
    }

  private:
    ColorInput m_kr;
    bool m_fresnel, m_schlick;
};

// POV-Ray's exact ends of the blend without fresnel (its EPSILON).
constexpr double kBlendEnd = 1e-10;

class FullMirror final : public TermOf<FullMirror> {
  public:
    explicit FullMirror(const ParamSet& p)
        : m_kr(p.color_input("kr")),
          m_has_min(p.has("kr_min")),
          m_min(m_has_min ? p.color_input("kr_min") : ColorInput{}),
          m_metallic(p.input("metallic")),
          m_fresnel(p.flag("fresnel")),
          m_schlick(p.flag("schlick")),
          m_falloff(p.input("falloff")),
          m_power(float(1 / p.number("exponent"))) {}

    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> reflectivity_at(const SP& sp) const {
        Vec3T<T> rho = blend(sp);
        if (const T m = sp.input(m_metallic); m != T(0))
            rho *= metallic_tint(T(glm::dot(sp.N, sp.V)), m, sp.base);
        return rho;
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> reflection_weight_at(const SP& sp) const {
        if (m_fresnel) return blend(sp);
        const Vec3T<T> kr = sp.input(m_kr), lo = min_of(sp);
        return Vec3T<T>(std::max(std::max({kr.x, kr.y, kr.z}), std::max({lo.x, lo.y, lo.z})));
    }
    float reflection_power() const override { return m_power; }

  private:
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> min_of(const SP& sp) const {
        if (m_has_min) return sp.input(m_min);
        return m_fresnel ? Vec3T<T>(T(0)) : sp.input(m_kr);
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> blend(const SP& sp) const {
        const Vec3T<T> kr = sp.input(m_kr), lo = min_of(sp);
        if (m_fresnel) {
            const T f = T(fresnel_of(sp, m_schlick));
            return f * kr + (T(1) - f) * lo;
        }
        // N faces the viewer, but a bumped normal can tip just past it: clamped, the blend
        // stays between kr_min and kr.
        const double one_minus = 1 - std::clamp(double(glm::dot(sp.N, sp.V)), 0.0, 1.0);
        const double falloff = double(sp.input(m_falloff));
        const double w = falloff == 1 ? one_minus : std::pow(one_minus, falloff);
        if (std::abs(w) < kBlendEnd) return lo;
        if (std::abs(w - 1) < kBlendEnd) return kr;
        return T(w) * kr + T(1 - w) * lo;
    }

    ColorInput m_kr;
    bool m_has_min;
    ColorInput m_min;
    NumberInput m_metallic;
    bool m_fresnel, m_schlick;
    NumberInput m_falloff;
    float m_power;
};

struct Mirror {
    static std::unique_ptr<ShadingTerm> create(const ParamSet& p) {
        const bool plain = !p.has("kr_min") && is_constant(p, "falloff", 1.0) &&
                           is_constant(p, "exponent", 1.0) && is_constant(p, "metallic", 0.0);
        if (plain) return std::make_unique<PlainMirror>(p);
        return std::make_unique<FullMirror>(p);
    }
};

std::string check_mirror(const ParamSet& p) {
    if (p.flag("schlick") && !p.flag("fresnel"))
        return "schlick: only meaningful with \"fresnel\": true";
    if (p.binding("exponent"))
        return "exponent: one mirror ray serves the material, and its colour is raised to one "
               "power; expected a number, not a pattern";
    if (p.flag("fresnel") && !is_constant(p, "falloff", 1.0))
        return "falloff: shapes the blend without fresnel only (POV-Ray ignores it with "
               "fresnel); expected 1 or \"fresnel\": false";
    return "";
}

ParamSpec open_positive(std::string name, double def, std::string doc) {
    ParamSpec s = number(std::move(name), def, 0, kMaxCoefficient, std::move(doc));
    s.min_exclusive = true;
    return nonlinear(s);
}

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "mirror",
        .summary = "Mirror reflection: kr, blended with kr_min by Fresnel or (1 - N.V)^falloff",
        .doc =
            "POV-Ray `reflection { kr_min, kr fresnel on falloff F exponent E metallic M }` "
            "with `interior { ior }`.",
        .schema = {unit_color("kr", {0.5, 0.5, 0.5}, "reflection (the maximum, at grazing)"),
                   optional(unit_color("kr_min", {0, 0, 0},
                                       "the minimum, facing the viewer; derived: kr without "
                                       "fresnel, 0 with it")),
                   flag("fresnel", false,
                        "blend by the dielectric Fresnel coefficient for the ior"),
                   flag("schlick", false, "use Schlick's approximation (no POV-Ray equivalent)"),
                   open_positive("falloff", 1, "exponent of the blend without fresnel"),
                   open_positive("exponent", 1, "the mirrored colour is raised to 1/exponent"),
                   number("metallic", 0, 0, 1, "how far the reflection takes the surface colour")},
        .needs = Need::ReflectionRays,
        .check = check_mirror,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "kr") && (!p.has("kr_min") || is_zero(p, "kr_min"))
                       ? Need::None
                       : Need::ReflectionRays;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(mirror, TermPlugin, Mirror, info)
}  // namespace specula
