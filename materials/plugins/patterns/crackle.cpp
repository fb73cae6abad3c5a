// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `crackle` (pattern): POV-Ray's crackle, cells around random points (a Voronoi
 * diagram): the distances to the nearest three points, weighed by a form.
 *
 *   value = wave(clamp(f_1 d_1 + f_2 d_2 + f_3 d_3, 0, 1))     d_1 <= d_2 <= d_3
 *   value = wave(Noise_g(nearest point))                       (solid)
 *
 * | parameter | type   | default    | range      | doc                                       |
 * |-----------|--------|------------|------------|-------------------------------------------|
 * | metric    | number | 2          | [0.1, 100] | the distance's exponent (2 Euclidean)     |
 * | form      | vector | [-1, 1, 0] |            | weights of the three nearest distances    |
 * | offset    | number | 0          | [0, 10]    | added to every distance (its m-th power)  |
 * | solid     | bool   | false      |            | the noise at the nearest point: flat cells |
 * | turbulence, octaves, omega, lambda, noise_generator | | | | as `noise`            |
 * | frequency | number | 1          |            | repetitions per unit (0: none)            |
 * | phase     | number | 0          |            | offset added after the frequency          |
 * | wave      | enum   | ramp       |            | ramp, triangle, sine, scallop, cubic, poly      |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * One random point lies in every unit cube (materials/mapping/pov_crackle.h, from POV-Ray's
 * hash and random sequence); d_k is the distance to the k-th nearest, in the metric m:
 * (|dx|^m + |dy|^m + |dz|^m + offset^m)^(1/m). The default form <-1, 1, 0> is d_2 - d_1, 0 on
 * the cells' borders; <1, 0, 0> is d_1, 0 at the points. `solid` gives each cell one value,
 * POV-Ray's noise (generator g) at its point. The point is the pattern-space point in POV-Ray's
 * axes, moved by POV-Ray's turbulence warp (docs/povray-semantics.md 11.1). The map is a blend.
 * The value reads POV-Ray's noise when solid or turbulent (noise_generator serves `solid`).
 * The ranges of metric and offset keep every power finite: each candidate point lies within 3
 * units of the point on every axis.
 *
 * POV-Ray: `crackle metric m form <f> offset o [solid]` with its turbulence, noise_generator,
 * frequency, phase and wave.
 */
#include "materials/mapping/pov_crackle.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class CracklePattern final : public PovWarpedPattern {
  public:
    explicit CracklePattern(const ParamSet& p) : PovWarpedPattern(p, "crackle", p.flag("solid")) {
        m_crackle.metric = p.number("metric");
        m_crackle.form = p.vec("form");
        m_crackle.offset = p.number("offset");
        m_crackle.solid = p.flag("solid");
    }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return m_wave(m_crackle.value(point(q), m_warp.noise(), m_warp.generator()));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return m_wave(m_crackle.value(point_around(q, d), m_warp.noise(), m_warp.generator()));
    }

  private:
    PovCrackle m_crackle;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "crackle",
        .summary = "POV-Ray's crackle: cells around random points, by distance or solid",
        .doc = "POV-Ray's built-in crackle with metric, form, offset and solid.",
        .schema = pov_warped_schema(
            {number("metric", 2, 0.1, 100,
                    "the distance's exponent: 2 Euclidean, 1 the sum of the axes' distances"),
             vector("form", {-1, 1, 0}, "weights of the nearest, second and third distance"),
             number("offset", 0, 0, 10, "added to every distance (as its m-th power)"),
             flag("solid", false, "each cell one value: POV-Ray's noise at its random point")},
            true)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(crackle, PatternPlugin, CracklePattern, info)
}  // namespace specula
