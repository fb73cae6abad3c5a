// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `ambient` (term): constant ambient light.
 *
 *   I = ka * Ia * C   (per channel: ka is a colour)
 *
 * | parameter | type   | default | range  | doc                                  |
 * |-----------|--------|---------|--------|--------------------------------------|
 * | ka        | colour | [0.1, 0.1, 0.1] | [0, 1e3] | ambient coefficient       |
 *
 * Ia is the scene's `ambient_light` colour and C the material colour. ka is a colour, as
 * POV-Ray's ambient is (a scene may give one number for a grey). POV-Ray: `ambient ka` (a
 * number for a grey, `rgb <..>` otherwise) in the finish, with `global_settings { ambient_light Ia }`; its formula is the same
 * (docs/povray-semantics.md 2.2: pig * ambient * ambient_light). Without radiosity, which Specula
 * never emits. On a transparent surface the term is scaled by its opacity 1 - filter - transmit, as
 * in POV-Ray 3.7.
 */
#include <memory>

#include "materials/model/builtin.h"

namespace specula {
namespace {

// kGrey: ka is a constant grey, read as one number (its red slot), so the common case costs
// one product, not three.
template <bool kGrey>
class AmbientTerm final : public TermOf<AmbientTerm<kGrey>> {
  public:
    explicit AmbientTerm(const ParamSet& p) : m_ka(p.color_input("ka")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> ambient_at(const SP& sp, const Vec3T<T>& Ia) const {
        // Scaled by the opacity, as in POV-Ray 3.7.
        if constexpr (kGrey)
            return sp.input(NumberInput{m_ka.slot}) * sp.opacity * Ia * sp.base;
        else
            return sp.input(m_ka) * sp.opacity * Ia * sp.base;
    }

  private:
    ColorInput m_ka;
};

struct Ambient {
    static std::unique_ptr<ShadingTerm> create(const ParamSet& p) {
        const glm::dvec3* ka = std::get_if<glm::dvec3>(&p.value("ka"));
        if (ka && ka->x == ka->y && ka->y == ka->z) return std::make_unique<AmbientTerm<true>>(p);
        return std::make_unique<AmbientTerm<false>>(p);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "ambient",
        .summary = "Constant ambient light: ka * Ia * C",
        .doc = "Ia is the scene's ambient_light; POV-Ray finish `ambient ka`.",
        .schema = {coefficient_color("ka", {0.1, 0.1, 0.1}, "ambient coefficient, per channel")},
        .needs = Need::AmbientLight,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "ka") ? Need::None : Need::AmbientLight;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(ambient, TermPlugin, Ambient, info)
}  // namespace specula
