// SPDX-License-Identifier: Apache-2.0
// What point, spot and area lights share: a position, a colour, shadows and attenuation, read
// from the same parameters and applied the same way.
#pragma once

#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "materials/attenuation.h"
#include "materials/params.h"
#include "materials/shading.h"

namespace specula {

/// color, shadows and the attenuation parameters, to follow a light's own.
std::vector<ParamSpec> positional_light_params();

/// The check of a light aimed by `point_at` (spotlights): an axis must exist, and the
/// attenuation must be valid. "" when fine, as PluginInfo::check.
std::string check_aimed_light(const ParamSet& p);

struct PositionalLight {
    glm::vec3 position, color;
    bool shadows;
    Attenuation attenuation;

    explicit PositionalLight(const ParamSet& p)
        : position(p.vec("position")),
          color(p.vec("color")),
          shadows(p.flag("shadows")),
          attenuation(read_attenuation(p)) {}

    /// Direction and distance from P to the light; false when P is the light itself.
    bool toward(const glm::vec3& P, LightSample& out) const {
        const glm::vec3 d = position - P;
        const float dist = glm::length(d);
        if (!(dist > 0.0f)) return false;
        out.L = d / dist;
        out.distance = dist;
        out.highlights = shadows;  // a shadowless POV-Ray light gives no highlights
        return true;
    }
    /// The colour reaching the point, with an angular factor k (1 for a point light).
    void shine(LightSample& out, float k = 1.0f) const {
        out.Il = color * (k * attenuation.factor(out.distance));
    }
};

}  // namespace specula
