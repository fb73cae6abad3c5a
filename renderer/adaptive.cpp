// SPDX-License-Identifier: Apache-2.0
// Which pixels adaptive sampling's next round refines (renderer/adaptive.h).
#include "renderer/adaptive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace specula {

std::size_t choose_refinements(const std::vector<PixelMoments>& m, const std::vector<float>& rank,
                               double target2, int max_spp, std::vector<char>& refine) {
    const std::size_t pixels = m.size();
    std::fill(refine.begin(), refine.end(), 0);
    // The image's squared error summed over its pixels, the part of it in pixels that may
    // take no more samples, and the sum of the others' sigma = sqrt(rank n).
    double sum = 0, fixed = 0, spread = 0;
    std::vector<std::uint32_t> order;
    for (std::size_t p = 0; p < pixels; ++p) {
        const double e = double(m[p].squared_error());
        sum += e;
        if (m[p].n < max_spp && rank[p] > 0.0f) {
            order.push_back(std::uint32_t(p));
            spread += std::sqrt(double(rank[p]) * double(m[p].n));
        } else {
            fixed += e;
        }
    }
    const double goal = target2 * double(pixels);
    double excess = sum - goal;
    if (!(excess > 0)) return 0;
    std::size_t chosen = 0;
    // The counts that reach the target for the fewest samples: with pixel p's error
    // sigma^2 / n, the sum of the errors at a total count is least when every n is sigma /
    // sqrt(lambda), its error then sigma sqrt(lambda); lambda is the one whose errors sum to
    // what the fixed pixels leave of the goal. A pixel takes its next count when its n is
    // short of that by more than a factor sqrt(2), that is when rank / n > 2 lambda.
    if (goal > fixed && spread > 0) {
        const double root = (goal - fixed) / spread;
        const double limit = 2.0 * root * root;
        for (const std::uint32_t p : order)
            if (double(rank[p]) / double(m[p].n) > limit) {
                refine[p] = 1;
                ++chosen;
            }
        if (chosen) return chosen;
    }
    // Every count is at or near its best and the target is still above: double the pixels
    // that buy the most, by decreasing rank / n, until the expected error reaches it.
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const float ka = rank[a] / float(m[a].n), kb = rank[b] / float(m[b].n);
        return ka != kb ? ka > kb : a < b;
    });
    for (const std::uint32_t p : order) {
        if (!(excess > 0)) break;
        refine[p] = 1;
        ++chosen;
        excess -= 0.5 * double(rank[p]);
    }
    return chosen;
}

float centre_error(const std::vector<glm::vec3>& c, int width, int height, int x, int y) {
    const auto at = [&](int u, int v) {
        return c[std::size_t(v) * std::size_t(width) + std::size_t(u)];
    };
    const glm::vec3 m = at(x, y);
    const glm::vec3 dx = at(std::max(0, x - 1), y) + at(std::min(width - 1, x + 1), y) - 2.0f * m;
    const glm::vec3 dy = at(x, std::max(0, y - 1)) + at(x, std::min(height - 1, y + 1)) - 2.0f * m;
    const glm::vec3 e = dx * dx + dy * dy;
    return (e.x + e.y + e.z) / (3.0f * 12.0f);
}

}  // namespace specula
