// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `gradient` (pattern): the distance along a direction, repeating.
 *
 *   value = wave(q' . d / |d|), with q' . d / |d| > 1 first reduced by fmod(., 1)
 *
 * | parameter | type   | default   | range    | doc                                     |
 * |-----------|--------|-----------|----------|-----------------------------------------|
 * | direction | vector | [1, 0, 0] | non-zero | the axis the value grows along          |
 * | turbulence, octaves, omega, lambda | | | | as `noise`                         |
 * | frequency | number | 1         |          | repetitions per unit (0: none)          |
 * | phase     | number | 0         |          | offset added after the frequency        |
 * | wave      | enum   | ramp      |          | ramp, triangle, sine, scallop, cubic, poly    |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * The wave step is POV-Ray's (docs/povray-semantics.md 11.6): v = fmod(v f + phase, 1.00001),
 * wrapped to v >= 0, then shaped. The map is a blend (`color_map` or `map` of numbers).
 * q' is q moved by POV-Ray's turbulence warp (docs/povray-semantics.md 11.1), which reads
 * POV-Ray's noise; without turbulence q' = q.
 *
 * POV-Ray: `gradient <d> frequency f phase p <wave>_wave` with the turbulence (the direction
 * converted to POV-Ray's axes; the dot product is the same in both).
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class GradientPattern final : public Pattern {
  public:
    explicit GradientPattern(const ParamSet& p)
        : m_dir(pov_axes(glm::normalize(p.vec("direction")))),
          m_warp(p, false),
          m_wave(p, Wave::Held::PovBuiltin) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, "gradient"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return at(m_warp(q));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return at(m_warp.around(q, d));
    }

  private:
    // In POV-Ray's axes, where the warp acts; the dot product is the same in both.
    double at(const glm::dvec3& p) const {
        double v = glm::dot(p, m_dir);
        if (v > 1) v = std::fmod(v, 1.0);  // POV-Ray's gradient_pattern
        return m_wave(v);
    }

    glm::dvec3 m_dir;  // in POV-Ray's axes
    PovWarp m_warp;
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
                .with(Turbulence::params())
                .with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(gradient, PatternPlugin, GradientPattern, info)
}  // namespace specula
