// SPDX-License-Identifier: Apache-2.0
// Which pixels adaptive sampling's next round refines (renderer/adaptive.h).
#include "renderer/adaptive.h"

#include <algorithm>
#include <cstdint>

namespace specula {

std::size_t choose_refinements(const std::vector<PixelMoments>& m, const std::vector<float>& rank,
                               double target2, int max_spp, std::vector<char>& refine) {
    const std::size_t pixels = m.size();
    std::fill(refine.begin(), refine.end(), 0);
    double sum = 0;  // the image's squared error, summed over its pixels
    std::vector<std::uint32_t> order;
    for (std::size_t p = 0; p < pixels; ++p) {
        sum += double(m[p].squared_error());
        if (m[p].n < max_spp && rank[p] > 0.0f) order.push_back(std::uint32_t(p));
    }
    double excess = sum - target2 * double(pixels);
    if (!(excess > 0)) return 0;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const float ka = rank[a] / float(m[a].n), kb = rank[b] / float(m[b].n);
        return ka != kb ? ka > kb : a < b;
    });
    std::size_t chosen = 0;
    for (const std::uint32_t p : order) {
        if (!(excess > 0)) break;
        refine[p] = 1;
        ++chosen;
        excess -= 0.5 * double(rank[p]);
    }
    return chosen;
}

}  // namespace specula
