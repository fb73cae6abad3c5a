// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `spot` (light): POV-Ray's spotlight, exactly.
 *
 * | parameter   | type   | default    | range   | doc                                 |
 * |-------------|--------|------------|---------|-------------------------------------|
 * | position    | point  | [0, 0, 0]  |         | light position                      |
 * | point_at    | point  | [0, 0, -1] |         | the spot axis points here           |
 * | radius      | number | 30         | [0, 90] | half-angle of full intensity, deg   |
 * | falloff     | number | 45         | [0, 90] | half-angle of zero light, >= radius |
 * | tightness   | number | 0          | >= 0    | cos^tightness inside the cone       |
 * | color, shadows, fade_distance, fade_power, atten_a0..a2: as `point`          |
 *
 * With cos_t the cosine between the axis and the direction from the light to the point:
 * k = cos_t^tightness, times smoothstep(cos falloff, cos radius, cos_t) outside the radius
 * cone, 0 for cos_t <= 0 (POVRAY.md 3). POV-Ray: `spotlight radius falloff tightness
 * point_at`. Half-angles are limited to 90 degrees: a cone wider than 180 degrees is refused.
 */
#include <glm/geometric.hpp>

#include "materials/builtin.h"
#include "materials/positional_light.h"
#include "materials/spot_falloff.h"

namespace specula {
namespace {

class SpotLight final : public Light {
  public:
    explicit SpotLight(const ParamSet& p)
        : m_light(p),
          m_axis(glm::normalize(p.vec("point_at") - p.vec("position"))),  // in double
          m_cos_radius(cos_degrees(p.number("radius"))),
          m_cos_falloff(cos_degrees(p.number("falloff"))),
          m_tightness(float(p.number("tightness"))) {}

    bool illuminate(const glm::vec3& P, LightSample& out) const override {
        if (!m_light.toward(P, out)) return false;
        const float k =
            pov_spot_factor(-glm::dot(out.L, m_axis), m_cos_radius, m_cos_falloff, m_tightness);
        // Outside the cone: no light, and so no shadow ray (POV-Ray skips it the same way).
        if (!(k > 0.0f)) return false;
        m_light.shine(out, k);
        return true;
    }
    bool casts_shadows() const override { return m_light.shadows; }

  private:
    PositionalLight m_light;
    glm::vec3 m_axis;
    float m_cos_radius, m_cos_falloff, m_tightness;
};

std::string check_spot(const ParamSet& p) {
    if (p.number("falloff") < p.number("radius"))
        return "falloff: expected falloff >= radius (the light fades out beyond the full cone)";
    return check_aimed_light(p);
}

class SpotLightPlugin final : public LightPlugin {
  public:
    const PluginInfo& info() const override {
        static const double inf = std::numeric_limits<double>::infinity();
        static const PluginInfo i{
            .kind = PluginKind::Light,
            .name = "spot",
            .summary = "POV-Ray spotlight: radius, falloff, tightness",
            .doc = "POV-Ray `spotlight` with the same parameters (POVRAY.md 3).",
            .schema =
                ParamSchema{
                    point("position", {0, 0, 0}, "light position, scene units"),
                    point("point_at", {0, 0, -1}, "the point the spot axis aims at"),
                    number("radius", 30, 0, 90, "half-angle of the full-intensity cone, degrees"),
                    number("falloff", 45, 0, 90, "half-angle where the light reaches 0, degrees"),
                    number("tightness", 0, 0, inf, "exponent on the cosine to the axis")}
                    .with(positional_light_params()),
            .needs = Need::DirectLight | Need::ShadowRays,
            .check = check_spot,
            .needs_of = light_needs};
        return i;
    }
    std::unique_ptr<Light> create(const ParamSet& p) const override {
        return std::make_unique<SpotLight>(p);
    }
};

}  // namespace
SPECULA_REGISTER(spot_light, SpotLightPlugin)
}  // namespace specula
