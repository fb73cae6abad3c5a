// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `boxed` (pattern): 1 at the origin falling to 0 on the cube of half-size 1, POV-Ray's boxed.
 *
 *   value = wave(1 - m), m = max(|p'_x|, |p'_y|, |p'_z|), for m <= 1; wave(0) beyond
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `boxed` with its turbulence, frequency, phase and wave.
 */
#include <algorithm>
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Boxed {
    static constexpr const char* name = "boxed";
    static double value(const glm::dvec3& p) {
        return pov_density(std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z))));
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Boxed::name,
        .summary = "1 at the origin falling to 0 on a cube of half-size 1: POV-Ray's boxed",
        .doc = "POV-Ray `boxed` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Boxed>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(boxed, PatternPlugin, PovPointPattern<Boxed>, info)
}  // namespace specula
