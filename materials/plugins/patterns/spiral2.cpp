// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `spiral2` (pattern): spiral bands round the z axis crossed by rings, POV-Ray's spiral2.
 *
 *   value = wave(tri(r) + tri(w)),  w = p'_z + r + arms phi / (2 pi) + turbulence_x T(p')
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
 * warping the point; only the x amount counts there. tri is POV-Ray's triangle wave (2 o for a
 * fraction o < 1/2, else 2 (1 - o)), so the value before the wave lies in [0, 2]. The default
 * wave is the triangle, as in POV-Ray; the wave step is POV-Ray's (11.6). The map is a blend.
 *
 * POV-Ray: `spiral2 arms` with its turbulence, noise_generator, frequency, phase and wave.
 */
#include "materials/mapping/pov_spiral.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

struct Spiral2 {
    static constexpr const char* name = "spiral2";
    static double value(double w, double r) { return pov_triangle_wave(r) + pov_triangle_wave(w); }
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = Spiral2::name,
        .summary = "A spiral round the z axis crossed by rings: POV-Ray's spiral2",
        .doc = "POV-Ray `spiral2 arms` with its turbulence, frequency, phase and wave.",
        .schema = PovSpiralPattern<Spiral2>::schema()};
    return i;
}

}  // namespace
SPECULA_PLUGIN(spiral2, PatternPlugin, PovSpiralPattern<Spiral2>, info)
}  // namespace specula
