// SPDX-License-Identifier: Apache-2.0
// The angular factors of the two spotlight models, as plain functions so the unit tests can
// check them against the closed forms, and each other where they coincide. Templates over
// the precision (materials/model/precision.h): float on the hot path, double for the reference.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace specula {

/// Hermite smoothstep S(lo, hi, x): 0 below lo, 1 from hi on, s^2 (3 - 2s) between. With
/// lo == hi it is a hard step at hi.
template <class T>
T smoothstep_cos(T lo, std::type_identity_t<T> hi, std::type_identity_t<T> x) {
    if (x < lo) return T(0);
    if (x >= hi) return T(1);
    const T s = (x - lo) / (hi - lo);
    return s * s * (T(3) - T(2) * s);
}

/// POV-Ray's spotlight (docs/povray-semantics.md 3): cos_theta is the cosine between the spot axis and the
/// direction from the light to the point; cos_radius >= cos_falloff are the cosines of the
/// radius and falloff angles.
template <class T>
T pov_spot_factor(T cos_theta, std::type_identity_t<T> cos_radius,
                  std::type_identity_t<T> cos_falloff, std::type_identity_t<T> tightness) {
    if (!(cos_theta > T(0))) return T(0);  // also NaN
    // Clamped to 1: rounding can push a unit dot just above it, and cos^1e15 then overflowed
    // (an infinite, or times a vanished attenuation a NaN, light; tests/precision found it).
    cos_theta = std::min(cos_theta, T(1));
    T k = tightness > T(0) ? std::pow(cos_theta, tightness) : T(1);
    if (cos_theta < cos_radius) k *= smoothstep_cos(cos_falloff, cos_radius, cos_theta);
    return k;
}

/// Warn's spotlight: cos^p(gamma) inside the cut-off cone, 0 outside.
template <class T>
T warn_spot_factor(T cos_gamma, std::type_identity_t<T> cos_cutoff, std::type_identity_t<T> p) {
    if (!(cos_gamma > T(0)) || cos_gamma < cos_cutoff) return T(0);   // also NaN
    return p > T(0) ? std::pow(std::min(cos_gamma, T(1)), p) : T(1);  // clamped as above
}

/// cos(deg) in double; the float path rounds it once (BothScalar).
inline double cos_degrees(double deg) {
    return std::cos(deg * std::acos(-1.0) / 180.0);
}

}  // namespace specula
