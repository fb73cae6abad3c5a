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

/// The ripples and waves plugins: one of the sums above at the pattern-space point in
/// POV-Ray's axes, moved by POV-Ray's turbulence warp, with the pattern's frequency and phase
/// inside the sum and again in the wave step, as POV-Ray applies them. The sources are placed
/// in prepare(), from POV-Ray's noise.
class PovWavePattern : public PovWarpedPattern {
  public:
    using Sum = double (*)(const std::vector<PovWaveSource>&, const glm::dvec3&, double, double);
    PovWavePattern(const ParamSet& p, const char* name, Sum sum)
        : PovWarpedPattern(p, name, true), m_sum(sum) {}
    void prepare(const PatternContext& ctx) override;
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override;

  private:
    Sum m_sum;
    std::vector<PovWaveSource> m_sources;
};

}  // namespace specula
