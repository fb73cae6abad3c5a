// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `spot` (light): POV-Ray's spotlight, exactly.
 *
 * | parameter   | type   | default    | range   | doc                                 |
 * |-------------|--------|------------|---------|-------------------------------------|
 * | position    | point  | [0, 0, 0]  |         | light position                      |
 * | point_at    | point  | [0, 0, -1] |         | the spot axis points here           |
 * | radius      | number | 30         | [0, 90] | half-angle of full intensity, deg   |
 * | falloff     | number | 45         | [0, 90] | half-angle of zero light, >= radius |
 * | tightness   | number | 0          | >= 0    | cos^tightness inside the cone       |
 * | color, shadows, fade_distance, fade_power, atten_a0..a2 | | | | as `point`  |
 *
 * With cos_t the cosine between the axis and the direction from the light to the point:
 * k = cos_t^tightness, times smoothstep(cos falloff, cos radius, cos_t) outside the radius
 * cone, 0 for cos_t <= 0 (docs/povray-semantics.md 3). POV-Ray: `spotlight radius falloff tightness
 * point_at`. Half-angles are limited to 90 degrees: a cone wider than 180 degrees is refused.
 */
#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/positional_light.h"
#include "materials/model/spot_falloff.h"

namespace specula {
namespace {

// POV-Ray's cone: cos^tightness, smoothed between the falloff and radius cones.
struct PovSpotFalloff {
    explicit PovSpotFalloff(const ParamSet& p)
        : cos_radius(cos_degrees(p.number("radius"))),
          cos_falloff(cos_degrees(p.number("falloff"))),
          tightness(p.number("tightness")) {}
    template <class T>
    T operator()(T cos_axis) const {
        return pov_spot_factor(cos_axis, cos_radius.at<T>(), cos_falloff.at<T>(),
                               tightness.at<T>());
    }
    BothScalar cos_radius, cos_falloff, tightness;
};
using SpotLight = AimedLight<PovSpotFalloff>;

std::string check_spot(const ParamSet& p) {
    if (p.number("falloff") < p.number("radius"))
        return "falloff: expected falloff >= radius (the light fades out beyond the full cone)";
    return check_aimed_light(p);
}

const PluginInfo& info() {
    static const double inf = std::numeric_limits<double>::infinity();
    static const PluginInfo i = light_info(
        {.name = "spot",
         .summary = "POV-Ray spotlight: radius, falloff, tightness",
         .doc = "POV-Ray `spotlight` with the same parameters (docs/povray-semantics.md 3).",
         .schema =
             ParamSchema(aimed_light_params())
                 .with(
                     {number("radius", 30, 0, 90, "half-angle of the full-intensity cone, degrees"),
                      number("falloff", 45, 0, 90, "half-angle where the light reaches 0, degrees"),
                      number("tightness", 0, 0, inf, "exponent on the cosine to the axis")})
                 .with(positional_light_params()),
         .check = check_spot});
    return i;
}

}  // namespace
SPECULA_PLUGIN(spot_light, LightPlugin, SpotLight, info)
}  // namespace specula
