// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7's ripples and waves pigment patterns: sums of circular waves from sources that
// POV-Ray places from its noise when a render starts (docs/povray-semantics.md 11.5).
// Reimplemented from the algorithm, in double, with POV-Ray's order of operations.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "materials/mapping/pov_noise.h"
#include "materials/mapping/pov_pattern.h"

namespace specula {

/// A wave source: a point on the unit sphere and, for waves, a frequency factor in
/// [0.01, 1.01].
struct PovWaveSource {
    glm::dvec3 position{0.0};
    double frequency = 1;
};

/// POV-Ray's number_of_waves by default (a global setting there).
inline constexpr int kPovNumberOfWaves = 10;

/// The sources POV-Ray places: the i-th is DNoise(i, 0, 0) normalised, its frequency drawn
/// from the table generator (PovRandom) started at a fixed seed. They read the noise table.
std::vector<PovWaveSource> pov_wave_sources(const PovNoise& noise, int count = kPovNumberOfWaves);

/// POV-Ray's ripples: 0.5 (1 + mean_i cycloidal(|p - s_i| frequency + phase)).
double pov_ripples(const std::vector<PovWaveSource>& sources, const glm::dvec3& p, double frequency,
                   double phase);
/// POV-Ray's waves: 0.2 (2.5 + mean_i cycloidal(|p - s_i| frequency f_i + phase) / f_i).
double pov_waves(const std::vector<PovWaveSource>& sources, const glm::dvec3& p, double frequency,
                 double phase);

/// POV-Ray's ripples normal (docs/povray-semantics.md 10.3): n plus, for each source, the unit
/// vector from it to p times A cycloidal(|p - s_i| frequency + phase) / count. Not the slope
/// of pov_ripples: the sine, not its derivative, tilts the normal. Unnormalised.
glm::dvec3 pov_ripples_normal(const std::vector<PovWaveSource>& sources, const glm::dvec3& p,
                              double frequency, double phase, const glm::dvec3& n, double A);
/// POV-Ray's waves normal: as pov_ripples_normal with each source's frequency factor f_i inside
/// the sine and amplitude A / f_i.
glm::dvec3 pov_waves_normal(const std::vector<PovWaveSource>& sources, const glm::dvec3& p,
                            double frequency, double phase, const glm::dvec3& n, double A);

/// The ripples and waves plugins: one of the sums above at the pattern-space point in
/// POV-Ray's axes, moved by POV-Ray's turbulence warp, with the pattern's frequency and phase
/// inside the sum and again in the wave step, as POV-Ray applies them. The sources are placed
/// in prepare(), from POV-Ray's noise. As a POV-Ray normal each has its own perturbation, with
/// the frequency and phase inside the sum only (POV-Ray's wave step is not applied).
class PovWavePattern : public PovWarpedPattern, public PovNormalForm {
  public:
    using Sum = double (*)(const std::vector<PovWaveSource>&, const glm::dvec3&, double, double);
    using Normal = glm::dvec3 (*)(const std::vector<PovWaveSource>&, const glm::dvec3&, double,
                                  double, const glm::dvec3&, double);
    PovWavePattern(const ParamSet& p, const char* name, Sum sum, Normal normal)
        : PovWarpedPattern(p, name, true), m_sum(sum), m_normal(normal) {}
    void prepare(const PatternContext& ctx) override;
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override;
    const PovNormalForm* pov_normal() const override { return this; }
    glm::dvec3 perturb(const glm::dvec3& q, const glm::dvec3& n, double A) const override {
        return m_normal(m_sources, point(q), m_wave.frequency, m_wave.phase, n, A);
    }

  private:
    Sum m_sum;
    Normal m_normal;
    std::vector<PovWaveSource> m_sources;
};

}  // namespace specula
