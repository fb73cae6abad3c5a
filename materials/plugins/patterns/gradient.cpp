// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `gradient` (pattern): the distance along a direction, repeating.
 *
 *   value = wave(q . d / |d|), with q . d / |d| > 1 first reduced by fmod(., 1)
 *
 * | parameter | type   | default   | range    | doc                                     |
 * |-----------|--------|-----------|----------|-----------------------------------------|
 * | direction | vector | [1, 0, 0] | non-zero | the axis the value grows along          |
 * | frequency | number | 1         |          | repetitions per unit (0: none)          |
 * | phase     | number | 0         |          | offset added after the frequency        |
 * | wave      | enum   | ramp      |          | ramp, triangle, sine, scallop, cubic    |
 *
 * The wave step is POV-Ray's (docs/povray-semantics.md 11.6): v = fmod(v f + phase, 1.00001),
 * wrapped to v >= 0, then shaped. The map is a blend (`color_map` or `map` of numbers).
 * POV-Ray: `gradient <d> frequency f phase p <wave>_wave` (the direction converted to
 * POV-Ray's axes; the dot product is the same in both).
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class GradientPattern final : public Pattern {
  public:
    explicit GradientPattern(const ParamSet& p)
        : m_dir(glm::normalize(p.vec("direction"))), m_wave(p) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        double v = glm::dot(q, m_dir);
        if (v > 1) v = std::fmod(v, 1.0);  // POV-Ray's gradient_pattern
        return m_wave(v);
    }

  private:
    glm::dvec3 m_dir;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "gradient",
        .summary = "Distance along a direction, repeating (ramp, triangle, sine...)",
        .doc = "POV-Ray `gradient <d>` with frequency, phase and a wave.",
        .schema =
            ParamSchema{vector("direction", {1, 0, 0}, "the axis the value grows along", true)}
                .with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(gradient, PatternPlugin, GradientPattern, info)
}  // namespace specula
