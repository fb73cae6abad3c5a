// SPDX-License-Identifier: Apache-2.0
// Ray differentials (Igehy, "Tracing Ray Differentials", SIGGRAPH 1999): how a ray's origin
// and direction change from one pixel to the next, carried through transfer to a surface,
// mirror reflection and refraction, so that each hit knows its footprint dP/dx, dP/dy (what
// texture filters integrate over). Pure functions, tested against finite differences of the
// exact rays in tests/renderer/differentials_test.cpp.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace specula {

/// The derivatives of a ray's origin and unit direction per pixel step in x and in y.
struct RayDifferential {
    glm::vec3 dOdx{0.0f}, dOdy{0.0f}, dDdx{0.0f}, dDdy{0.0f};
};

/// The derivative of the unit vector d/|d| when the unnormalised d changes by dd.
inline glm::vec3 normalized_derivative(const glm::vec3& d, const glm::vec3& dd) {
    const float len2 = glm::dot(d, d);
    return (len2 * dd - glm::dot(d, dd) * d) / (len2 * std::sqrt(len2));
}

/// The camera ray through pixel position (px, py) is norm(direction + x0 right + y0 up), x0 =
/// px/W - 1/2, y0 = 1/2 - py/H (materials/model/camera.h): one pixel step changes the unnormalised
/// direction by right/W and -up/H. The origin does not move (a pinhole).
inline RayDifferential camera_differential(const glm::vec3& d, const glm::vec3& right,
                                           const glm::vec3& up, int width, int height) {
    RayDifferential r;
    r.dDdx = normalized_derivative(d, right / float(width));
    r.dDdy = normalized_derivative(d, -up / float(height));
    return r;
}

/// Transfer to the plane through the hit with normal N at distance t along unit D (Igehy's
/// eq. 10-11): dP = dO + t dD + dt D with dt = -(dO + t dD).N / (D.N).
inline glm::vec3 transfer(const glm::vec3& dO, const glm::vec3& dD, const glm::vec3& D, float t,
                          const glm::vec3& N) {
    const glm::vec3 moved = dO + t * dD;
    const float dn = glm::dot(D, N);
    return dn != 0.0f ? moved - (glm::dot(moved, N) / dn) * D : moved;
}

/// The differential of the mirror direction R = D - 2 (D.N) N, whose normal changes by dN
/// across the step: dR = dD - 2 ((D.N) dN + (dD.N + D.dN) N). The origin is the hit point.
inline glm::vec3 reflect_differential(const glm::vec3& D, const glm::vec3& N, const glm::vec3& dD,
                                      const glm::vec3& dN) {
    const float dn = glm::dot(D, N);
    return dD - 2.0f * (dn * dN + (glm::dot(dD, N) + glm::dot(D, dN)) * N);
}

/// The differential of Heckbert's refracted direction T = eta D + mu N, mu = eta n - sqrt(k),
/// n = -D.N, k = 1 + eta^2 (n^2 - 1), N facing the incoming ray (renderer/optics.h):
/// dT = eta dD + dmu N + mu dN with dmu = (eta - eta^2 n / sqrt(k)) dn, dn = -(dD.N + D.dN).
/// Only called where refraction happens (k > 0).
inline glm::vec3 refract_differential(const glm::vec3& D, const glm::vec3& N, float eta,
                                      const glm::vec3& dD, const glm::vec3& dN) {
    const float n = -glm::dot(D, N);
    const float k = std::max(1.0f + eta * eta * (n * n - 1.0f), 1e-12f);
    const float mu = eta * n - std::sqrt(k);
    const float dn = -(glm::dot(dD, N) + glm::dot(D, dN));
    const float dmu = (eta - eta * eta * n / std::sqrt(k)) * dn;
    return eta * dD + dmu * N + mu * dN;
}

}  // namespace specula
