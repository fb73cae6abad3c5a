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

#include <cstddef>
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

/// The rays one camera sample traces of a light's grid: `rays` nullptr for every ray (a
/// single ray, samples that share nothing, a grid that does not split), else its block's,
/// each weighing for `blocks` blocks.
struct LightBlock {
    const std::vector<int>* rays = nullptr;
    int blocks = 1;
};

/// Each light's split for one base, made on first use (a tracer's lights are its scene's).
class LightSplits {
  public:
    const LightSplit& of(const Light& light, int base);
    /// Sample `sample`'s block of `light`, whose grid has `count` rays, for samples in
    /// multiples of `base`. Inline, so that a point light or a 1-spp render asks no map.
    LightBlock block(const Light& light, int count, int base, int sample) {
        if (count <= 1 || base <= 1) return {};
        const LightSplit& s = of(light, base);
        if (s.blocks <= 1) return {};
        return {&s.rays[std::size_t(sample % s.blocks)], s.blocks};
    }

  private:
    int m_base = 0;
    std::unordered_map<const Light*, LightSplit> m_cache;
};

}  // namespace specula
