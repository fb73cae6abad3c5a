// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `transparent` (term): light through the surface, refracted by Snell's law.
 *
 * | parameter | type   | default | range  | doc                                          |
 * |-----------|--------|---------|--------|----------------------------------------------|
 * | filter    | number | 0       | [0, 1] | share of light let through tinted by C       |
 * | transmit  | number | 0.9     | [0, 1] | share let through untinted; filter + transmit <= 1 |
 *
 * POV-Ray 3.7's semantics (POVRAY.md 2.2, 6): the surface's own ambient and diffuse light is
 * scaled by its opacity 1 - filter - transmit; the light from behind is multiplied by
 * C * filter + transmit. The ray refracts by Snell's law with the material's `ior` (Heckbert's
 * form, the ray's nested interiors tracked); under total internal reflection it reflects,
 * unfiltered. Shadow rays are not refracted: each surface they cross multiplies the light by
 * C * filter + transmit, so a solid filters twice.
 *
 * POV-Ray: `pigment { rgb C filter f transmit t }` and `interior { ior n }`.
 */
#include "materials/builtin.h"

namespace specula {
namespace {

class TransparentTerm final : public ShadingTerm {
  public:
    TransparentTerm(float f, float t) : m_filter(f), m_transmit(t) {}
    void prepare(SurfacePoint& sp) const override {
        sp.opacity = 1.0f - m_filter - m_transmit;
        sp.transmission = sp.base * m_filter + glm::vec3(m_transmit);
    }

  private:
    float m_filter, m_transmit;
};

std::string check_transparent(const ParamSet& p) {
    if (p.number("filter") + p.number("transmit") > 1.0)
        return "transmit: expected filter + transmit <= 1";
    return "";
}

class TransparentPlugin final : public TermPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{
            PluginKind::Term,
            "transparent",
            "Transparency with filter and transmit, refraction by Snell's law",
            "POV-Ray pigment `filter f transmit t` and `interior { ior }`.",
            {number("filter", 0, 0, 1, "share of light let through tinted by the colour"),
             number("transmit", 0.9, 0, 1, "share of light let through untinted")},
            Need::RefractionRays,
            check_transparent};
        return i;
    }
    std::unique_ptr<ShadingTerm> create(const ParamSet& p) const override {
        return std::make_unique<TransparentTerm>(float(p.number("filter")),
                                                 float(p.number("transmit")));
    }
};

}  // namespace
SPECULA_REGISTER_TERM(transparent, TransparentPlugin)
}  // namespace specula
