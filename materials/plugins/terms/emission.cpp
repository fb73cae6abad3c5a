// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `emission` (term): light the surface gives off itself, whatever lights the scene.
 *
 *   I = ke * C   (per channel: ke is a colour)
 *
 * | parameter | type   | default   | range    | doc                          |
 * |-----------|--------|-----------|----------|------------------------------|
 * | ke        | colour | [1, 1, 1] | [0, 1e3] | emission, per channel         |
 *
 * POV-Ray 3.7: `emission ke` in the finish (one number for a grey, `rgb <..>` otherwise),
 * which adds pig * emission * (1 - filter - transmit) (docs/povray-semantics.md 2.2): the same
 * product, scaled by the opacity like the ambient term, but not by `ambient_light`. It lights
 * nothing else (no radiosity in either renderer); a scene without the term emits nothing, as
 * POV-Ray's default emission 0.
 */
#include "materials/model/builtin.h"

namespace specula {
namespace {

class EmissionTerm final : public TermOf<EmissionTerm> {
  public:
    explicit EmissionTerm(const ParamSet& p) : m_ke(p.color_input("ke")) {}
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> ambient_at(const SP& sp, const Vec3T<T>&) const {
        return sp.input(m_ke) * sp.opacity * sp.base;  // scaled by opacity, as POV-Ray 3.7
    }

  private:
    ColorInput m_ke;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "emission",
        .summary = "Emitted light: ke * C, independent of every light",
        .doc = "POV-Ray 3.7 finish `emission ke`.",
        .schema = {coefficient_color("ke", {1, 1, 1}, "emission, per channel")},
        .needs = Need::Emission,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "ke") ? Need::None : Need::Emission;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(emission, TermPlugin, EmissionTerm, info)
}  // namespace specula
