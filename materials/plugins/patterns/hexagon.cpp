// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `hexagon` (pattern): hexagons tiling the x-z plane in three entries, as columns along
 * y: POV-Ray's hexagon.
 *
 *   value = the entry (0, 1 or 2) of the hexagon holding (p'_x, p'_z)
 *
 * | parameter | type | default | range | doc |
 * |-----------|------|---------|-------|-----|
 * | turbulence, octaves, omega, lambda | | | | as `gradient` |
 *
 * The hexagons have sides of 1, with corners on the x axis, and one of entry 0 is centred on
 * the origin; no two neighbours share an entry. The map is a list of three entries (`colors` or `values`). p' is
 * the pattern-space point in POV-Ray's axes (z mirrored) moved by POV-Ray's turbulence warp
 * (docs/povray-semantics.md 11.1).
 *
 * POV-Ray's hexagon_pattern (docs/povray-semantics.md 11.5) folds the plane into a period of
 * 6 x 6 cells of 1/2 by sqrt(3)/2: cells off the hexagons' slanted sides take their entry from
 * their column and row alone, and the others from the side of the slant the point lies on.
 * Like checker it has no frequency, phase or wave: POV-Ray would blend between its entries
 * there, which a list does not.
 *
 * POV-Ray: `hexagon A, B, C` with its turbulence after the entries.
 */
#include <cmath>

#include "materials/mapping/pov_pattern.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

// The cell of POV-Ray's grid: half a unit across, and down the decimals 0.866025404 that
// POV-Ray writes for sqrt(3)/2, whose double differs from that of sqrt(3)/2 by 2e-10 and so
// moves the hexagons' edges far from the origin.
constexpr double kColumn = 0.5;
constexpr double kRow = 0.866025404;
constexpr int kCells = 6;  // the period of the grid, in cells along each axis

// A coordinate's cell in the period, folded there first; a coordinate that rounding leaves a
// hair below 0 is in no cell (-1), as in POV-Ray.
int cell(double& v) {
    v -= std::floor(v / kCells) * kCells;
    return v >= 0 ? int(std::floor(v)) % kCells : -1;
}

double hexagon(const glm::dvec3& p) {
    // POV-Ray's tiling is mirrored in x, and moved by one period in z rather than mirrored.
    const double z = p.z < 0 ? kCells * kRow - std::abs(p.z) : p.z;
    double xs = std::abs(p.x) / kColumn, zs = z / kRow;
    const int col = cell(xs), row = cell(zs);
    if (col < 0 || row < 0) return 0;
    if (col == 0 || col == 5) return (row + 1) / 2 % 3;
    if (col == 2 || col == 3) return (row / 2 + 2) % 3;
    // Columns 1 and 4 hold the slanted sides, one diagonal per cell; flipping x in every other
    // cell makes each rise from the cell's low corner.
    double xl = xs - col;
    const double zl = zs - row;
    if ((col + row) % 2 == 1) xl = 1.0 - xl;
    if (xl == 0.0) xl = 0.0001;  // POV-Ray's guard against dividing by 0
    return zl / xl < 1.0 ? 2 * row % 3 : (2 * row + 2) % 3;
}

class HexagonPattern final : public Pattern {
  public:
    explicit HexagonPattern(const ParamSet& p) : m_warp(p, false) {}
    void prepare(const PatternContext& ctx) override { m_warp.prepare(ctx, "hexagon"); }
    double value(const glm::dvec3& q, const SurfaceInteraction&) const override {
        return hexagon(m_warp(q));
    }

  private:
    PovWarp m_warp;
};

const PluginInfo& info() {
    static const PluginInfo i{.kind = PluginKind::Pattern,
                              .name = "hexagon",
                              .summary = "Hexagons in the x-z plane, three entries",
                              .doc = "POV-Ray `hexagon A, B, C` with its turbulence.",
                              .schema = ParamSchema(Turbulence::params()),
                              .pattern = {MapStyle::List, 3}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(hexagon, PatternPlugin, HexagonPattern, info)
}  // namespace specula
