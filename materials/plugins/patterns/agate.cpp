// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `agate` (pattern): banded stone, layers along z bent by turbulence: POV-Ray's agate.
 *
 *   value = wave(clamp(0.5 (cycloidal(1.3 a T(p') + 1.1 p'_z) + 1), 0, 1)^0.77)
 *
 * | parameter  | type   | default | range         | doc                                   |
 * |------------|--------|---------|---------------|---------------------------------------|
 * | agate_turb | number | 1       |               | a, the weight of the turbulence inside |
 * | turbulence, octaves, omega, lambda, noise_generator, frequency, phase, wave, exponent | | | | as `granite` |
 *
 * POV-Ray's agate (docs/povray-semantics.md 11.5), which always reads POV-Ray's noise: T is
 * its Turbulence with the octaves, omega, lambda and noise generator given (11.4), summed
 * whether or not there is a turbulence amount; the amount, when given, also warps the point as
 * for every POV-Ray pattern (11.1), and p' is the pattern-space point in POV-Ray's axes (z
 * mirrored) so moved. cycloidal(v) = sin(2 pi frac v). POV-Ray keeps agate_turb in single
 * precision, and so does this plugin. The wave step is POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `agate agate_turb a` with its turbulence (written even when the amount is 0, for
 * the octaves, omega and lambda), noise_generator, frequency, phase and wave.
 */
#include <algorithm>
#include <cmath>
#include <limits>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class AgatePattern final : public Pattern {
  public:
    explicit AgatePattern(const ParamSet& p)
        : m_scale(float(p.number("agate_turb"))),
          m_warp(p, true),
          m_wave(p, Wave::Held::PovBuiltin) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, "agate"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return at(m_warp(q));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return at(m_warp.around(q, d));
    }

  private:
    // The value at p, the warped point in POV-Ray's axes; its own turbulence is read there.
    double at(const glm::dvec3& p) const {
        const double t = m_scale * m_warp.turbulence(p);
        const double v = 0.5 * (Wave::cycloidal(1.3 * t + 1.1 * p.z) + 1.0);
        return m_wave(v < 0 ? 0 : std::pow(std::min(1.0, v), 0.77));
    }

    double m_scale;  // agate_turb as POV-Ray stores it, a float
    PovWarp m_warp;
    Wave m_wave;
};

const PluginInfo& info() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "agate",
        .summary = "Banded stone, layers along z bent by POV-Ray's turbulence: its agate",
        .doc =
            "POV-Ray `agate` with agate_turb, its turbulence, noise_generator, frequency, "
            "phase and wave; always on POV-Ray's noise.",
        .schema = ParamSchema{number("agate_turb", 1, -kInf, kInf,
                                     "weight of POV-Ray's turbulence inside the pattern")}
                      .with(Turbulence::params())
                      .with({noise_generator_param()})
                      .with(wave_params())};
    return i;
}

}  // namespace
SPECULA_PLUGIN(agate, PatternPlugin, AgatePattern, info)
}  // namespace specula
