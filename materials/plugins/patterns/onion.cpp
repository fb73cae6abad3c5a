// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `onion` (pattern): concentric spherical shells repeating outwards, POV-Ray's onion.
 *
 *   value = wave(fmod(|p'|, 1))
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `onion` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Onion {
    static constexpr const char* name = "onion";
    static double value(const glm::dvec3& p) {
        return std::fmod(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 1.0);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Onion::name,
        .summary = "Concentric spheres repeating outwards: POV-Ray's onion",
        .doc = "POV-Ray `onion` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Onion>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(onion, PatternPlugin, PovPointPattern<Onion>, info)
}  // namespace specula
