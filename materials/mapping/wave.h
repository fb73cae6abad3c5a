// SPDX-License-Identifier: Apache-2.0
// POV-Ray's frequency, phase and wave shaping of a pattern value (docs/povray-semantics.md 11.6), shared by
// every continuous pattern so that each declares the same three parameters.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "materials/params/params.h"

namespace specula {

/// frequency, phase and wave, to follow a pattern's own parameters.
std::vector<ParamSpec> wave_params(const std::string& default_wave = "ramp");

/// POV-Ray's cut of the frequency step: values in [0, 1.00001) pass unchanged, so 1 stays 1.
inline constexpr double kFrequencyModulus = 1.00001;

struct Wave {
    enum class Shape { Ramp, Triangle, Sine, Scallop, Cubic, Poly };
    /// As POV-Ray holds them: rounded to single precision. `exponent` shapes the poly wave.
    double frequency = 1, phase = 0, exponent = 1;
    Shape shape = Shape::Ramp;

    /// How the frequency and phase are held: as given (the exported function patterns
    /// evaluate them in double), or rounded to single precision, as POV-Ray's built-in
    /// patterns hold them (the fields of its pattern structure are floats).
    enum class Held { AsGiven, PovBuiltin };

    explicit Wave(const ParamSet& p, Held held = Held::AsGiven);

    /// v -> fmod(v f + phase, 1.00001) wrapped to >= 0 when f != 0, then the wave.
    double operator()(double v) const {
        if (frequency != 0) {
            v = std::fmod(v * frequency + phase, kFrequencyModulus);
            if (v < 0) v -= std::floor(v);
        }
        switch (shape) {
            case Shape::Ramp:
                return v;
            case Shape::Triangle: {
                const double o = v - std::floor(v);
                return o < 0.5 ? 2 * o : 2 * (1 - o);
            }
            case Shape::Sine:
                return 0.5 * (1 + cycloidal(v));
            case Shape::Scallop:
                return std::abs(cycloidal(0.5 * v));
            case Shape::Cubic:
                return v * v * (3 - 2 * v);
            case Shape::Poly:  // below 0 (frequency 0 only) as 0, where POV-Ray's pow is NaN
                return std::pow(std::max(v, 0.0), exponent);
        }
        return v;
    }

    /// sin(2 pi frac(v)), odd-symmetric for negative v, as POV-Ray's cycloidal.
    static double cycloidal(double v) {
        if (v >= 0) return std::sin(2 * M_PI * (v - std::floor(v)));
        return -std::sin(2 * M_PI * (-v - std::floor(-v)));
    }
};

/// The POV-Ray keyword of a wave shape ("ramp_wave", "triangle_wave", ...); the poly wave's
/// is followed by its exponent (pov_wave_modifier).
const char* pov_wave_keyword(Wave::Shape s);

/// The POV-Ray modifier of w's shape: its keyword, with the exponent for the poly wave.
std::string pov_wave_modifier(const Wave& w);

}  // namespace specula
