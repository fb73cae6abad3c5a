// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `blinn_phong` (term): Blinn's highlight with the halfway vector.
 *
 *   I = ks * Il * max(N.H, 0)^ns,   H = (L + V) / |L + V|
 *
 * | parameter | type   | default | range | doc                     |
 * |-----------|--------|---------|-------|-------------------------|
 * | ks        | number | 0.5     | >= 0  | specular coefficient    |
 * | ns        | number | 40      | > 0   | Blinn exponent          |
 *
 * POV-Ray: `specular ks roughness 1/ns`. POV stores 1/roughness as the exponent and computes
 * c = H.N/|H| with H = (L - I)/2, the same normalised halfway vector (POVRAY.md 2.2). The
 * exponent must be > 0 because roughness = 1/ns has to exist.
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/builtin.h"

namespace specula {
namespace {

class BlinnPhongTerm final : public ShadingTerm {
  public:
    explicit BlinnPhongTerm(const ParamSet& p) : m_ks(p.input("ks")), m_ns(p.input("ns")) {}
    glm::vec3 direct(const SurfacePoint& sp, const LightSample& ls) const override {
        if (!ls.highlights) return glm::vec3(0.0f);
        const glm::vec3 h = ls.L + sp.V;
        const float len = glm::length(h);
        // L = -V cannot pass the N.L > 0 gate together with N.V > 0, but guard the division.
        if (!(len > 0.0f)) return glm::vec3(0.0f);
        const float c = std::min(glm::dot(sp.N, h) / len, 1.0f);
        return c > 0.0f ? sp.in(m_ks)*std::pow(c, sp.in(m_ns)) * ls.Il : glm::vec3(0.0f);
    }

  private:
    NumberInput m_ks, m_ns;
};

class BlinnPhongPlugin final : public TermPlugin {
  public:
    const PluginInfo& info() const override {
        static const double inf = std::numeric_limits<double>::infinity();
        static const PluginInfo i{
            .kind = PluginKind::Term,
            .name = "blinn_phong",
            .summary = "Blinn-Phong highlight: ks * Il * max(N.H, 0)^ns",
            .doc = "POV-Ray finish `specular ks roughness 1/ns` (identical formula).",
            .schema = {number("ks", 0.5, 0.0, inf, "specular coefficient"),
                       nonlinear(positive("ns", 40.0, "Blinn exponent; POV-Ray roughness = 1/ns"))},
            .needs = Need::DirectLight | Need::Highlights,
            .needs_of = [](const ParamSet& p) {
                return is_zero(p, "ks") ? Need::None : Need::DirectLight | Need::Highlights;
            }};
        return i;
    }
    std::unique_ptr<ShadingTerm> create(const ParamSet& p) const override {
        return std::make_unique<BlinnPhongTerm>(p);
    }
};

}  // namespace
SPECULA_REGISTER(blinn_phong, BlinnPhongPlugin)
}  // namespace specula
