// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `wrinkles` (pattern): POV-Ray's wrinkles as a value, ten octaves of POV-Ray's noise.
 *
 *   value = wave(sum_{i=0..9} t(Noise_g(2^i p)) / 2^i / 2)
 *
 * | parameter | type   | default | range | doc                                  |
 * |-----------|--------|---------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda, noise_generator | | | | as `noise`   |
 * | frequency | number | 1       |       | repetitions per unit (0: none)       |
 * | phase     | number | 0       |       | offset added after the frequency     |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * POV-Ray's wrinkles_pattern (docs/povray-semantics.md 11.5): t(n) = n for generator 1 and
 * clamp(2 n - 0.5, 0, 1) otherwise, each octave clamped (unlike POV-Ray's Turbulence, which
 * clamps only the first). Its own octaves, 2 and 0.5, are fixed; the turbulence parameters
 * are POV-Ray's turbulence warp on p, the pattern-space point in POV-Ray's axes
 * (docs/povray-semantics.md 11.1). This is the pigment pattern. The map is a blend.
 *
 * As a POV-Ray normal (method "povray") it has POV-Ray's own perturbation, not the slope of
 * this value (materials/mapping/pov_normals.h, docs/povray-semantics.md 10.3):
 *
 *   N' = N + A sum_{i=0..9} |DNoise(2^i p)| / 2^i      (the absolute value per component)
 *
 * with A the bump_size; the noise_generator, frequency, phase and wave do not enter it.
 *
 * POV-Ray: `wrinkles` with its turbulence, noise_generator, frequency, phase and wave;
 * `normal { wrinkles A }`.
 */
#include <algorithm>

#include "materials/mapping/pov_normals.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// POV-Ray's wrinkles sums ten octaves.
constexpr int kWrinklesOctaves = 10;

class WrinklesPattern final : public PovWarpedPattern, public PovNormalForm {
  public:
    explicit WrinklesPattern(const ParamSet& p) : PovWarpedPattern(p, "wrinkles", true) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = point(q);
        const int g = m_warp.generator();
        const auto octave = [&](const glm::dvec3& at) {
            const double n = m_warp.noise()->noise(at, g);
            return g > 1 ? std::min(std::max(n * 2.0 - 0.5, 0.0), 1.0) : n;
        };
        double v = octave(p), lambda = 2.0, omega = 0.5;
        for (int i = 1; i < kWrinklesOctaves; ++i) {
            v += omega * octave({p.x * lambda, p.y * lambda, p.z * lambda});
            lambda *= 2.0;
            omega *= 0.5;
        }
        return m_wave(v / 2.0);
    }
    const PovNormalForm* pov_normal() const override { return this; }
    glm::dvec3 perturb(const glm::dvec3& q, const glm::dvec3& n, double A) const override {
        return pov_wrinkles_normal(*m_warp.noise(), point(q), n, A);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{.kind = PluginKind::Pattern,
                              .name = "wrinkles",
                              .summary = "POV-Ray's wrinkles as a value: ten octaves of its noise",
                              .doc = "POV-Ray's built-in wrinkles (the pigment pattern).",
                              .schema = pov_warped_schema({}, true)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(wrinkles, PatternPlugin, WrinklesPattern, info)
}  // namespace specula
