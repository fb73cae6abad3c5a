// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's error estimate and its rounds: per pixel, the running mean and variance
// of its samples, the standard error of the pixel's mean from them, and which pixels the next
// round refines so that the image's estimated RMSE reaches RenderOptions::error_target.
//
// The metric is linear RGB with every sample clamped to [0, 1], the range a display shows: an
// error is counted where it can be seen (a highlight above white stays white however its
// samples vary), and in the unit of the RMSE the benchmark measures against its references
// (validation/metrics.h), so that a target and a measured error compare directly. Per pixel
// the squared standard error is the mean over the three channels of variance / n; the
// image's estimated RMSE is the root of its mean over the pixels, and the render stops when
// that is at or below the target (or no pixel may take more samples).
//
// Each round doubles the samples of the pixels where that buys the most: doubling pixel p's
// n samples costs n and is expected to halve its squared error e, so pixels are taken in
// order of e / n until the expected image error reaches the target. The sample variance
// assumes independent samples; the scrambled Sobol points are stratified, which makes the true
// error of a smooth pixel smaller (the estimate is conservative there), and an edge that no
// sample of a pixel has met gives no variance at all. So the first round ranks each pixel by
// the largest estimate of its 3 x 3 neighbourhood (edges are continuous across pixels); later
// rounds by its own. A pixel whose first samples are all identical, and whose neighbours'
// are too (one surface, no shadow edge, no texture or highlight variation near it), has zero
// variance and takes no more samples: the first pass is all it costs.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/common.hpp>

#include <glm/vec3.hpp>
#include "renderer/render.h"

namespace specula {

/// One pixel's samples so far, by Welford's update (stable in float: no difference of large
/// sums). m2 is the sum of squared deviations from the mean, per channel.
struct PixelMoments {
    glm::vec3 mean{0.0f}, m2{0.0f};
    int n = 0;

    void add(const glm::vec3& sample) {
        const glm::vec3 c = glm::clamp(sample, glm::vec3(0.0f), glm::vec3(1.0f));
        ++n;
        const glm::vec3 d = c - mean;
        mean += d / float(n);
        m2 += d * (c - mean);
    }

    /// The squared standard error of the pixel's mean, averaged over the channels; 0 before
    /// two samples (nothing to estimate from: the first pass always takes at least two).
    float squared_error() const {
        if (n < 2) return 0.0f;
        return (m2.x + m2.y + m2.z) / (3.0f * float(n - 1) * float(n));
    }
};

/// The samples every pixel takes before the first round: `spp`, or 4 when spp is 1, at most
/// max_spp.
inline int adaptive_first_pass(const RenderOptions& opts) {
    return std::min(opts.spp > 1 ? opts.spp : 4, opts.max_spp);
}

/// The next sample count of a pixel that needs more: twice what it has (so every count is a
/// power-of-two multiple of the first pass, and the scrambled Sobol prefix stays a net),
/// capped at max_spp.
inline int next_sample_count(int n, int max_spp) {
    return std::min(2 * n, max_spp);
}

/// Marks in `refine` the pixels the next round doubles, given each pixel's rank value
/// (its squared error, or its neighbourhood's in the first round): those below max_spp, by
/// decreasing rank / n, until the expected image mean squared error is at or below target2.
/// Ties go to the lower index, so the choice does not depend on the thread count. Returns how
/// many it marked (0: the render is done).
std::size_t choose_refinements(const std::vector<PixelMoments>& m, const std::vector<float>& rank,
                               double target2, int max_spp, std::vector<char>& refine);

}  // namespace specula
