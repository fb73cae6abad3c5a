// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `leopard` (pattern): regular spots from three sines, POV-Ray's leopard.
 *
 *   value = wave(((sin p'_x + sin p'_y + sin p'_z) / 3)^2)
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda, frequency, phase, wave, exponent | | | | as `gradient` |
 *
 * The spots repeat every 2 pi on each axis; scale the binding to size them.
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp, which reads POV-Ray's noise (docs/povray-semantics.md 11.1, 11.5); the wave step is
 * POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `leopard` with its turbulence, frequency, phase and wave.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Leopard {
    static constexpr const char* name = "leopard";
    static double value(const glm::dvec3& p) {
        const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
        return s * s;
    }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Leopard::name,
        .summary = "Regular spots from three sines: POV-Ray's leopard",
        .doc = "POV-Ray `leopard` with its turbulence, frequency, phase and wave.",
        .schema = PovPointPattern<Leopard>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(leopard, PatternPlugin, PovPointPattern<Leopard>, info)
}  // namespace specula
