// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `granite` (pattern): six octaves of creased noise, a grainy stone: Specula's noise, or
 * POV-Ray's granite.
 *
 *   value = wave(sum_{i=0..5} min(|N(4 2^i p')|, 0.5) / 2^i)          (Specula's noise)
 *   value = wave(sum_{i=0..5} t_g(Noise_g(4 2^i p')) / 2^i)            (POV-Ray's)
 *
 * | parameter | type   | default  | range | doc                                  |
 * |-----------|--------|----------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise, noise_generator | | | | as `noise` |
 * | frequency | number | 1        |       | repetitions per unit (0: none)       |
 * | phase     | number | 0        |       | offset added after the frequency     |
 * | wave      | enum   | ramp     |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's granite (docs/povray-semantics.md 11.5): t_1(n) = |0.5 - n| for generator 1 and
 * t_g(n) = min(|1 - 2 n|, 0.5) otherwise, with Noise in [0, 1]. With Specula's noise N in
 * [-1, 1] in place of 2 Noise - 1, t = min(|N|, 0.5) and the value before the wave lies in
 * [0, 0.984375]. p' is the pattern-space point in POV-Ray's axes moved by the turbulence as in
 * `noise`. The map is a blend.
 *
 * POV-Ray: with Specula's noise a `function { }` pattern evaluating the same sum
 * (translator/procedural_sdl.h); with POV-Ray's, the built-in `granite` with its turbulence
 * and noise_generator.
 */
#include <algorithm>
#include <cmath>

#include "materials/mapping/noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class GranitePattern final : public Pattern {
  public:
    explicit GranitePattern(const ParamSet& p)
        : m_noise(PatternNoise::from(p)),
          m_turb(PatternTurbulence::from(p)),
          m_wave(p, m_noise.povray ? Wave::Held::PovBuiltin : Wave::Held::AsGiven) {
    }  // POV-Ray's granite
    void prepare(const PatternContext& ctx) override { m_noise.prepare(ctx, "granite"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        glm::dvec3 p = pov_axes(q);
        if (!m_noise.povray) {
            if (m_turb.any()) p += m_turb.amount * m_turb.specula.vector(p);
            return m_wave(granite(p));
        }
        return pov_granite(pov_turbulence_warp(*m_noise.pov, p, m_turb));
    }
    // Specula's noise is written as a function, whose turbulence POV-Ray reads at each point.
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction& si) const override {
        if (!m_noise.povray) return value(q + d, si);
        return pov_granite(pov_turbulence_warp(*m_noise.pov, pov_axes(q), m_turb) + pov_axes(d));
    }

  private:
    // POV-Ray's granite at p, the warped point in its axes.
    double pov_granite(const glm::dvec3& p) const {
        // POV-Ray's granite_pattern: the octaves at 4 p, 8 p, ..., in its order of operations.
        const glm::dvec3 base = p * 4.0;
        double sum = 0, freq = 1;
        for (int i = 0; i < kGraniteOctaves; ++i, freq *= 2) {
            const double n = m_noise.pov->noise(base * freq, m_noise.generator);
            const double t =
                m_noise.generator == 1 ? std::abs(0.5 - n) : std::min(std::abs(1 - 2 * n), 0.5);
            sum += t / freq;
        }
        return m_wave(sum);
    }

    PatternNoise m_noise;
    PatternTurbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "granite",
        .summary = "Six octaves of creased noise: Specula's, or POV-Ray's granite",
        .doc =
            "With Specula's noise a POV-Ray function pattern evaluating the same sum; with "
            "POV-Ray's noise its built-in granite.",
        .schema =
            ParamSchema(Turbulence::params()).with(noise_choice_params()).with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(granite, PatternPlugin, GranitePattern, info)
}  // namespace specula
