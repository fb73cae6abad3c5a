// SPDX-License-Identifier: Apache-2.0
#include "renderer/light_split.h"

#include <cmath>
#include <limits>

#include "materials/model/shading.h"

namespace specula {
namespace {

// The blocks of the Bu x Bv sub-lattices of a row x rows grid: block (col % Bu) + Bu (row % Bv).
std::vector<std::vector<int>> lattice_blocks(int count, int row, int bu, int bv) {
    std::vector<std::vector<int>> blocks(std::size_t(bu * bv));
    for (int k = 0; k < count; ++k)
        blocks[std::size_t(k % row % bu + bu * (k / row % bv))].push_back(k);
    return blocks;
}

bool balanced(const std::vector<std::vector<int>>& blocks, const std::vector<double>& weights) {
    const double share = 1.0 / double(blocks.size());
    for (const std::vector<int>& b : blocks) {
        double w = 0;
        for (int k : b)
            w += weights[std::size_t(k)];
        if (!(std::abs(w - share) <= 1e-9 * share)) return false;
    }
    return true;
}

}  // namespace

LightSplit split_light(const std::vector<double>& weights, int row, int base) {
    const int count = int(weights.size());
    const int rows = row > 0 ? count / row : 0;
    LightSplit out;
    if (row > 0 && rows * row == count)
        for (int b = std::min(base, count); b > 1; --b) {
            if (base % b != 0) continue;
            double best = std::numeric_limits<double>::infinity();
            for (int bu = 1; bu <= b; ++bu) {
                const int bv = b / bu;
                if (b % bu != 0 || bu > row || bv > rows) continue;
                std::vector<std::vector<int>> blocks = lattice_blocks(count, row, bu, bv);
                if (!balanced(blocks, weights)) continue;
                // A block's rays as evenly spaced across the grid in both directions as the
                // grid's own: every bu-th column and every bv-th row, bu as close to bv.
                const double shape = std::abs(std::log(double(bu) / double(bv)));
                if (shape < best) {
                    best = shape;
                    out.blocks = b;
                    out.rays = std::move(blocks);
                }
            }
            if (out.blocks > 1) return out;
        }
    out.blocks = 1;
    out.rays.assign(1, {});
    for (int k = 0; k < count; ++k)
        out.rays[0].push_back(k);
    return out;
}

const LightSplit& LightSplits::of(const Light& light, int base) {
    if (base != m_base) {
        m_cache.clear();
        m_base = base;
    }
    auto it = m_cache.find(&light);
    if (it != m_cache.end()) return it->second;
    std::vector<double> w(std::size_t(light.shadow_ray_count()));
    for (std::size_t k = 0; k < w.size(); ++k)
        w[k] = light.shadow_ray_weight(int(k));
    return m_cache.emplace(&light, split_light(w, light.shadow_ray_row(), base)).first->second;
}

}  // namespace specula
