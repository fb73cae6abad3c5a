// SPDX-License-Identifier: Apache-2.0
// Intensity attenuation with distance, shared by every light that has a position. Two forms,
// which multiply when both are set:
//   POV-Ray's fade:  2 / (1 + (d / fade_distance)^fade_power)   (off while either is 0)
//   the classic:     1 / (a0 + a1 d + a2 d^2)                    (off at 1, 0, 0)
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "materials/params/params.h"

namespace specula {

/// A fade distance at or below this is "no fade", as POV-Ray's EPSILON test (docs/povray-semantics.md 3).
inline constexpr double kFadeEpsilon = 1e-10;
/// The classic factor's largest value, 1e6 (README "Robustness": the bound on radiance).
inline constexpr float kMaxClassicFactor = 1e6f;

struct Attenuation {
    double fade_distance = 0, fade_power = 0;
    double a0 = 1, a1 = 0, a2 = 0;

    bool has_fade() const { return fade_distance > kFadeEpsilon && fade_power > 0; }
    bool has_polynomial() const { return a0 != 1 || a1 != 0 || a2 != 0; }

    /// The factor at distance d from the light (docs/povray-semantics.md 3 for the fade form), in the
    /// precision of d. The classic polynomial is summed in double in both.
    template <class T = float>
    T factor(std::type_identity_t<T> d) const {
        T f = T(1);
        if (has_fade()) f = T(2) / (T(1) + std::pow(d / T(fade_distance), T(fade_power)));
        // Floored so that a light on the surface (d = 0 with a0 = 0) or a tiny a0 gives at
        // most kMaxClassicFactor, not an infinity.
        if (has_polynomial()) f /= std::max(T(a0 + (a1 + a2 * d) * d), T(1) / kMaxClassicFactor);
        return f;
    }
};

/// The parameters every positional light declares: fade_distance, fade_power, atten_a0,
/// atten_a1, atten_a2 (all >= 0; a0 + a1 + a2 > 0 is checked by read_attenuation).
std::vector<ParamSpec> attenuation_params();

/// Reads them back (the set has passed check_attenuation, which the loader runs).
Attenuation read_attenuation(const ParamSet& p);

/// "" or the complaint: the polynomial must not be identically zero (a division by zero).
std::string check_attenuation(const ParamSet& p);

}  // namespace specula
