// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `waves` (pattern): POV-Ray's waves as a value, waves of ten frequencies from ten
 * sources.
 *
 *   value = wave(0.2 (2.5 + mean_i cycloidal(|p - s_i| frequency f_i + phase) / f_i))
 *
 * | parameter | type   | default | range | doc                                      |
 * |-----------|--------|---------|-------|------------------------------------------|
 * | turbulence, octaves, omega, lambda | | | | as `noise`                         |
 * | frequency | number | 1       |       | the waves per unit, and the wave step's  |
 * | phase     | number | 0       |       | the waves' phase, and the wave step's    |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly     |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's waves_pattern (docs/povray-semantics.md 11.5): as `ripples`, each source s_i with
 * its own frequency factor f_i (0.17 to 0.99 for the ten POV-Ray places; materials/mapping/
 * pov_waves.h) and amplitude 1/f_i, so the slow sources dominate; the value lies in
 * [0.053, 0.947]. It reads POV-Ray's noise even without turbulence. The frequency and phase
 * act twice, inside the sum and in the wave step, as in POV-Ray. p is the pattern-space point
 * in POV-Ray's axes moved by POV-Ray's turbulence warp. This is the pigment pattern. The map is
 * a blend.
 *
 * As a POV-Ray normal (method "povray") it has POV-Ray's own perturbation, not the slope of
 * this value (materials/mapping/pov_waves.h, docs/povray-semantics.md 10.3):
 *
 *   N' = N + A/10 sum_i cycloidal(|p - s_i| frequency f_i + phase) / f_i (p - s_i) / |p - s_i|
 *
 * with A the bump_size, the frequency and phase once (no wave step).
 *
 * POV-Ray: `waves` with its turbulence, frequency, phase and wave; `normal { waves A }`.
 */
#include "materials/mapping/pov_waves.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class WavesPattern final : public PovWavePattern {
  public:
    explicit WavesPattern(const ParamSet& p)
        : PovWavePattern(p, "waves", pov_waves, pov_waves_normal) {}
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "waves",
        .summary = "POV-Ray's waves as a value: waves of ten frequencies from ten sources",
        .doc = "POV-Ray's built-in waves (the pigment pattern).",
        .schema = pov_warped_schema({}, false)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(waves, PatternPlugin, WavesPattern, info)
}  // namespace specula
