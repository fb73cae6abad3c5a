// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `dents` (pattern): POV-Ray's dents as a value, the cube of POV-Ray's noise.
 *
 *   value = wave(Noise_g(p)^3)
 *
 * | parameter | type   | default | range | doc                                  |
 * |-----------|--------|---------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise_generator | | | | as `noise`   |
 * | frequency | number | 1       |       | repetitions per unit (0: none)       |
 * | phase     | number | 0       |       | offset added after the frequency     |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's dents_pattern (docs/povray-semantics.md 11.5), n n n of its noise of generator g
 * at p, the pattern-space point in POV-Ray's axes moved by POV-Ray's turbulence warp
 * (docs/povray-semantics.md 11.1). This is the pigment pattern. The map is a blend.
 *
 * As a POV-Ray normal (method "povray") it has POV-Ray's own perturbation, not the slope of
 * this value (materials/mapping/pov_normals.h, docs/povray-semantics.md 10.3):
 *
 *   N' = N + A Noise_g(p)^3 DNoise(p)
 *
 * with A the bump_size; the frequency, phase and wave do not enter it.
 *
 * POV-Ray: `dents` with its turbulence, noise_generator, frequency, phase and wave;
 * `normal { dents A }`.
 */
#include "materials/mapping/pov_normals.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class DentsPattern final : public PovWarpedPattern, public PovNormalForm {
  public:
    explicit DentsPattern(const ParamSet& p) : PovWarpedPattern(p, "dents", true) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const double n = m_warp.noise()->noise(point(q), m_warp.generator());
        return m_wave(n * n * n);
    }
    const PovNormalForm* pov_normal() const override { return this; }
    glm::dvec3 perturb(const glm::dvec3& q, const glm::dvec3& n, double A) const override {
        return pov_dents_normal(*m_warp.noise(), m_warp.generator(), point(q), n, A);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{.kind = PluginKind::Pattern,
                              .name = "dents",
                              .summary = "POV-Ray's dents as a value: the cube of its noise",
                              .doc = "POV-Ray's built-in dents (the pigment pattern).",
                              .schema = pov_warped_schema({}, true)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(dents, PatternPlugin, DentsPattern, info)
}  // namespace specula
