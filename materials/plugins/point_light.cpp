// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `point` (light): a point light of constant intensity.
 *
 * | parameter | type   | default   | range | doc                                       |
 * |-----------|--------|-----------|-------|-------------------------------------------|
 * | position  | vector | [0, 0, 0] |       | light position, scene units               |
 * | color     | colour | [1, 1, 1] | >= 0  | Il, scene-linear; may exceed 1            |
 * | shadows   | bool   | true      |       | false: no shadow test and no highlights   |
 *
 * No fall-off with distance (the classic model; attenuation is a separate feature). POV-Ray:
 * `light_source { position color rgb Il [shadowless] }`; a shadowless POV-Ray light also gives
 * no highlights (POVRAY.md 3), and Specula follows that convention so the two renders agree.
 */
#include <glm/geometric.hpp>

#include "materials/builtin.h"

namespace specula {
namespace {

class PointLight final : public Light {
  public:
    PointLight(glm::vec3 pos, glm::vec3 color, bool shadows)
        : m_pos(pos), m_color(color), m_shadows(shadows) {}
    bool illuminate(const glm::vec3& P, LightSample& out) const override {
        const glm::vec3 d = m_pos - P;
        const float dist = glm::length(d);
        if (!(dist > 0.0f)) return false;  // the point is the light itself: no direction
        out.L = d / dist;
        out.distance = dist;
        out.Il = m_color;
        out.highlights = m_shadows;
        return true;
    }
    bool casts_shadows() const override { return m_shadows; }

  private:
    glm::vec3 m_pos, m_color;
    bool m_shadows;
};

class PointLightPlugin final : public LightPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{
            PluginKind::Light,
            "point",
            "Point light of constant intensity",
            "POV-Ray `light_source { position color rgb Il }`.",
            {vector("position", {0, 0, 0}, "light position, scene units"),
             color("color", {1, 1, 1}, "light colour Il, scene-linear"),
             flag("shadows", true, "cast shadows (false also removes highlights, as POV-Ray)")},
            Need::DirectLight};
        return i;
    }
    std::unique_ptr<Light> create(const ParamSet& p) const override {
        return std::make_unique<PointLight>(glm::vec3(p.vec("position")), glm::vec3(p.vec("color")),
                                            p.flag("shadows"));
    }
};

}  // namespace
SPECULA_REGISTER_LIGHT(point_light, PointLightPlugin)
}  // namespace specula
