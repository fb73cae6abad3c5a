// SPDX-License-Identifier: Apache-2.0
// The Fresnel specular coefficient W(theta) of a dielectric, exact and Schlick's.
#pragma once

#include <algorithm>
#include <cmath>

namespace specula {

/// Unpolarised reflectance of a smooth dielectric. cos_i is the cosine between the incoming
/// direction and the normal on the incident side, eta = n_beyond / n_here. Uses the closed
/// form with g = sqrt(eta^2 + cos^2 - 1) that POV-Ray also uses (docs/povray-semantics.md 5):
///   F = 1/2 (g - c)^2 / (g + c)^2 * (1 + (c (g + c) - 1)^2 / (c (g - c) + 1)^2)
/// Total internal reflection (g^2 <= 0) gives 1. W(0) = ((eta - 1)/(eta + 1))^2.
inline double fresnel_dielectric(double cos_i, double eta) {
    const double c = std::clamp(cos_i, 0.0, 1.0);
    // eta^2 - 1 first: (eta^2 + c^2) - 1 loses c^2 below 1e-16 and called a grazing ray at
    // eta = 1 totally reflected (W = 1 instead of 0; tests/precision found it).
    const double g2 = (eta * eta - 1.0) + c * c;
    if (g2 <= 0.0) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

/// Schlick's approximation R0 + (1 - R0)(1 - cos)^5, R0 = ((eta - 1)/(eta + 1))^2. Leaving a
/// denser medium (eta < 1) it uses the transmitted angle's cosine, and gives 1 under total
/// internal reflection, so it agrees with the exact form at both ends.
inline double fresnel_schlick(double cos_i, double eta) {
    double c = std::clamp(cos_i, 0.0, 1.0);
    if (eta < 1.0) {
        const double sin2_t = (1.0 - c * c) / (eta * eta);
        if (sin2_t >= 1.0) return 1.0;
        c = std::sqrt(1.0 - sin2_t);
    }
    const double r0 = (eta - 1.0) / (eta + 1.0);
    const double m = 1.0 - c;
    return r0 * r0 + (1.0 - r0 * r0) * m * m * m * m * m;
}

}  // namespace specula
