// SPDX-License-Identifier: Apache-2.0
// What the fog effects share: their first four parameters and POV-Ray's mixing rule.
#pragma once

#include <algorithm>
#include <vector>

#include "materials/params.h"
#include "materials/shading.h"

namespace specula {

/// distance, color, filter, transmit: every fog's own parameters follow these.
inline std::vector<ParamSpec> fog_params() {
    return {positive("distance", 10, "fog distance D, scene units"),
            color("color", {0.5, 0.5, 0.5}, "fog colour"),
            number("filter", 0, 0, 1, "share of the transmitted light tinted by the fog"),
            number("transmit", 0, 0, 1, "lowest transmittance")};
}

/// The values of fog_params(), read once.
struct FogColour {
    double distance;
    glm::vec3 color;
    float filter, transmit;

    explicit FogColour(const ParamSet& p)
        : distance(p.number("distance")),
          color(p.vec("color")),
          filter(float(p.number("filter"))),
          transmit(float(p.number("transmit"))) {}

    /// POV-Ray's mixing for a raw transmittance t: floored by transmit, then fog_mix.
    Atmosphere::Effect mix(double t) const {
        return fog_mix(std::max(float(t), transmit), color, filter);
    }
};

}  // namespace specula
