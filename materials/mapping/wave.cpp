// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/wave.h"

#include <limits>

namespace specula {
namespace {

constexpr const char* kShapes[] = {"ramp", "triangle", "sine", "scallop", "cubic"};

}  // namespace

std::vector<ParamSpec> wave_params(const std::string& default_wave) {
    const double inf = std::numeric_limits<double>::infinity();
    return {number("frequency", 1, -1e6, 1e6, "repetitions per unit of the value (0: none)"),
            number("phase", 0, -inf, inf, "offset added after the frequency"),
            choice("wave", default_wave, {std::begin(kShapes), std::end(kShapes)},
                   "shape of each repetition")};
}

// POV-Ray keeps a pattern's frequency and phase in single precision (its pattern structure's
// fields are floats), so its wave step and the patterns that read them (ripples, waves) see
// them rounded so.
Wave::Wave(const ParamSet& p)
    : frequency(double(float(p.number("frequency")))), phase(double(float(p.number("phase")))) {
    const std::string& w = p.str("wave");
    for (int i = 0; i < 5; ++i)
        if (w == kShapes[i]) shape = Shape(i);
}

const char* pov_wave_keyword(Wave::Shape s) {
    static const char* const kw[] = {"ramp_wave", "triangle_wave", "sine_wave", "scallop_wave",
                                     "cubic_wave"};
    return kw[int(s)];
}

}  // namespace specula
