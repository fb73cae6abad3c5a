// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `ground_fog` (effect): fog that thins with height, POV-Ray's fog_type 2.
 *
 * | parameter | type   | default         | range    | doc                                 |
 * |-----------|--------|-----------------|----------|-------------------------------------|
 * | distance  | number | 10              | > 0      | D, as for `fog`                     |
 * | color     | colour | [0.5, 0.5, 0.5] | >= 0     | fog colour                          |
 * | filter    | number | 0               | [0, 1]   | as for `fog`                        |
 * | transmit  | number | 0               | [0, 1]   | as for `fog`                        |
 * | offset    | number | 0               |          | height below which the fog is uniform |
 * | altitude  | number | 1               | > 0      | height scale of the thinning        |
 * | up        | vector | [0, 1, 0]       | non-zero | the up direction                    |
 *
 * The density at height h is 1 below `offset` and 1/(1 + y^2) above, y = (h - offset) /
 * altitude; a ray uses its mean over the segment (in closed form with atan), and then
 * a = max(exp(-d * density / D), transmit) mixes as for `fog` (docs/povray-semantics.md 7).
 * POV-Ray: `fog { fog_type 2 fog_offset fog_alt up ... }`.
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/fog_common.h"

namespace specula {
namespace {

// The mean of f(y) = 1 (y <= 0), 1/(1 + y^2) (y > 0) between s and e.
double mean_density(double s, double e) {
    if (s <= 0 && e <= 0) return 1.0;
    if (s <= 0) return (std::atan(e) - s) / (e - s);
    if (e <= 0) return (std::atan(s) - e) / (s - e);
    if (std::abs(s - e) <= 1e-10) return 1.0 / (1.0 + s * s);
    return (std::atan(s) - std::atan(e)) / (s - e);
}

class GroundFog final : public AtmosphereOf<GroundFog> {
  public:
    explicit GroundFog(const ParamSet& p)
        : m_fog(p),
          m_offset(p.number("offset")),
          m_altitude(p.number("altitude")),
          m_up(glm::normalize(p.vec("up"))) {}
    template <class T>
    BasicFogEffect<T> effect_at(const glm::dvec3& o, const Vec3T<T>& dir, T d) const {
        // Heights in double in both precisions: a missed ray ends 2e10 away.
        const glm::dvec3 p2 = o + double(d) * glm::dvec3(dir);
        const double s = (glm::dot(o, m_up) - m_offset) / m_altitude;
        const double e = (glm::dot(p2, m_up) - m_offset) / m_altitude;
        return m_fog.mix<T>(std::exp(-double(d) * mean_density(s, e) / m_fog.distance));
    }

  private:
    FogColour m_fog;
    double m_offset, m_altitude;
    glm::dvec3 m_up;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Effect,
        .name = "ground_fog",
        .summary = "Ground fog: density 1/(1 + y^2) above an offset, averaged along the ray",
        .doc = "POV-Ray `fog { fog_type 2 fog_offset fog_alt up }`.",
        .schema = ParamSchema(fog_params())
                      .with({number("offset", 0, -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::infinity(),
                                    "height of the fog's top layer"),
                             positive("altitude", 1, "height scale of the thinning"),
                             vector("up", {0, 1, 0}, "up direction", true)}),
        .needs = Need::None};
    return i;
}

}  // namespace
SPECULA_PLUGIN(ground_fog, EffectPlugin, GroundFog, info)
}  // namespace specula
