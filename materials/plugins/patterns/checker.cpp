// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `checker` (pattern): unit cubes alternating between two entries.
 *
 *   value = (floor(x + 1e-10) + floor(y + 1e-10) + floor(z' + 1e-10)) mod 2
 *
 * No parameters: size and orientation come from the binding's transform. The map is a list of
 * two entries (`colors` or `values`), the first where the value is 0.
 *
 * POV-Ray: `checker A, B` (docs/povray-semantics.md 11.5), whose 1e-10 nudges keep integer faces
 * stable; the frequency step does not apply to it. The formula is not symmetric in z, so it is
 * evaluated in POV-Ray's axes, z' = -z (translator/conventions.h), where the exported scene
 * evaluates it: both renderers then pick the same entry on either side of every face.
 */
#include <cmath>

#include "materials/model/builtin.h"

namespace specula {
namespace {

// POV-Ray's nudge, so a point on a face lands in the cube on its positive side.
constexpr double kFaceNudge = 1e-10;

class CheckerPattern final : public Pattern {
  public:
    explicit CheckerPattern(const ParamSet&) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const double n = std::floor(q.x + kFaceNudge) + std::floor(q.y + kFaceNudge) +
                         std::floor(-q.z + kFaceNudge);
        return std::fmod(std::abs(n), 2.0) == 1.0 ? 1.0 : 0.0;
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "checker",
        .summary = "Checkerboard of unit cubes, two entries",
        .doc = "POV-Ray `checker A, B`; scale it with the binding's transform.",
        .pattern = {MapStyle::List, 2}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(checker, PatternPlugin, CheckerPattern, info)
}  // namespace specula
