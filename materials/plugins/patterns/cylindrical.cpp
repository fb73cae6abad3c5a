// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `cylindrical` (pattern): 1 on the y axis falling to 0 at distance 1 from it, POV-Ray's cylindrical.
 *
 *   value = wave(1 - r), r = sqrt(p'_x^2 + p'_z^2), for r <= 1; wave(0) beyond
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `cylindrical` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Cylindrical {
    static constexpr const char* name = "cylindrical";
    static double value(const glm::dvec3& p) {
        return pov_density(std::sqrt(p.x * p.x + p.z * p.z));
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Cylindrical::name,
        .summary = "1 on the y axis falling to 0 at distance 1: POV-Ray's cylindrical",
        .doc = "POV-Ray `cylindrical` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Cylindrical>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(cylindrical, PatternPlugin, PovPointPattern<Cylindrical>, info)
}  // namespace specula
