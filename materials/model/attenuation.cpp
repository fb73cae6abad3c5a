// SPDX-License-Identifier: Apache-2.0
#include "materials/model/attenuation.h"

#include <limits>

namespace specula {

std::vector<ParamSpec> attenuation_params() {
    const double inf = std::numeric_limits<double>::infinity();
    return {
        number("fade_distance", 0, 0, inf,
               "POV-Ray fade: distance at which the factor is 1; 0 = no fade"),
        number("fade_power", 0, 0, inf, "POV-Ray fade exponent; 0 = no fade"),
        number("atten_a0", 1, 0, inf, "classic 1/(a0 + a1 d + a2 d^2): constant term"),
        number("atten_a1", 0, 0, inf, "classic attenuation: linear term"),
        number("atten_a2", 0, 0, inf, "classic attenuation: quadratic term"),
    };
}

Attenuation read_attenuation(const ParamSet& p) {
    Attenuation a;
    a.fade_distance = p.number("fade_distance");
    a.fade_power = p.number("fade_power");
    a.a0 = p.number("atten_a0");
    a.a1 = p.number("atten_a1");
    a.a2 = p.number("atten_a2");
    return a;
}

std::string check_attenuation(const ParamSet& p) {
    if (p.number("atten_a0") == 0 && p.number("atten_a1") == 0 && p.number("atten_a2") == 0)
        return "atten_a0: expected atten_a0, atten_a1 or atten_a2 > 0 (the classic attenuation "
               "1/(a0 + a1 d + a2 d^2) would divide by zero)";
    return "";
}

}  // namespace specula
