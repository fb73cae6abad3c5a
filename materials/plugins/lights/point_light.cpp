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
 * shadowless POV-Ray light also gives no highlights (docs/povray-semantics.md 3), and Specula
 * follows that convention so the two renders agree. The classic form translates when POV-Ray's fade
 * can express it (translator/conventions.h: pov_fade), and is refused otherwise.
 */
#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/positional_light.h"

namespace specula {
namespace {

class PointLight final : public LightOf<PointLight> {
  public:
    explicit PointLight(const ParamSet& p) : m_light(p) {}
    template <class T>
    bool illuminate_at(const Vec3T<T>& P, BasicLightSample<T>& out) const {
        if (!m_light.toward(P, out)) return false;
        m_light.shine(out);
        return true;
    }
    bool casts_shadows() const override { return m_light.shadows; }

  private:
    PositionalLight m_light;
};

const PluginInfo& info() {
    static const PluginInfo i = light_info(
        {.name = "point",
         .summary = "Point light, optionally attenuated with distance",
         .doc = "POV-Ray `light_source { position color rgb Il }` with fade_distance/fade_power.",
         .schema = ParamSchema{point("position", {0, 0, 0}, "light position, scene units")}.with(
             positional_light_params()),
         .check = check_attenuation});
    return i;
}

}  // namespace
SPECULA_PLUGIN(point_light, LightPlugin, PointLight, info)
}  // namespace specula
