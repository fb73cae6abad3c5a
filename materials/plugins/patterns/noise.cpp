// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `noise` (pattern): Specula's gradient noise, POV-Ray's `bozo` in role.
 *
 *   value = wave(0.5 N(p') + 0.5),  p' = p + turbulence * D(p)
 *
 * | parameter  | type    | default | range     | doc                                       |
 * |------------|---------|---------|-----------|-------------------------------------------|
 * | turbulence | number  | 0       | [0, 1000] | amount of turbulence (0: none)            |
 * | octaves    | integer | 6       | [1, 10]   | octaves of noise summed by the turbulence |
 * | omega      | number  | 0.5     | [0, 1]    | amplitude factor between octaves          |
 * | lambda     | number  | 2       | [1, 16]   | frequency factor between octaves          |
 * | frequency  | number  | 1       |           | repetitions per unit (0: none)            |
 * | phase      | number  | 0       |           | offset added after the frequency          |
 * | wave       | enum    | ramp    |           | ramp, triangle, sine, scallop, cubic      |
 *
 * N is materials/mapping/noise.h's gradient noise, in [-1, 1], so the value before the wave lies in
 * [0, 1]; D is its vector turbulence (octaves, omega, lambda), which displaces the point as
 * POV-Ray's turbulence warp does (docs/povray-semantics.md 11.1), and p is the pattern-space point
 * in POV-Ray's axes (z mirrored). The map is a blend.
 *
 * POV-Ray: a `function { }` pattern evaluating the same expression with the noise declared once
 * per scene (translator/procedural_sdl.h). It is not POV-Ray's `bozo`, whose noise comes from
 * data tables that may not enter this tree (docs/povray-mapping.md).
 */
#include "materials/mapping/noise.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class NoisePattern final : public Pattern {
  public:
    explicit NoisePattern(const ParamSet& p)
        : m_amount(p.number("turbulence")), m_turb(Turbulence::from(p)), m_wave(p) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        glm::dvec3 p = pov_axes(q);
        if (m_amount != 0) p += m_amount * m_turb.vector(p);
        return m_wave(0.5 * gradient_noise(p) + 0.5);
    }

  private:
    double m_amount;
    Turbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "noise",
        .summary = "Specula's gradient noise in [0, 1], with turbulence (POV-Ray's bozo in role)",
        .doc =
            "Exported as a POV-Ray function pattern evaluating Specula's own noise; it does "
            "not reproduce POV-Ray's bozo.",
        .schema = ParamSchema(Turbulence::params()).with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(noise, PatternPlugin, NoisePattern, info)
}  // namespace specula
