// SPDX-License-Identifier: Apache-2.0
// How the samples of a pixel share an area light's grid of shadow rays
// (RenderOptions::area_light_rays, docs/sampling.md "Area lights"). A pixel's sample count is
// a multiple of its first count b (the fixed spp, or adaptive sampling's doublings of its
// first pass), so the grid can be cut into B blocks, B a divisor of b, with sample k tracing
// block k mod B only, each ray's weight times B: every block is traced equally often, and the
// pixel sums every ray of the grid with its own weight, as when each sample traced them all.
// The same image in the limit, for a B-th of the shadow rays.
//
// A block is a sub-lattice of the grid, every Bu-th column of every Bv-th row (Bu x Bv = B),
// so that each block spans the whole light as a coarser grid of it. A split is used only when
// its blocks weigh exactly alike (each 1/B of the light: POV-Ray's weights are not uniform,
// but its halving keeps most such lattices balanced), so that a point the whole light reaches
// gets all of it from every sample, with no noise where there is no shadow edge; otherwise a
// smaller B, down to 1 (every ray).
#pragma once

#include <unordered_map>
#include <vector>

namespace specula {

class Light;

/// One light's grid cut into blocks: block j's rays (ray k is row k / row, column k % row),
/// in increasing order. One block: every ray.
struct LightSplit {
    int blocks = 1;
    std::vector<std::vector<int>> rays;
};

/// The split of a grid of weights.size() rays in rows of `row`, with weights `weights`
/// (summing to 1), for samples in multiples of `base`: the most blocks, B dividing base, whose
/// sub-lattice blocks weigh 1/B each; among the lattices of that B, the one whose columns and
/// rows are thinned most alike.
LightSplit split_light(const std::vector<double>& weights, int row, int base);

/// Each light's split for one base, made on first use (a tracer's lights are its scene's).
class LightSplits {
  public:
    const LightSplit& of(const Light& light, int base);

  private:
    int m_base = 0;
    std::unordered_map<const Light*, LightSplit> m_cache;
};

}  // namespace specula
