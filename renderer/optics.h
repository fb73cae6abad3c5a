// SPDX-License-Identifier: Apache-2.0
// Mirror reflection and Snell refraction of a ray direction, as POV-Ray computes them
// (docs/povray-semantics.md 5, 6), kept apart so the tests can check them against the closed forms.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "materials/mapping/bump.h"

namespace specula {

/// d reflected about the unit normal N: d - 2 (d.N) N.
inline glm::vec3 reflect_dir(const glm::vec3& d, const glm::vec3& N) {
    return glm::normalize(d - 2.0f * glm::dot(d, N) * N);
}

/// N turned to face the incoming direction d (N itself when d.N <= 0). The viewer-facing
/// normal always does; a perturbed one may not, and POV-Ray's ComputeRefraction turns it so.
inline glm::vec3 facing(const glm::vec3& d, const glm::vec3& N) {
    return glm::dot(d, N) <= 0.0f ? N : -N;
}

/// Whether d meets the surface of unit normal N (facing d) beyond the critical angle for
/// eta = n_here / n_beyond: Heckbert's 1 + eta^2 (n^2 - 1) < 0 with n = -d.N, the test
/// refract_dir makes.
inline bool totally_reflects(const glm::vec3& d, const glm::vec3& N, float eta) {
    const float n = -glm::dot(d, N);
    return 1.0f + eta * eta * (n * n - 1.0f) < 0.0f;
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

/// The mirror direction of d at a surface of unit shading normal N: about the perturbed normal,
/// folded back over the surface about `raw` (the unperturbed normal facing the viewer) where
/// it would dive below it, as POV-Ray's ComputeReflection, when the surface is `bumped`;
/// plain reflection about N otherwise.
inline glm::vec3 mirror_dir(const glm::vec3& d, const glm::vec3& N, bool bumped,
                            const glm::vec3& raw) {
    return bumped ? glm::vec3(bumped_reflection(glm::dvec3(d), glm::dvec3(N), glm::dvec3(raw)))
                  : reflect_dir(d, N);
}

}  // namespace specula
