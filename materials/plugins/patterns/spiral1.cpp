// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `spiral1` (pattern): a spiral of sloping bands round the z axis, POV-Ray's spiral1.
 *
 *   value = wave(w),  w = p'_z + r + arms phi / (2 pi) + turbulence_x T(p')
 *
 * | parameter | type    | default | range         | doc                                      |
 * |-----------|---------|---------|---------------|------------------------------------------|
 * | arms      | integer | 1       | [-1000, 1000] | arms of the spiral (negative: the other way) |
 * | turbulence, octaves, omega, lambda, noise_generator, frequency, phase, wave, exponent | | | | as `marble` |
 *
 * p' is the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence
 * warp; r = sqrt(p'_x^2 + p'_y^2) is its distance from the z axis and phi its angle round it,
 * from 0 towards -y through pi/2 towards +x to 2 pi. T is POV-Ray's Turbulence with the noise
 * generator (docs/povray-semantics.md 11.4), which POV-Ray adds inside the pattern as well as
 * warping the point; only the x amount counts there. The value before the wave grows along z,
 * away from the axis and round it, so each band winds round the z axis and rises along it. The
 * default wave is the triangle, as in POV-Ray; the wave step is POV-Ray's (11.6). The map is a
 * blend.
 *
 * POV-Ray: `spiral1 arms` with its turbulence, noise_generator, frequency, phase and wave.
 */
#include "materials/mapping/pov_spiral.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Spiral1 {
    static constexpr const char* name = "spiral1";
    static double value(double w, double r) { return w; }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Spiral1::name,
        .summary = "A spiral of bands winding round the z axis: POV-Ray's spiral1",
        .doc = "POV-Ray `spiral1 arms` with its turbulence, frequency, phase and wave.",
        .schema = PovSpiralPattern<Spiral1>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(spiral1, PatternPlugin, PovSpiralPattern<Spiral1>, info)
}  // namespace specula
