// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `wood` (pattern): rings around the z axis, wobbled by turbulence.
 *
 *   a = cycloidal((p_x + D_x) t_x) + p_x,  b = cycloidal((p_y + D_y) t_y) + p_y
 *   value = wave(sqrt(a^2 + b^2))
 *
 * | parameter | type   | default  | range | doc                                  |
 * |-----------|--------|----------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise, noise_generator | | | | as `noise` |
 * | frequency | number | 1        |       | repetitions per unit (0: none)       |
 * | phase     | number | 0        |       | offset added after the frequency     |
 * | wave      | enum   | triangle |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's wood (docs/povray-semantics.md 11.5) with t = turbulence and D the vector
 * turbulence: Specula's (materials/mapping/noise.h) or POV-Ray's DTurbulence
 * (materials/mapping/pov_noise.h); cycloidal(v) = sin(2 pi frac v) as in the waves, p the
 * pattern-space point in POV-Ray's axes. Without turbulence the value is
 * wave(sqrt(p_x^2 + p_y^2)). The default wave is the triangle; the map is a blend.
 *
 * POV-Ray: without turbulence or with POV-Ray's noise, the built-in `wood` with its
 * turbulence, frequency, phase and wave; with Specula's noise and turbulence, a `function { }`
 * pattern evaluating the same expression (translator/procedural_sdl.h).
 */
#include <cmath>

#include "materials/mapping/noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class WoodPattern final : public Pattern {
  public:
    explicit WoodPattern(const ParamSet& p)
        : m_noise(PatternNoise::from(p)),
          m_turb(PatternTurbulence::from(p)),
          // As POV-Ray's wood holds them, but for the function written for Specula's noise
          // with turbulence, which holds them in double.
          m_wave(p,
                 m_noise.povray || !m_turb.any() ? Wave::Held::PovBuiltin : Wave::Held::AsGiven) {
        m_noise.povray = m_noise.povray && m_turb.any();  // no noise read otherwise
    }
    void prepare(const PatternContext& ctx) override { m_noise.prepare(ctx, "wood"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = pov_axes(q);
        if (!m_turb.any()) return m_wave(std::sqrt(p.x * p.x + p.y * p.y));
        const glm::dvec3 d =
            m_noise.povray ? m_noise.pov->dturbulence(p, m_turb.pov) : m_turb.specula.vector(p);
        const double a = Wave::cycloidal((p.x + d.x) * m_turb.amount.x) + p.x;
        const double b = Wave::cycloidal((p.y + d.y) * m_turb.amount.y) + p.y;
        return m_wave(std::sqrt(a * a + b * b));
    }

  private:
    PatternNoise m_noise;
    PatternTurbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "wood",
        .summary = "Rings around the z axis wobbled by turbulence: POV-Ray's wood, on either noise",
        .doc =
            "POV-Ray's built-in wood, with its own turbulence on POV-Ray's noise; with "
            "Specula's noise and turbulence a function pattern evaluating that noise.",
        .schema = ParamSchema(Turbulence::params())
                      .with(noise_choice_params())
                      .with(wave_params("triangle"))};
    return i;
}

}  // namespace
SPECULA_PLUGIN(wood, PatternPlugin, WoodPattern, info)
}  // namespace specula
