// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `lambert` (term): diffuse reflection, Lambert's, with POV-Ray's brilliance.
 *
 *   I = kd * Il * C * max(N.L, 0)^brilliance
 *
 * | parameter  | type   | default | range    | doc                                  |
 * |------------|--------|---------|----------|--------------------------------------|
 * | kd         | number | 0.6     | [0, 1e3] | diffuse coefficient                  |
 * | brilliance | number | 1       | [0, 1e3] | exponent on N.L; 1 is Lambert's law |
 *
 * POV-Ray: `diffuse kd brilliance b`, which computes the same product (docs/povray-semantics.md
 * 2.2): a brilliance above 1 narrows the lit area towards the light, as on metal, below 1
 * widens it. No 1/pi: this is the classic model, not a radiometric BRDF. On a transparent
 * surface the term is scaled by its opacity 1 - filter - transmit, as in POV-Ray. With
 * brilliance 1 (unbound) the term is the plain cosine, so the common case costs no power.
 */
#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"

namespace specula {
namespace {

template <bool kBrilliance>
class LambertTerm final : public TermOf<LambertTerm<kBrilliance>> {
  public:
    explicit LambertTerm(const ParamSet& p)
        : m_kd(p.input("kd")), m_brilliance(p.input("brilliance")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        const T nl = glm::dot(sp.N, ls.L);
        if (!(nl > T(0))) return Vec3T<T>(T(0));
        T cosine = nl;
        // Clamped to 1: rounding can push a unit dot just above it, and a high power of it
        // then exceeds the light.
        if constexpr (kBrilliance) cosine = std::pow(std::min(nl, T(1)), sp.input(m_brilliance));
        return (sp.input(m_kd) * sp.opacity * cosine) * sp.base * ls.Il;
    }

  private:
    NumberInput m_kd, m_brilliance;
};

struct Lambert {
    static std::unique_ptr<ShadingTerm> create(const ParamSet& p) {
        if (is_constant(p, "brilliance", 1.0)) return std::make_unique<LambertTerm<false>>(p);
        return std::make_unique<LambertTerm<true>>(p);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "lambert",
        .summary = "Lambert diffuse: kd * Il * C * max(N.L, 0)^brilliance",
        .doc = "POV-Ray finish `diffuse kd brilliance b` (identical formula).",
        .schema = {number("kd", 0.6, 0.0, kMaxCoefficient, "diffuse coefficient"),
                   nonlinear(number("brilliance", 1.0, 0.0, kMaxCoefficient,
                                    "exponent on N.L; 1 is Lambert's law"))},
        .needs = Need::DirectLight,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "kd") ? Need::None : Need::DirectLight;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(lambert, TermPlugin, Lambert, info)
}  // namespace specula
