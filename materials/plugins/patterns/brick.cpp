// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `brick` (pattern): a wall of bricks in courses along y, mortar between them: POV-Ray's
 * brick, two entries.
 *
 *   value = 0 in the mortar, 1 in a brick
 *
 * | parameter  | type   | default      | range          | doc                                 |
 * |------------|--------|--------------|----------------|-------------------------------------|
 * | brick_size | vector | [8, 3, 4.5]  | each > 0       | a brick's width (x), height (y) and depth (z) with its mortar |
 * | mortar     | number | 0.5          | >= 0           | the mortar's thickness              |
 * | turbulence, octaves, omega, lambda | | | | as `gradient` |
 *
 * The map is a list of two entries (`colors` or `values`), the first the mortar's. Courses are
 * brick_size.y high; every other course is shifted by half a brick along x and along z, so the
 * head joints alternate on the wall's faces in x and in z alike. p' is the pattern-space point
 * in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence warp (docs/povray-semantics.md
 * 11.1).
 *
 * POV-Ray's brick_pattern (docs/povray-semantics.md 11.5): POV-Ray keeps the mortar less 2e-10
 * in single precision, m, shifts the point by m + 1e-10 on every axis, and finds a joint where
 * the fraction of a coordinate over the brick's size (its truncation's, plus 1 below 0) is at
 * most m over that size: the bed joints along y first, then the head joints along x and z, each
 * offset by half a brick in the courses where the course's own fraction, over twice the height,
 * exceeds 1/2 (x) or does not (z). Like checker it has no frequency, phase or wave.
 *
 * POV-Ray: `brick A, B brick_size <w, h, d> mortar m` with its turbulence (the size as
 * written: its components are lengths, unchanged by the mirrored z).
 */
#include <cmath>
#include <limits>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// POV-Ray's EPSILON, by which it moves the mortar and the point off the joints' edges.
constexpr double kEdge = 1e-10;

// POV-Ray's fraction here: less the truncation, so negative values are moved up by 1.
double fraction(double v) {
    const double f = v - std::trunc(v);
    return f < 0 ? f + 1.0 : f;
}

class BrickPattern final : public Pattern {
  public:
    explicit BrickPattern(const ParamSet& p)
        : m_size(p.vec("brick_size")),
          m_mortar(float(p.number("mortar") - 2 * kEdge)),
          m_warp(p, false) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, "brick"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        const glm::dvec3 p = m_warp(q) + (kEdge + m_mortar);
        const double course = p.y / m_size.y;
        if (fraction(course) <= m_mortar / m_size.y) return 0;  // a bed joint
        const bool even = fraction(course * 0.5) <= 0.5;
        if (fraction(p.x / m_size.x + (even ? 0.0 : 0.5)) <= m_mortar / m_size.x) return 0;
        if (fraction(p.z / m_size.z + (even ? 0.5 : 0.0)) <= m_mortar / m_size.z) return 0;
        return 1;
    }

  private:
    glm::dvec3 m_size;
    double m_mortar;  // as POV-Ray stores it: less 2e-10, in single precision
    PovWarp m_warp;
};

const PluginInfo& info() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    static const PluginInfo i{
        .kind = PluginKind::Pattern,
        .name = "brick",
        .summary = "Bricks in courses along y with mortar between, two entries (mortar, brick)",
        .doc = "POV-Ray `brick A, B brick_size <w, h, d> mortar m` with its turbulence.",
        .schema = ParamSchema{positive_vector("brick_size", {8, 3, 4.5},
                                              "a brick's width, height and depth with its mortar"),
                              number("mortar", 0.5, 0, kInf, "the mortar's thickness")}
                      .with(Turbulence::params()),
        .pattern = {MapStyle::List, 2}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(brick, PatternPlugin, BrickPattern, info)
}  // namespace specula
