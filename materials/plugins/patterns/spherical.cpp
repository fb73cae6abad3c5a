// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `spherical` (pattern): 1 at the origin falling to 0 on the unit sphere, POV-Ray's spherical.
 *
 *   value = wave(1 - |p'|) inside the unit sphere, wave(0) outside
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `spherical` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Spherical {
    static constexpr const char* name = "spherical";
    static double value(const glm::dvec3& p) {
        return pov_density(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Spherical::name,
        .summary = "1 at the origin falling to 0 at distance 1: POV-Ray's spherical",
        .doc = "POV-Ray `spherical` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Spherical>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(spherical, PatternPlugin, PovPointPattern<Spherical>, info)
}  // namespace specula
