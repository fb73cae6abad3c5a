// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `average` (pattern): the weighted mean of its map's entries, each entry's value its
 * weight.
 *
 *   output = sum_i w_i out_i / sum_i w_i
 *
 * No parameters and no value of its own: only its map matters, whose entries are usually
 * patterns of their own (docs/scene-format.md "Patterns within a map"); as a normal, the mean
 * of its normal_map's perturbed normals, unit in its frame, normalised after. A colour's or a
 * number's weights are >= 0, not all 0 (a negative one would take the mean out of its
 * entries' range; POV-Ray takes any); a normal's may be any whose sum is not 0.
 *
 * POV-Ray: `average pigment_map { [w P] ... }` and `average normal_map { [w N] ... }`
 * (docs/povray-semantics.md 11.9), whose entries read the point after the average's own
 * transformations; POV-Ray holds the weights in single precision.
 */
#include "materials/model/builtin.h"

namespace specula {
namespace {

class AveragePattern final : public Pattern {
  public:
    explicit AveragePattern(const ParamSet&) {}
    // The map is the whole output (MapStyle::Average); no value is read.
    double value(const glm::dvec3&, const SurfaceInteraction&) const override { return 0.0; }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "average",
        .summary = "Weighted mean of its map's entries (patterns of their own)",
        .doc = "POV-Ray `average pigment_map { [w P] ... }` and `average normal_map { ... }`.",
        .pattern = {MapStyle::Average, 0}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(average, PatternPlugin, AveragePattern, info)
}  // namespace specula
