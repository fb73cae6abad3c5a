// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `planar` (pattern): 1 in the plane y = 0 falling to 0 at distance 1 from it, POV-Ray's planar.
 *
 *   value = wave(1 - |p'_y|) for |p'_y| <= 1; wave(0) beyond
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `planar` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Planar {
    static constexpr const char* name = "planar";
    static double value(const glm::dvec3& p) { return pov_density(std::abs(p.y)); }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Planar::name,
        .summary = "1 in the plane y = 0 falling to 0 at distance 1: POV-Ray's planar",
        .doc = "POV-Ray `planar` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Planar>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(planar, PatternPlugin, PovPointPattern<Planar>, info)
}  // namespace specula
