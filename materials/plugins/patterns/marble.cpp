// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `marble` (pattern): bands along x, bent by turbulence.
 *
 *   value = wave(p_x + turbulence_x * T(p))
 *
 * | parameter | type   | default  | range | doc                                  |
 * |-----------|--------|----------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise, noise_generator | | | | as `noise` |
 * | frequency | number | 1        |       | repetitions per unit (0: none)       |
 * | phase     | number | 0        |       | offset added after the frequency     |
 * | wave      | enum   | triangle |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's marble (docs/povray-semantics.md 11.5). T is the scalar turbulence: Specula's
 * (materials/mapping/noise.h: sum of omega^i |N(lambda^i p)|) or POV-Ray's Turbulence with
 * its noise generator (materials/mapping/pov_noise.h); p is the pattern-space point in
 * POV-Ray's axes. As in POV-Ray the turbulence acts inside the pattern, not as a displacement,
 * only its x amount counts, and the default wave is the triangle. The map is a blend.
 *
 * POV-Ray: without turbulence or with POV-Ray's noise, the built-in `marble` with its
 * turbulence, frequency, phase and wave; with Specula's noise and turbulence, a
 * `function { }` pattern evaluating the same expression (translator/procedural_sdl.h).
 */
#include "materials/mapping/noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class MarblePattern final : public Pattern {
  public:
    explicit MarblePattern(const ParamSet& p)
        : m_noise(PatternNoise::from(p)),
          m_turb(PatternTurbulence::from(p)),
          // As POV-Ray's marble holds them, but for the function written for Specula's noise
          // with turbulence, which holds them in double.
          m_wave(p, m_noise.povray || m_turb.amount.x == 0 ? Wave::Held::PovBuiltin
                                                           : Wave::Held::AsGiven) {
        m_noise.povray = m_noise.povray && m_turb.amount.x != 0;  // no noise read otherwise
    }
    void prepare(const PatternContext& ctx) override { m_noise.prepare(ctx, "marble"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = pov_axes(q);
        const double a = m_turb.amount.x;
        if (a == 0) return m_wave(p.x);
        if (m_noise.povray)
            return m_wave(p.x + a * m_noise.pov->turbulence(p, m_turb.pov, m_noise.generator));
        return m_wave(p.x + a * m_turb.specula.scalar(p));
    }

  private:
    PatternNoise m_noise;
    PatternTurbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "marble",
        .summary = "Bands along x bent by turbulence: POV-Ray's marble, on either noise",
        .doc =
            "POV-Ray's built-in marble, with its own turbulence on POV-Ray's noise; with "
            "Specula's noise and turbulence a function pattern evaluating that noise.",
        .schema = ParamSchema(Turbulence::params())
                      .with(noise_choice_params())
                      .with(wave_params("triangle"))};
    return i;
}

}  // namespace
SPECULA_PLUGIN(marble, PatternPlugin, MarblePattern, info)
}  // namespace specula
