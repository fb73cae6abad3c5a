// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `transparent` (term): light through the surface, refracted by Snell's law.
 *
 * | parameter | type   | default | range  | doc                                          |
 * |-----------|--------|---------|--------|----------------------------------------------|
 * | filter    | number | 0       | [0, 1] | share of light let through tinted by C       |
 * | transmit  | number | 0.9     | [0, 1] | share let through untinted; filter + transmit <= 1 |
 * | conserve_energy | bool | false |     | the light let through loses the share reflected |
 *
 * POV-Ray 3.7's semantics (docs/povray-semantics.md 2.2, 6): the surface's own ambient and diffuse
 * light is scaled by its opacity 1 - filter - transmit; the light from behind is multiplied by
 * C * filter + transmit. The ray refracts by Snell's law with the material's `ior` (Heckbert's
 * form, the ray's nested interiors tracked); under total internal reflection it reflects,
 * unfiltered. Shadow rays are not refracted: each surface they cross multiplies the light by
 * C * filter + transmit, so a solid filters twice.
 *
 * With conserve_energy the light from behind is further multiplied by min(1, 1 - rho) per
 * channel, rho the material's mirror reflectivity at the point (POV-Ray's order: before the
 * transmitted ray is weighed against adc_bailout); shadow rays are not affected, as in POV-Ray.
 *
 * POV-Ray: `pigment { rgb C filter f transmit t }`, `interior { ior n }` and, with
 * conserve_energy, the finish keyword `conserve_energy`.
 */
#include "materials/model/builtin.h"

namespace specula {
namespace {

class TransparentTerm final : public TermOf<TransparentTerm> {
  public:
    explicit TransparentTerm(const ParamSet& p)
        : m_filter(p.input("filter")),
          m_transmit(p.input("transmit")),
          m_conserve(p.flag("conserve_energy")) {}
    bool conserves_energy() const override { return m_conserve; }
    template <class SP, class T = typename SP::Scalar>
    void prepare_at(SP& sp) const {
        const T f = sp.input(m_filter), t = sp.input(m_transmit);
        sp.opacity = T(1) - f - t;
        sp.transmission = sp.base * f + Vec3T<T>(t);
    }

  private:
    NumberInput m_filter, m_transmit;
    bool m_conserve;
};

// With a pattern on either, the check applies to the largest value its map can give; on
// both through parallel maps, entry by entry (a blend of two entries within the bound stays
// within it).
std::string check_transparent(const ParamSet& p) {
    const PatternBinding* f = p.binding("filter");
    const PatternBinding* t = p.binding("transmit");
    if (f && t && parallel(*f, *t)) {
        // Parallel maps pair their entries, and the sub-patterns of paired entries, alike.
        const auto within = [](const PatternBinding& a, const PatternBinding& b,
                               auto& self) -> std::string {
            for (std::size_t i = 0; i < a.map.size(); ++i) {
                const MapEntry &x = a.map[i], &y = b.map[i];
                const std::string inner = x.sub ? self(*x.sub, *y.sub, self) : "";
                if (!inner.empty() || (!x.sub && x.out.x + y.out.x > 1.0))
                    return "transmit: expected filter + transmit <= 1 (map entry " +
                           std::to_string(i) + ")";
            }
            return "";
        };
        return within(*f, *t, within);
    }
    if (upper_bound(p, "filter") + upper_bound(p, "transmit") > 1.0)
        return "transmit: expected filter + transmit <= 1";
    return "";
}

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Term,
        .name = "transparent",
        .summary = "Transparency with filter and transmit, refraction by Snell's law",
        .doc = "POV-Ray pigment `filter f transmit t` and `interior { ior }`.",
        .schema = {number("filter", 0, 0, 1, "share of light let through tinted by the colour"),
                   number("transmit", 0.9, 0, 1, "share of light let through untinted"),
                   flag("conserve_energy", false,
                        "the light let through loses the share the surface reflects")},
        .needs = Need::RefractionRays,
        .check = check_transparent,
        .needs_of = [](const ParamSet& p) {
            return is_zero(p, "filter") && is_zero(p, "transmit") ? Need::None
                                                                  : Need::RefractionRays;
        }};
    return i;
}

}  // namespace
SPECULA_PLUGIN(transparent, TermPlugin, TransparentTerm, info)
}  // namespace specula
