// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `point` (light): a point light, optionally attenuated with distance.
 *
 * | parameter     | type   | default   | range | doc                                     |
 * |---------------|--------|-----------|-------|-----------------------------------------|
 * | position      | vector | [0, 0, 0] |       | light position, scene units             |
 * | color         | colour | [1, 1, 1] | >= 0  | Il, scene-linear; may exceed 1          |
 * | shadows       | bool   | true      |       | false: no shadow test and no highlights |
 * | fade_distance | number | 0         | >= 0  | POV-Ray fade distance (0 = off)         |
 * | fade_power    | number | 0         | >= 0  | POV-Ray fade power (0 = off)            |
 * | atten_a0..a2  | number | 1, 0, 0   | >= 0  | classic 1/(a0 + a1 d + a2 d^2)          |
 *
 * Without attenuation the intensity is constant (the classic model). POV-Ray:
 * `light_source { position color rgb Il [fade_distance fd fade_power fp] [shadowless] }`; a
 * shadowless POV-Ray light also gives no highlights (POVRAY.md 3), and Specula follows that
 * convention so the two renders agree. The classic form translates when POV-Ray's fade can
 * express it (translator/conventions.h: pov_fade), and is refused otherwise.
 */
#include <glm/geometric.hpp>

#include "materials/attenuation.h"
#include "materials/builtin.h"

namespace specula {
namespace {

class PointLight final : public Light {
  public:
    PointLight(glm::vec3 pos, glm::vec3 color, bool shadows, Attenuation att)
        : m_pos(pos), m_color(color), m_shadows(shadows), m_att(att) {}
    bool illuminate(const glm::vec3& P, LightSample& out) const override {
        const glm::vec3 d = m_pos - P;
        const float dist = glm::length(d);
        if (!(dist > 0.0f)) return false;  // the point is the light itself: no direction
        out.L = d / dist;
        out.distance = dist;
        out.Il = m_color * m_att.factor(dist);
        out.highlights = m_shadows;
        return true;
    }
    bool casts_shadows() const override { return m_shadows; }

  private:
    glm::vec3 m_pos, m_color;
    bool m_shadows;
    Attenuation m_att;
};

class PointLightPlugin final : public LightPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{
            PluginKind::Light,
            "point",
            "Point light, optionally attenuated with distance",
            "POV-Ray `light_source { position color rgb Il }` with fade_distance/fade_power.",
            ParamSchema{
                vector("position", {0, 0, 0}, "light position, scene units"),
                color("color", {1, 1, 1}, "light colour Il, scene-linear"),
                flag("shadows", true, "cast shadows (false also removes highlights, as POV-Ray)")}
                .with(attenuation_params()),
            Need::DirectLight,
            check_attenuation};
        return i;
    }
    std::unique_ptr<Light> create(const ParamSet& p) const override {
        return std::make_unique<PointLight>(glm::vec3(p.vec("position")), glm::vec3(p.vec("color")),
                                            p.flag("shadows"), read_attenuation(p));
    }
};

}  // namespace
SPECULA_REGISTER_LIGHT(point_light, PointLightPlugin)
}  // namespace specula
