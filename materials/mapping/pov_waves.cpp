// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/pov_waves.h"

#include <algorithm>
#include <cmath>

namespace specula {
namespace {

// The seed of POV-Ray's wave frequencies, -560851967 as 32 bits unsigned.
constexpr std::uint32_t kWaveSeed = 3734115329u;

// |p - s|, 1 where it is 0 (POV-Ray's guard at a source).
double distance(const glm::dvec3& p, const glm::dvec3& s) {
    const double x = p.x - s.x, y = p.y - s.y, z = p.z - s.z;
    const double len = std::sqrt(x * x + y * y + z * z);
    return len == 0.0 ? 1.0 : len;
}

}  // namespace

std::vector<PovWaveSource> pov_wave_sources(const PovNoise& noise, int count) {
    PovRandom r{kWaveSeed};
    std::vector<PovWaveSource> w(std::size_t(std::max(count, 0)));
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 d = noise.dnoise({double(i), 0.0, 0.0});
        // Normalised as POV-Ray's vectors: divided by the length, unless it is 0.
        const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        PovWaveSource& s = w[std::size_t(i)];
        s.position = len != 0 ? glm::dvec3(d.x / len, d.y / len, d.z / len) : d;
        s.frequency = double(r.next()) * 0.000030518509476 + 0.01;
    }
    return w;
}

double pov_ripples(const std::vector<PovWaveSource>& sources, const glm::dvec3& p, double frequency,
                   double phase) {
    double sum = 0.0;
    for (const PovWaveSource& s : sources)
        sum += Wave::cycloidal(distance(p, s.position) * frequency + phase);
    return 0.5 * (1.0 + sum / double(sources.size()));
}

double pov_waves(const std::vector<PovWaveSource>& sources, const glm::dvec3& p, double frequency,
                 double phase) {
    double sum = 0.0;
    for (const PovWaveSource& s : sources)
        sum += Wave::cycloidal(distance(p, s.position) * frequency * s.frequency + phase) /
               s.frequency;
    return 0.2 * (2.5 + sum / double(sources.size()));
}

void PovWavePattern::prepare(const PatternContext& ctx) {
    PovWarpedPattern::prepare(ctx);
    m_sources = pov_wave_sources(*m_warp.noise());
}

double PovWavePattern::value(const glm::dvec3& q, const SurfaceInteraction&) const {
    return m_wave(m_sum(m_sources, point(q), m_wave.frequency, m_wave.phase));
}

}  // namespace specula
