// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `wood` (pattern): rings around the z axis, wobbled by turbulence.
 *
 *   a = cycloidal((p_x + D_x) t) + p_x,  b = cycloidal((p_y + D_y) t) + p_y
 *   value = wave(sqrt(a^2 + b^2))
 *
 * | parameter | type   | default  | range | doc                                  |
 * |-----------|--------|----------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda | | | | as `noise`                         |
 * | frequency | number | 1        |       | repetitions per unit (0: none)       |
 * | phase     | number | 0        |       | offset added after the frequency     |
 * | wave      | enum   | triangle |       | ramp, triangle, sine, scallop, cubic |
 *
 * POV-Ray's wood (docs/povray-semantics.md 11.5) with t = turbulence and D Specula's vector
 * turbulence (materials/mapping/noise.h) in place of POV-Ray's DTurbulence; cycloidal(v) = sin(2 pi frac v)
 * as in the waves, p the pattern-space point in POV-Ray's axes. Without turbulence the value is
 * wave(sqrt(p_x^2 + p_y^2)). The default wave is the triangle; the map is a blend.
 *
 * POV-Ray: without turbulence, the built-in `wood frequency f phase p <wave>_wave`; with it,
 * a `function { }` pattern evaluating the same expression (translator/procedural_sdl.h).
 */
#include <cmath>

#include "materials/mapping/noise.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class WoodPattern final : public Pattern {
  public:
    explicit WoodPattern(const ParamSet& p)
        : m_amount(p.number("turbulence")), m_turb(Turbulence::from(p)), m_wave(p) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = pov_axes(q);
        if (m_amount == 0) return m_wave(std::sqrt(p.x * p.x + p.y * p.y));
        const glm::dvec3 d = m_turb.vector(p);
        const double a = Wave::cycloidal((p.x + d.x) * m_amount) + p.x;
        const double b = Wave::cycloidal((p.y + d.y) * m_amount) + p.y;
        return m_wave(std::sqrt(a * a + b * b));
    }

  private:
    double m_amount;
    Turbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "wood",
        .summary =
            "Rings around the z axis wobbled by turbulence (POV-Ray's wood, Specula's "
            "noise)",
        .doc =
            "Without turbulence POV-Ray's built-in wood; with it a function pattern "
            "evaluating Specula's noise.",
        .schema = ParamSchema(Turbulence::params()).with(wave_params("triangle"))};
    return i;
}

}  // namespace
SPECULA_PLUGIN(wood, PatternPlugin, WoodPattern, info)
}  // namespace specula
