// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `warn_spot` (light): Warn's anisotropic spotlight.
 *
 *   I = Il * cos^p(gamma)  for gamma <= cutoff,  0 beyond
 *
 * | parameter | type   | default    | range    | doc                                        |
 * |-----------|--------|------------|----------|--------------------------------------------|
 * | position  | vector | [0, 0, 0]  |          | light position                             |
 * | point_at  | vector | [0, 0, -1] |          | the spot axis points here                  |
 * | exponent  | number | 10         | >= 0     | p, concentration of the beam               |
 * | cutoff    | number | 45         | (0, 90]  | half-angle of the cone, degrees            |
 * | color, shadows, fade_distance, fade_power, atten_a0..a2 | | | | as `point`        |
 *
 * gamma is the angle between the spot axis and the direction from the light to the point.
 * POV-Ray: a `spotlight` with tightness p and radius = falloff = cutoff, whose smoothstep
 * then degenerates into Warn's hard cut-off (materials/model/spot_falloff.h; a unit test checks the
 * two formulas agree).
 */
#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/positional_light.h"
#include "materials/model/spot_falloff.h"

namespace specula {
namespace {

// Warn's cos^p inside the cut-off cone.
struct WarnFalloff {
    explicit WarnFalloff(const ParamSet& p)
        : cos_cutoff(cos_degrees(p.number("cutoff"))), exponent(p.number("exponent")) {}
    template <class T>
    T operator()(T cos_axis) const {
        return warn_spot_factor(cos_axis, cos_cutoff.at<T>(), exponent.at<T>());
    }
    BothScalar cos_cutoff, exponent;
};
using WarnSpotLight = AimedLight<WarnFalloff>;

const PluginInfo& info() {
    static const double inf = std::numeric_limits<double>::infinity();
    static const PluginInfo i = light_info(
        {.name = "warn_spot",
         .summary = "Warn spotlight: Il * cos^p(gamma) inside a cut-off cone",
         .doc = "POV-Ray `spotlight` with tightness p and radius = falloff = cutoff.",
         .schema = ParamSchema(aimed_light_params())
                       .with({number("exponent", 10, 0, inf, "p, the concentration of the beam"),
                              [] {
                                  ParamSpec s = number("cutoff", 45, 0, 90,
                                                       "half-angle of the cone, degrees");
                                  s.min_exclusive = true;
                                  return s;
                              }()})
                       .with(positional_light_params()),
         .check = check_aimed_light});
    return i;
}

}  // namespace
SPECULA_PLUGIN(warn_spot_light, LightPlugin, WarnSpotLight, info)
}  // namespace specula
