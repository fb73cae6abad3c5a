// SPDX-License-Identifier: Apache-2.0
// The angular factors of the two spotlight models, as plain functions so the unit tests can
// check them against the closed forms, and each other where they coincide.
#pragma once

#include <cmath>

namespace specula {

/// Hermite smoothstep S(lo, hi, x): 0 below lo, 1 from hi on, s^2 (3 - 2s) between. With
/// lo == hi it is a hard step at hi.
inline float smoothstep_cos(float lo, float hi, float x) {
    if (x < lo) return 0.0f;
    if (x >= hi) return 1.0f;
    const float s = (x - lo) / (hi - lo);
    return s * s * (3.0f - 2.0f * s);
}

/// POV-Ray's spotlight (POVRAY.md 3): cos_theta is the cosine between the spot axis and the
/// direction from the light to the point; cos_radius >= cos_falloff are the cosines of the
/// radius and falloff angles.
inline float pov_spot_factor(float cos_theta, float cos_radius, float cos_falloff,
                             float tightness) {
    if (!(cos_theta > 0.0f)) return 0.0f;  // also NaN
    float k = tightness > 0.0f ? std::pow(cos_theta, tightness) : 1.0f;
    if (cos_theta < cos_radius) k *= smoothstep_cos(cos_falloff, cos_radius, cos_theta);
    return k;
}

/// Warn's spotlight: cos^p(gamma) inside the cut-off cone, 0 outside.
inline float warn_spot_factor(float cos_gamma, float cos_cutoff, float p) {
    if (!(cos_gamma > 0.0f) || cos_gamma < cos_cutoff) return 0.0f;  // also NaN
    return p > 0.0f ? std::pow(cos_gamma, p) : 1.0f;
}

inline float cos_degrees(double deg) {
    return float(std::cos(deg * std::acos(-1.0) / 180.0));
}

}  // namespace specula
