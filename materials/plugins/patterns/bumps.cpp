// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `bumps` (pattern): POV-Ray's bumps, whose value is bozo's and whose normal is POV-Ray's
 * vector noise.
 *
 *   value = wave(Noise_g(p))
 *   N'    = N + A DNoise(p)                           (as a normal with method "povray")
 *
 * | parameter | type   | default | range | doc                                  |
 * |-----------|--------|---------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise_generator | | | | as `noise`   |
 * | frequency | number | 1       |       | repetitions per unit (0: none)       |
 * | phase     | number | 0       |       | offset added after the frequency     |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * The value is POV-Ray's bumps pigment, the same as bozo's (the `noise` plugin with "noise":
 * "povray"): POV-Ray's noise of generator g at p, the pattern-space point in POV-Ray's axes
 * moved by POV-Ray's turbulence warp (docs/povray-semantics.md 11.1). As a POV-Ray normal it is
 * not the slope of that value: POV-Ray adds its DNoise at p, times the bump_size A, to the
 * normal (materials/mapping/pov_normals.h, docs/povray-semantics.md 10.3); the generator,
 * frequency, phase and wave do not enter it. The map is a blend.
 *
 * POV-Ray: `bumps` with its turbulence, noise_generator, frequency, phase and wave;
 * `normal { bumps A }`.
 */
#include "materials/mapping/pov_normals.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class BumpsPattern final : public PovWarpedPattern, public PovNormalForm {
  public:
    explicit BumpsPattern(const ParamSet& p) : PovWarpedPattern(p, "bumps", true) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return m_wave(m_warp.noise()->noise(point(q), m_warp.generator()));
    }
    const PovNormalForm* pov_normal() const override { return this; }
    glm::dvec3 perturb(const glm::dvec3& q, const glm::dvec3& n, double A) const override {
        return pov_bumps_normal(*m_warp.noise(), point(q), n, A);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "bumps",
        .summary = "POV-Ray's bumps: bozo's value, and POV-Ray's vector noise as a normal",
        .doc = "POV-Ray's built-in bumps; as a normal, POV-Ray's own perturbation.",
        .schema = pov_warped_schema({}, true)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(bumps, PatternPlugin, BumpsPattern, info)
}  // namespace specula
