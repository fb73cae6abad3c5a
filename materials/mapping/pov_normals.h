// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7's dedicated normal perturbations of its noise-based normal patterns `bumps`,
// `dents` and `wrinkles` (docs/povray-semantics.md 10.3): POV-Ray does not take the slope of
// these patterns' values but adds a vector of its noise to the normal. Each is a pure function
// of the warped point p and the unit normal n, both in POV-Ray's axes and pattern space, and
// the amplitude A (bump_size, which POV-Ray holds in single precision); each returns the
// perturbed normal unnormalised, with POV-Ray's order of operations. The wave-based ones,
// ripples and waves, are in materials/mapping/pov_waves.h beside their wave sources.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

#include "materials/mapping/pov_noise.h"

namespace specula {

/// POV-Ray's bumps normal: n + A DNoise(p). DNoise is the same for every noise_generator.
inline glm::dvec3 pov_bumps_normal(const PovNoise& noise, const glm::dvec3& p, const glm::dvec3& n,
                                   double A) {
    const glm::dvec3 d = noise.dnoise(p);
    return {n.x + A * d.x, n.y + A * d.y, n.z + A * d.z};
}

/// POV-Ray's dents normal: n + (Noise_g(p)^3 A) DNoise(p): bumps' vector, strong where the
/// noise of generator g is high.
inline glm::dvec3 pov_dents_normal(const PovNoise& noise, int generator, const glm::dvec3& p,
                                   const glm::dvec3& n, double A) {
    const double v = noise.noise(p, generator);
    const double s = v * v * v * A;
    const glm::dvec3 d = noise.dnoise(p);
    return {n.x + s * d.x, n.y + s * d.y, n.z + s * d.z};
}

/// POV-Ray's wrinkles normal: n + A sum_{i=0..9} |DNoise(2^i p)| / 2^i, the absolute value
/// taken per component, so every octave pushes the normal towards (+1, +1, +1).
inline glm::dvec3 pov_wrinkles_normal(const PovNoise& noise, const glm::dvec3& p,
                                      const glm::dvec3& n, double A) {
    // POV-Ray's wrinkles normal sums ten octaves, independent of the turbulence's.
    constexpr int kOctaves = 10;
    glm::dvec3 sum(0.0);
    double scale = 1.0;
    for (int i = 0; i < kOctaves; ++i, scale *= 2.0) {
        const glm::dvec3 d = noise.dnoise({p.x * scale, p.y * scale, p.z * scale});
        sum.x += std::abs(d.x / scale);
        sum.y += std::abs(d.y / scale);
        sum.z += std::abs(d.z / scale);
    }
    return {n.x + A * sum.x, n.y + A * sum.y, n.z + A * sum.z};
}

}  // namespace specula
