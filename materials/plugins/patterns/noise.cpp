// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `noise` (pattern): solid noise in [0, 1] with turbulence: Specula's own, or POV-Ray's
 * (its `bozo`, `spotted` and `bumps`).
 *
 *   value = wave(0.5 N(p') + 0.5),  p' = p + turbulence * D(p)      (Specula's noise)
 *   value = wave(Noise_g(p')),      p' = p + turbulence * DTurb(p)  (POV-Ray's)
 *
 * | parameter  | type    | default   | range     | doc                                       |
 * |------------|---------|-----------|-----------|-------------------------------------------|
 * | turbulence | vector  | [0, 0, 0] |           | amount on each axis, or one number (0: none) |
 * | octaves    | integer | 6         | [1, 10]   | octaves of noise summed by the turbulence |
 * | omega      | number  | 0.5       | [0, 10]   | amplitude factor between octaves          |
 * | lambda     | number  | 2         | [1, 16]   | frequency factor between octaves          |
 * | noise      | enum    | specula   |           | specula, povray                           |
 * | noise_generator | integer | 2    | [1, 3]    | POV-Ray's generator (noise "povray")      |
 * | frequency  | number  | 1         |           | repetitions per unit (0: none)            |
 * | phase      | number  | 0         |           | offset added after the frequency          |
 * | wave       | enum    | ramp      |           | ramp, triangle, sine, scallop, cubic, poly      |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * Specula's noise: N is materials/mapping/noise.h's gradient noise, in [-1, 1]; D its vector
 * turbulence (octaves, omega, lambda), which displaces the point as POV-Ray's turbulence warp
 * does. POV-Ray's: Noise_g is its solid noise of generator g and DTurb its DTurbulence
 * (materials/mapping/pov_noise.h), the warp POV-Ray applies (docs/povray-semantics.md 11.1).
 * p is the pattern-space point in POV-Ray's axes (z mirrored). The map is a blend.
 *
 * POV-Ray's `bumps` and `spotted` pigment patterns are bozo's value, Noise_g(p') (POV-Ray
 * evaluates all three alike; tests/validation/pov_patterns_test.cpp checks bumps and spotted
 * against this plugin), so they are this plugin with "noise": "povray". As a normal, bozo and
 * spotted take POV-Ray's slope method and bumps a perturbation of its own: the `bumps` plugin.
 *
 * POV-Ray: with Specula's noise a `function { }` pattern evaluating the same expression with
 * the noise declared once per scene (translator/procedural_sdl.h); with POV-Ray's, the
 * built-in `bozo` with its turbulence and noise_generator.
 */
#include "materials/mapping/noise.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class NoisePattern final : public Pattern {
  public:
    explicit NoisePattern(const ParamSet& p)
        : m_noise(PatternNoise::from(p)),
          m_turb(PatternTurbulence::from(p)),
          m_wave(p, m_noise.povray ? Wave::Held::PovBuiltin : Wave::Held::AsGiven) {
    }  // POV-Ray's bozo
    void prepare(const PatternContext& ctx) override { m_noise.prepare(ctx, "noise"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        glm::dvec3 p = pov_axes(q);
        if (m_noise.povray) {
            p = pov_turbulence_warp(*m_noise.pov, p, m_turb);
            return m_wave(m_noise.pov->noise(p, m_noise.generator));
        }
        if (m_turb.any()) p += m_turb.amount * m_turb.specula.vector(p);
        return m_wave(0.5 * gradient_noise(p) + 0.5);
    }
    // Specula's noise is written as a function, whose turbulence POV-Ray reads at each point.
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction& si) const override {
        if (!m_noise.povray) return value(q + d, si);
        const glm::dvec3 p = pov_turbulence_warp(*m_noise.pov, pov_axes(q), m_turb) + pov_axes(d);
        return m_wave(m_noise.pov->noise(p, m_noise.generator));
    }

  private:
    PatternNoise m_noise;
    PatternTurbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "noise",
        .summary = "Solid noise in [0, 1] with turbulence: Specula's, or POV-Ray's bozo",
        .doc =
            "With Specula's noise a POV-Ray function pattern evaluating the same noise; with "
            "POV-Ray's noise its built-in bozo, whose value POV-Ray's bumps and spotted "
            "share: use this plugin for their pigments, and `bumps` for POV-Ray's bumps "
            "normal.",
        .schema =
            ParamSchema(Turbulence::params()).with(noise_choice_params()).with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(noise, PatternPlugin, NoisePattern, info)
}  // namespace specula
