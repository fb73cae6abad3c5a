// SPDX-License-Identifier: Apache-2.0
#include "materials/model/positional_light.h"

namespace specula {

std::vector<ParamSpec> positional_light_params() {
    std::vector<ParamSpec> p = {
        color("color", {1, 1, 1}, "light colour Il, scene-linear"),
        flag("shadows", true, "cast shadows (false also removes highlights, as POV-Ray)")};
    for (ParamSpec& s : attenuation_params())
        p.push_back(std::move(s));
    return p;
}

std::vector<ParamSpec> aimed_light_params() {
    return {point("position", {0, 0, 0}, "light position, scene units"),
            point("point_at", {0, 0, -1}, "the point the spot axis aims at")};
}

std::string check_aimed_light(const ParamSet& p) {
    if (p.vec("point_at") == p.vec("position"))
        return "point_at: expected a point different from position (it sets the axis)";
    return check_attenuation(p);
}

}  // namespace specula
