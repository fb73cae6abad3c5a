// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `fog` (effect): constant fog, POV-Ray's fog_type 1.
 *
 * | parameter | type   | default         | range  | doc                                     |
 * |-----------|--------|-----------------|--------|-----------------------------------------|
 * | distance  | number | 10              | > 0    | D: transmittance exp(-d/D) over depth d |
 * | color     | colour | [0.5, 0.5, 0.5] | >= 0   | fog colour                              |
 * | filter    | number | 0               | [0, 1] | share of what is seen through it tinted |
 * | transmit  | number | 0               | [0, 1] | floor of the transmittance              |
 *
 * With a = max(exp(-d/D), transmit), a ray bringing colour c back over depth d returns
 * (1 - a) * fog + a * ((1 - filter) + filter * fog) * c, per channel (docs/povray-semantics.md 7).
 * Rays that miss count as depth 2e10, so the fog covers the background. Depth cueing is this fog
 * with the background colour. Applied to camera, reflected and refracted rays travelling outside
 * objects; shadow rays are not fogged (POV-Ray's default). POV-Ray: `fog { fog_type 1
 * distance D color rgbft <fog, filter, transmit> }`.
 */
#include <cmath>

#include "materials/model/builtin.h"
#include "materials/model/fog_common.h"

namespace specula {
namespace {

class ConstantFog final : public AtmosphereOf<ConstantFog> {
  public:
    explicit ConstantFog(const ParamSet& p) : m_fog(p) {}
    template <class T>
    BasicFogEffect<T> effect_at(const glm::dvec3&, const Vec3T<T>&, T d) const {
        return m_fog.mix<T>(std::exp(-double(d) / m_fog.distance));
    }

  private:
    FogColour m_fog;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Effect,
        .name = "fog",
        .summary = "Constant fog: transmittance exp(-d/D) with a transmit floor",
        .doc = "POV-Ray `fog { fog_type 1 distance D color rgbft <...> }`.",
        .schema = ParamSchema(fog_params()),
        .needs = Need::None};
    return i;
}

}  // namespace
SPECULA_PLUGIN(fog, EffectPlugin, ConstantFog, info)
}  // namespace specula
