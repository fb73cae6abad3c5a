// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `radial` (pattern): the angle around the y axis, once round from 0 to 1, POV-Ray's radial.
 *
 *   value = wave(1/4 + (atan2(p'_x, p'_z) + pi) / (2 pi))
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * Within 0.001 of the y axis (in x and z) the value before the wave is 1/4, as in
 * POV-Ray. Before the wave it runs from 1/4 to 5/4, which the frequency step wraps to [0, 1).
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `radial` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// How near the axis, in x and in z, POV-Ray gives a fixed value for the ill-defined angle.
constexpr double kAxisBand = 0.001;

struct Radial {
    static constexpr const char* name = "radial";
    static double value(const glm::dvec3& p) {
        if (std::abs(p.x) < kAxisBand && std::abs(p.z) < kAxisBand) return 0.25;
        return 0.25 + (std::atan2(p.x, p.z) + M_PI) / (2 * M_PI);
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Radial::name,
        .summary = "The angle around the y axis, 0 to 1 once round: POV-Ray's radial",
        .doc = "POV-Ray `radial` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Radial>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(radial, PatternPlugin, PovPointPattern<Radial>, info)
}  // namespace specula
