// SPDX-License-Identifier: Apache-2.0
// Mirror reflection and Snell refraction of a ray direction, as POV-Ray computes them
// (POVRAY.md 5, 6), kept apart so the tests can check them against the closed forms.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

namespace specula {

/// d reflected about the unit normal N: d - 2 (d.N) N.
inline glm::vec3 reflect_dir(const glm::vec3& d, const glm::vec3& N) {
    return glm::normalize(d - 2.0f * glm::dot(d, N) * N);
}

/// Heckbert's refraction of the unit direction d through a surface whose unit normal N faces
/// the incoming ray, with eta = n_here / n_beyond. Returns false under total internal
/// reflection (sin theta_t > 1); else sets T, the unit transmitted direction, for which
/// n_here sin theta_i = n_beyond sin theta_t.
inline bool refract_dir(const glm::vec3& d, const glm::vec3& N, float eta, glm::vec3& T) {
    const float n = -glm::dot(d, N);
    const float t = 1.0f + eta * eta * (n * n - 1.0f);
    if (t < 0.0f) return false;
    T = glm::normalize(eta * d + (eta * n - std::sqrt(t)) * N);
    return true;
}

}  // namespace specula
