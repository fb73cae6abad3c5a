// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `marble` (pattern): bands along x, bent by turbulence.
 *
 *   value = wave(p_x + turbulence * T(p))
 *
 * | parameter | type   | default  | range | doc                                  |
 * |-----------|--------|----------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda | | | | as `noise`                         |
 * | frequency | number | 1        |       | repetitions per unit (0: none)       |
 * | phase     | number | 0        |       | offset added after the frequency     |
 * | wave      | enum   | triangle |       | ramp, triangle, sine, scallop, cubic |
 *
 * POV-Ray's marble (docs/povray-semantics.md 11.5) with Specula's scalar turbulence T
 * (materials/mapping/noise.h: sum of omega^i |N(lambda^i p)|) in place of POV-Ray's; p is the pattern-space
 * point in POV-Ray's axes. As in POV-Ray the turbulence acts inside the pattern, not as a
 * displacement, and the default wave is the triangle. The map is a blend.
 *
 * POV-Ray: without turbulence, the built-in `marble frequency f phase p <wave>_wave` (no noise
 * involved); with it, a `function { }` pattern evaluating the same expression
 * (translator/procedural_sdl.h).
 */
#include "materials/mapping/noise.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class MarblePattern final : public Pattern {
  public:
    explicit MarblePattern(const ParamSet& p)
        : m_amount(p.number("turbulence")), m_turb(Turbulence::from(p)), m_wave(p) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = pov_axes(q);
        return m_wave(m_amount == 0 ? p.x : p.x + m_amount * m_turb.scalar(p));
    }

  private:
    double m_amount;
    Turbulence m_turb;
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "marble",
        .summary = "Bands along x bent by turbulence (POV-Ray's marble, Specula's noise)",
        .doc =
            "Without turbulence POV-Ray's built-in marble; with it a function pattern "
            "evaluating Specula's noise.",
        .schema = ParamSchema(Turbulence::params()).with(wave_params("triangle"))};
    return i;
}

}  // namespace
SPECULA_PLUGIN(marble, PatternPlugin, MarblePattern, info)
}  // namespace specula
