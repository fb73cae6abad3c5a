// SPDX-License-Identifier: Apache-2.0
// Which pixels adaptive sampling's next round refines (renderer/adaptive.h).
#include "renderer/adaptive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "imaging/pixel_allocator.h"
#include "renderer/tiles.h"

namespace specula {

namespace {

// One row's part of the image's sums: its squared error, the part of it in pixels that may
// take no more samples, the others' sigma = sqrt(rank n), and how many pixels it marked.
struct RowSums {
    double sum = 0, fixed = 0, spread = 0;
    std::size_t chosen = 0;
};

bool may_refine(const PixelMoments& m, float rank, int max_spp) {
    return m.n < max_spp && rank > 0.0f;
}

}  // namespace

std::size_t choose_refinements(std::span<const PixelMoments> m, std::span<const float> rank,
                               int width, double target2, int max_spp, int threads,
                               std::span<char> refine) {
    const std::size_t pixels = m.size(), w = std::size_t(width);
    const int height = width > 0 ? int(pixels / w) : 0;
    std::vector<RowSums> rows(static_cast<std::size_t>(height));
    for_rows(height, threads, [&](int y) {
        RowSums& r = rows[std::size_t(y)];
        for (std::size_t p = std::size_t(y) * w, end = p + w; p < end; ++p) {
            const double e = double(m[p].squared_error());
            r.sum += e;
            if (may_refine(m[p], rank[p], max_spp))
                r.spread += std::sqrt(double(rank[p]) * double(m[p].n));
            else
                r.fixed += e;
        }
    });
    double sum = 0, fixed = 0, spread = 0;
    for (const RowSums& r : rows) {
        sum += r.sum;
        fixed += r.fixed;
        spread += r.spread;
    }
    const double goal = target2 * double(pixels);
    double excess = sum - goal;
    if (!(excess > 0)) {
        std::fill(refine.begin(), refine.end(), 0);
        return 0;
    }
    // The counts that reach the target for the fewest samples: with pixel p's error
    // sigma^2 / n, the sum of the errors at a total count is least when every n is sigma /
    // sqrt(lambda), its error then sigma sqrt(lambda); lambda is the one whose errors sum to
    // what the fixed pixels leave of the goal. A pixel takes its next count when its n is
    // short of that by more than a factor sqrt(2), that is when rank / n > 2 lambda.
    if (goal > fixed && spread > 0) {
        const double root = (goal - fixed) / spread;
        const double limit = 2.0 * root * root;
        for_rows(height, threads, [&](int y) {
            RowSums& r = rows[std::size_t(y)];
            for (std::size_t p = std::size_t(y) * w, end = p + w; p < end; ++p) {
                const bool short_of =
                    may_refine(m[p], rank[p], max_spp) && double(rank[p]) / double(m[p].n) > limit;
                refine[p] = short_of;
                r.chosen += short_of;
            }
        });
        std::size_t chosen = 0;
        for (const RowSums& r : rows)
            chosen += r.chosen;
        if (chosen) return chosen;
    }
    // Every count is at or near its best and the target is still above: double the pixels
    // that buy the most, by decreasing rank / n, until the expected error reaches it.
    std::fill(refine.begin(), refine.end(), 0);
    struct Buy {
        float gain;  // rank / n
        std::uint32_t p;
    };
    // Reserved at once, on huge pages: growing it page by page would fault more than it sorts.
    std::vector<Buy, PixelAllocator<Buy>> order;
    order.reserve(pixels);
    for (std::size_t p = 0; p < pixels; ++p)
        if (may_refine(m[p], rank[p], max_spp))
            order.push_back({rank[p] / float(m[p].n), std::uint32_t(p)});
    const auto before = [](const Buy& a, const Buy& b) {
        return a.gain != b.gain ? a.gain > b.gain : a.p < b.p;
    };
    // The order is total (ties go to the lower index), so sorting it a chunk at a time, each
    // chunk the next best of the rest, gives the full sort's prefix; the walk usually stops
    // within the first chunk, a small share of the pixels.
    std::size_t chosen = 0, sorted = 0;
    for (std::size_t chunk = 4096; excess > 0 && sorted < order.size(); chunk *= 4) {
        const auto from = order.begin() + std::ptrdiff_t(sorted);
        const auto to = order.begin() + std::ptrdiff_t(std::min(order.size(), sorted + chunk));
        std::nth_element(from, to - 1, order.end(), before);
        std::sort(from, to, before);
        for (auto b = from; b != to && excess > 0; ++b) {
            refine[b->p] = 1;
            ++chosen;
            excess -= 0.5 * double(rank[b->p]);
        }
        sorted = std::size_t(to - order.begin());
    }
    return chosen;
}

}  // namespace specula
