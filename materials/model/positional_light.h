// SPDX-License-Identifier: Apache-2.0
// What point, spot and area lights share: a position, a colour, shadows and attenuation, read
// from the same parameters and applied the same way.
#pragma once

#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "materials/model/attenuation.h"
#include "materials/model/precision.h"
#include "materials/model/shading.h"
#include "materials/params/params.h"

namespace specula {

/// color, shadows and the attenuation parameters, to follow a light's own.
std::vector<ParamSpec> positional_light_params();

/// position and point_at, the start of every light aimed at a point (spotlights).
std::vector<ParamSpec> aimed_light_params();

/// The check of a light aimed by `point_at` (spotlights): an axis must exist, and the
/// attenuation must be valid. "" when fine, as PluginInfo::check.
std::string check_aimed_light(const ParamSet& p);

struct PositionalLight {
    BothVec3 position, color;
    bool shadows;
    Attenuation attenuation;

    explicit PositionalLight(const ParamSet& p)
        : position(p.vec("position")),
          color(p.vec("color")),
          shadows(p.flag("shadows")),
          attenuation(read_attenuation(p)) {}

    /// Direction and distance from P to the light; false when P is the light itself.
    template <class T>
    bool toward(const Vec3T<T>& P, BasicLightSample<T>& out) const {
        const Vec3T<T> d = position.at<T>() - P;
        const T dist = robust_length(d);  // finite for any finite point
        if (!(dist > T(0))) return false;
        out.L = d / dist;
        out.distance = dist;
        out.highlights = shadows;  // a shadowless POV-Ray light gives no highlights
        return true;
    }
    /// The colour reaching the point, with an angular factor k (1 for a point light).
    template <class T>
    void shine(BasicLightSample<T>& out, T k = T(1)) const {
        out.Il = color.at<T>() * (k * attenuation.factor<T>(out.distance));
    }
};

/// A positional light aimed at `point_at` whose intensity follows the cosine between its axis
/// and the direction from the light to the point (the spotlights). `Falloff`, built from the
/// parameters, maps that cosine to a factor; where it is 0 the point gets no light and so
/// needs no shadow ray (POV-Ray skips it the same way).
template <class Falloff>
class AimedLight final : public LightOf<AimedLight<Falloff>> {
  public:
    explicit AimedLight(const ParamSet& p)
        : m_light(p),
          m_axis(glm::normalize(p.vec("point_at") - p.vec("position"))),  // in double
          m_falloff(p) {}

    template <class T>
    bool illuminate_at(const Vec3T<T>& P, BasicLightSample<T>& out) const {
        if (!m_light.toward(P, out)) return false;
        const T k = m_falloff(-glm::dot(out.L, m_axis.at<T>()));
        if (!(k > T(0))) return false;
        m_light.shine(out, k);
        return true;
    }
    bool casts_shadows() const override { return m_light.shadows; }

  private:
    PositionalLight m_light;
    BothVec3 m_axis;
    Falloff m_falloff;
};

}  // namespace specula
