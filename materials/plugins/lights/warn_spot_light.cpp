// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `warn_spot` (light): Warn's anisotropic spotlight.
 *
 *   I = Il * cos^p(gamma)  for gamma <= cutoff,  0 beyond
 *
 * | parameter | type   | default    | range    | doc                                        |
 * |-----------|--------|------------|----------|--------------------------------------------|
 * | position  | vector | [0, 0, 0]  |          | light position                             |
 * | point_at  | vector | [0, 0, -1] |          | the spot axis points here                  |
 * | exponent  | number | 10         | >= 0     | p, concentration of the beam               |
 * | cutoff    | number | 45         | (0, 90]  | half-angle of the cone, degrees            |
 * | color, shadows, fade_distance, fade_power, atten_a0..a2 | | | | as `point`        |
 *
 * gamma is the angle between the spot axis and the direction from the light to the point.
 * POV-Ray: a `spotlight` with tightness p and radius = falloff = cutoff, whose smoothstep
 * then degenerates into Warn's hard cut-off (materials/spot_falloff.h; a unit test checks the
 * two formulas agree).
 */
#include <glm/geometric.hpp>

#include "materials/builtin.h"
#include "materials/positional_light.h"
#include "materials/spot_falloff.h"

namespace specula {
namespace {

class WarnSpotLight final : public Light {
  public:
    explicit WarnSpotLight(const ParamSet& p)
        : m_light(p),
          m_axis(glm::normalize(p.vec("point_at") - p.vec("position"))),  // in double
          m_cos_cutoff(cos_degrees(p.number("cutoff"))),
          m_exponent(float(p.number("exponent"))) {}

    bool illuminate(const glm::vec3& P, LightSample& out) const override {
        if (!m_light.toward(P, out)) return false;
        const float k = warn_spot_factor(-glm::dot(out.L, m_axis), m_cos_cutoff, m_exponent);
        if (!(k > 0.0f)) return false;
        m_light.shine(out, k);
        return true;
    }
    bool casts_shadows() const override { return m_light.shadows; }

  private:
    PositionalLight m_light;
    glm::vec3 m_axis;
    float m_cos_cutoff, m_exponent;
};

class WarnSpotLightPlugin final : public LightPlugin {
  public:
    const PluginInfo& info() const override {
        static const double inf = std::numeric_limits<double>::infinity();
        static const PluginInfo i{
            .kind = PluginKind::Light,
            .name = "warn_spot",
            .summary = "Warn spotlight: Il * cos^p(gamma) inside a cut-off cone",
            .doc = "POV-Ray `spotlight` with tightness p and radius = falloff = cutoff.",
            .schema =
                ParamSchema{point("position", {0, 0, 0}, "light position, scene units"),
                            point("point_at", {0, 0, -1}, "the point the spot axis aims at"),
                            number("exponent", 10, 0, inf, "p, the concentration of the beam"),
                            [] {
                                ParamSpec s =
                                    number("cutoff", 45, 0, 90, "half-angle of the cone, degrees");
                                s.min_exclusive = true;
                                return s;
                            }()}
                    .with(positional_light_params()),
            .needs = Need::DirectLight | Need::ShadowRays,
            .check = check_aimed_light,
            .needs_of = light_needs};
        return i;
    }
    std::unique_ptr<Light> create(const ParamSet& p) const override {
        return std::make_unique<WarnSpotLight>(p);
    }
};

}  // namespace
SPECULA_REGISTER(warn_spot_light, WarnSpotLightPlugin)
}  // namespace specula
