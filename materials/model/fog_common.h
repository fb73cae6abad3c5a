// SPDX-License-Identifier: Apache-2.0
// What the fog effects share: their first four parameters and POV-Ray's mixing rule.
#pragma once

#include <algorithm>
#include <vector>

#include "materials/model/precision.h"
#include "materials/model/shading.h"
#include "materials/params/params.h"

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
    BothVec3 color;
    BothScalar filter, transmit;

    explicit FogColour(const ParamSet& p)
        : distance(p.number("distance")),
          color(p.vec("color")),
          filter(p.number("filter")),
          transmit(p.number("transmit")) {}

    /// POV-Ray's mixing for a raw transmittance t (computed in double by both precisions):
    /// floored by transmit, then fog_mix, in precision T.
    template <class T>
    BasicFogEffect<T> mix(double t) const {
        return fog_mix(std::max(T(t), transmit.at<T>()), color.at<T>(), filter.at<T>());
    }
};

}  // namespace specula
