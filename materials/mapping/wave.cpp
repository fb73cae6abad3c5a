// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/wave.h"

#include <limits>

#include "materials/params/format.h"

namespace specula {
namespace {

constexpr const char* kShapes[] = {"ramp", "triangle", "sine", "scallop", "cubic", "poly"};

}  // namespace

std::vector<ParamSpec> wave_params(const std::string& default_wave) {
    const double inf = std::numeric_limits<double>::infinity();
    return {number("frequency", 1, -1e6, 1e6, "repetitions per unit of the value (0: none)"),
            number("phase", 0, -inf, inf, "offset added after the frequency"),
            choice("wave", default_wave, {std::begin(kShapes), std::end(kShapes)},
                   "shape of each repetition"),
            // Bounded above so that value^exponent of a value in [0, 1] stays a number.
            number("exponent", 1, 0, 1e3, "the poly wave's value^exponent")};
}

namespace {

// Rounded in the initialisers: GCC 12.2 at -O2 drops the same rounding written as assignments
// in the constructor's body (tests/validation/pov_patterns_test.cpp notices either way).
double held_as(double v, Wave::Held held) {
    return held == Wave::Held::PovBuiltin ? double(float(v)) : v;
}

}  // namespace

Wave::Wave(const ParamSet& p, Held held)
    : frequency(held_as(p.number("frequency"), held)),
      phase(held_as(p.number("phase"), held)),
      exponent(held_as(p.number("exponent"), held)) {
    const std::string& w = p.str("wave");
    for (int i = 0; i < 6; ++i)
        if (w == kShapes[i]) shape = Shape(i);
}

const char* pov_wave_keyword(Wave::Shape s) {
    static const char* const kw[] = {"ramp_wave",    "triangle_wave", "sine_wave",
                                     "scallop_wave", "cubic_wave",    "poly_wave"};
    return kw[int(s)];
}

std::string pov_wave_modifier(const Wave& w) {
    std::string m = pov_wave_keyword(w.shape);
    if (w.shape == Wave::Shape::Poly) m += " " + format_number(w.exponent);
    return m;
}

}  // namespace specula
