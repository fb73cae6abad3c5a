// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `granite` (pattern): six octaves of creased noise, a grainy stone.
 *
 *   value = wave(sum_{i=0..5} min(|N(4 2^i p)|, 0.5) / 2^i)
 *
 * | parameter | type   | default | range | doc                                  |
 * |-----------|--------|---------|-------|--------------------------------------|
 * | frequency | number | 1       |       | repetitions per unit (0: none)       |
 * | phase     | number | 0       |       | offset added after the frequency     |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic |
 *
 * POV-Ray's granite (docs/povray-semantics.md 11.5: t_i = min(|1 - 2 Noise|, 0.5) with Noise in [0,
 * 1]) with Specula's noise N in [-1, 1] in place of 2 Noise - 1, so t_i = min(|N|, 0.5) and the
 * value before the wave lies in [0, 0.984375]; p is the pattern-space point in POV-Ray's axes.
 * The map is a blend.
 *
 * POV-Ray: a `function { }` pattern evaluating the same sum (translator/procedural_sdl.h); it
 * does not reproduce POV-Ray's own granite, whose noise comes from data tables that may not
 * enter this tree (docs/povray-mapping.md).
 */
#include "materials/mapping/noise.h"
#include "materials/mapping/wave.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class GranitePattern final : public Pattern {
  public:
    explicit GranitePattern(const ParamSet& p) : m_wave(p) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return m_wave(granite(pov_axes(q)));
    }

  private:
    Wave m_wave;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "granite",
        .summary = "Six octaves of creased noise (POV-Ray's granite, Specula's noise)",
        .doc =
            "Exported as a POV-Ray function pattern evaluating Specula's own noise; it does "
            "not reproduce POV-Ray's granite.",
        .schema = ParamSchema(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(granite, PatternPlugin, GranitePattern, info)
}  // namespace specula
