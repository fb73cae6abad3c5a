// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `directional` (light): light from infinitely far away, the same direction everywhere.
 *
 * | parameter | type   | default    | range    | doc                                     |
 * |-----------|--------|------------|----------|-----------------------------------------|
 * | direction | vector | [0, -1, 0] | non-zero | direction the light travels             |
 * | color     | colour | [1, 1, 1]  | >= 0     | Il, scene-linear                        |
 * | shadows   | bool   | true       |          | false: no shadow test, no highlights    |
 *
 * POV-Ray: a `parallel` light. POV measures its shadow rays only back to the plane through
 * the light's `center` (docs/povray-semantics.md 3), so the translator puts `center` beyond every
 * finite object of the scene (translator/conventions.h: parallel_light_center).
 */
#include <limits>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"

namespace specula {
namespace {

class DirectionalLight final : public LightOf<DirectionalLight> {
  public:
    // Normalised in double: a tiny valid direction would underflow in float.
    explicit DirectionalLight(const ParamSet& p)
        : m_L(-glm::normalize(p.vec("direction"))),
          m_color(p.vec("color")),
          m_shadows(p.flag("shadows")) {}
    template <class T>
    bool illuminate_at(const Vec3T<T>&, BasicLightSample<T>& out) const {
        out.L = m_L.at<T>();
        out.distance = std::numeric_limits<T>::infinity();
        out.Il = m_color.at<T>();
        out.highlights = m_shadows;
        return true;
    }
    bool casts_shadows() const override { return m_shadows; }

  private:
    BothVec3 m_L, m_color;
    bool m_shadows;
};

const PluginInfo& info() {
    static const PluginInfo i =
        light_info({.name = "directional",
                    .summary = "Directional (infinitely distant) light",
                    .doc = "POV-Ray `parallel` light with its center placed beyond the scene.",
                    .schema = {vector("direction", {0, -1, 0}, "direction the light travels", true),
                               color("color", {1, 1, 1}, "light colour Il, scene-linear"),
                               flag("shadows", true,
                                    "cast shadows (false also removes highlights, as POV-Ray)")}});
    return i;
}

}  // namespace
SPECULA_PLUGIN(directional_light, LightPlugin, DirectionalLight, info)
}  // namespace specula
