// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `lambert` (term): ideal diffuse reflection.
 *
 *   I = kd * Il * C * max(N.L, 0)
 *
 * | parameter | type   | default | range | doc                 |
 * |-----------|--------|---------|-------|---------------------|
 * | kd        | number | 0.6     | [0, 1e3] | diffuse coefficient |
 *
 * POV-Ray: `diffuse kd` with the default `brilliance 1`, which computes the same product
 * (docs/povray-semantics.md 2.2). No 1/pi: this is the classic model, not a radiometric BRDF. On a
 * transparent surface the term is scaled by its opacity 1 - filter - transmit, as in POV-Ray.
 */
#include <glm/geometric.hpp>

#include "materials/model/builtin.h"

namespace specula {
namespace {

class LambertTerm final : public TermOf<LambertTerm> {
  public:
    explicit LambertTerm(const ParamSet& p) : m_kd(p.input("kd")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> direct_at(const SP& sp, const BasicLightSample<T>& ls) const {
        const T nl = glm::dot(sp.N, ls.L);
        return nl > T(0) ? (sp.input(m_kd) * sp.opacity * nl) * sp.base * ls.Il : Vec3T<T>(T(0));
    }

  private:
    NumberInput m_kd;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "lambert",
        .summary = "Lambert diffuse: kd * Il * C * max(N.L, 0)",
        .doc = "POV-Ray finish `diffuse kd` (brilliance 1).",
        .schema = {number("kd", 0.6, 0.0, kMaxCoefficient, "diffuse coefficient")},
        .needs = Need::DirectLight,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "kd") ? Need::None : Need::DirectLight;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(lambert, TermPlugin, LambertTerm, info)
}  // namespace specula
