// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `ripples` (pattern): POV-Ray's ripples as a value, concentric waves from ten sources.
 *
 *   value = wave(0.5 (1 + mean_i cycloidal(|p - s_i| frequency + phase)))
 *
 * | parameter | type   | default | range | doc                                      |
 * |-----------|--------|---------|-------|------------------------------------------|
 * | turbulence, octaves, omega, lambda | | | | as `noise`                         |
 * | frequency | number | 1       |       | the waves per unit, and the wave step's  |
 * | phase     | number | 0       |       | the waves' phase, and the wave step's    |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly     |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's ripples_pattern (docs/povray-semantics.md 11.5): cycloidal(v) = sin(2 pi frac v);
 * the sources s_i lie on the unit sphere where POV-Ray places them from its noise (DNoise at
 * (i, 0, 0); materials/mapping/pov_waves.h), so the pattern reads POV-Ray's noise even without
 * turbulence. The frequency and phase act twice, inside the sum and in the wave step, as in
 * POV-Ray. p is the pattern-space point in POV-Ray's axes moved by POV-Ray's turbulence warp
 * (docs/povray-semantics.md 11.1). POV-Ray's global number_of_waves is its default, 10. This is
 * the pigment pattern. The map is a blend.
 *
 * As a POV-Ray normal (method "povray") it has POV-Ray's own perturbation, not the slope of
 * this value (materials/mapping/pov_waves.h, docs/povray-semantics.md 10.3):
 *
 *   N' = N + A/10 sum_i cycloidal(|p - s_i| frequency + phase) (p - s_i) / |p - s_i|
 *
 * with A the bump_size, the frequency and phase once (no wave step).
 *
 * POV-Ray: `ripples` with its turbulence, frequency, phase and wave; `normal { ripples A }`.
 */
#include "materials/mapping/pov_waves.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class RipplesPattern final : public PovWavePattern {
  public:
    explicit RipplesPattern(const ParamSet& p)
        : PovWavePattern(p, "ripples", pov_ripples, pov_ripples_normal) {}
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "ripples",
        .summary = "POV-Ray's ripples as a value: concentric waves from ten sources",
        .doc = "POV-Ray's built-in ripples (the pigment pattern).",
        .schema = pov_warped_schema({}, false)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(ripples, PatternPlugin, RipplesPattern, info)
}  // namespace specula
