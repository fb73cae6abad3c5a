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

namespace {

// One source's share of the ripples and waves normals: the vector from s to p times
// amount / (|p - s| count), where amount is the source's wave already scaled by A; POV-Ray's
// guard makes |p - s| 1 at the source itself.
void add_radial(glm::dvec3& n, const glm::dvec3& p, const glm::dvec3& s, double amount,
                double length, double count) {
    const double k = amount / (length * count);
    n.x += k * (p.x - s.x);
    n.y += k * (p.y - s.y);
    n.z += k * (p.z - s.z);
}

}  // namespace

glm::dvec3 pov_ripples_normal(const std::vector<PovWaveSource>& sources, const glm::dvec3& p,
                              double frequency, double phase, const glm::dvec3& n, double A) {
    glm::dvec3 out = n;
    for (const PovWaveSource& s : sources) {
        const double len = distance(p, s.position);
        add_radial(out, p, s.position, Wave::cycloidal(len * frequency + phase) * A, len,
                   double(sources.size()));
    }
    return out;
}

glm::dvec3 pov_waves_normal(const std::vector<PovWaveSource>& sources, const glm::dvec3& p,
                            double frequency, double phase, const glm::dvec3& n, double A) {
    glm::dvec3 out = n;
    for (const PovWaveSource& s : sources) {
        const double len = distance(p, s.position);
        const double v = Wave::cycloidal(len * frequency * s.frequency + phase);
        add_radial(out, p, s.position, v * A / s.frequency, len, double(sources.size()));
    }
    return out;
}

void PovWavePattern::prepare(const PatternContext& ctx) {
    PovWarpedPattern::prepare(ctx);
    m_sources = pov_wave_sources(*m_warp.noise());
}

double PovWavePattern::value(const glm::dvec3& q, const SurfaceInteraction&) const {
    return m_wave(m_sum(m_sources, point(q), m_wave.frequency, m_wave.phase));
}

}  // namespace specula
