// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `cells` (pattern): POV-Ray's cells, one random value per unit cube.
 *
 *   value = wave(R(hash(floor(p_x + 1e-10), floor(p_y + 1e-10), floor(p_z + 1e-10))))
 *
 * | parameter | type   | default | range | doc                                  |
 * |-----------|--------|---------|-------|--------------------------------------|
 * | turbulence, octaves, omega, lambda | | | | as `noise`                     |
 * | frequency | number | 1       |       | repetitions per unit (0: none)       |
 * | phase     | number | 0       |       | offset added after the frequency     |
 * | wave      | enum   | ramp    |       | ramp, triangle, sine, scallop, cubic, poly |
 * | exponent | number | 1 | 0..1000 | the poly wave's value^exponent |
 *
 * R is POV-Ray's pattern random sequence and hash its Hash3d (materials/mapping/pov_noise.h:
 * PovNoise::pattern_random, PovNoise::hash3), in [0, 1). The 1e-10 nudge puts a point on a
 * face in the cube on its positive side, as in checker. p is the pattern-space point in
 * POV-Ray's axes moved by POV-Ray's turbulence warp (docs/povray-semantics.md 11.1), the only
 * noise it reads. The map is a blend, so the cubes take colours from anywhere along it.
 *
 * POV-Ray: `cells` with its turbulence, frequency, phase and wave.
 */
#include <algorithm>

#include "materials/mapping/pov_crackle.h"
#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// POV-Ray's nudge onto a face's positive side.
constexpr double kFaceNudge = 1e-10;

class CellsPattern final : public PovWarpedPattern {
  public:
    explicit CellsPattern(const ParamSet& p) : PovWarpedPattern(p, "cells", false) {}
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return at(point(q));
    }
    double value_around(const glm::dvec3& q, const glm::dvec3& d,
                        const SurfaceInteraction&) const override {
        return at(point_around(q, d));
    }

  private:
    double at(const glm::dvec3& p) const {
        const int h =
            PovNoise::hash3(pov_floor_int(p.x + kFaceNudge), pov_floor_int(p.y + kFaceNudge),
                            pov_floor_int(p.z + kFaceNudge));
        return m_wave(std::min(PovNoise::pattern_random(std::size_t(h)), 1.0));
    }
};

const PluginInfo& info() {
    static const PluginInfo i{.kind = PluginKind::Pattern,
                              .name = "cells",
                              .summary = "POV-Ray's cells: one random value per unit cube",
                              .doc = "POV-Ray's built-in cells.",
                              .schema = pov_warped_schema({}, false)};
    return i;
}

}  // namespace
SPECULA_PLUGIN(cells, PatternPlugin, CellsPattern, info)
}  // namespace specula
