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
// Unless the caller asks for a first pass of several samples (RenderOptions::spp > 1), every
// pixel first takes one sample at its centre, POV-Ray's one ray. A centre is exact where the
// image is linear across the pixel (its value is then the pixel's mean), so its error comes
// from what bends or breaks there: its estimate is the squared second difference of the
// centres around it, per axis, over 12. Beside a step h between two centres that is h^2/12,
// twice the expected squared error (the step lies in the pixel with probability 1/2, at a
// uniform depth of at most half a pixel: h^2/24); among centres that vary as independent
// noise of variance s^2 it is s^2, the error of one sample; on a smooth curve it is above the
// error (f''/24)^2 by its own factor. A detail thinner than a pixel that lies between the
// centres is seen by none of them: a first net (--spp 4) is the choice for such a scene.
// Pixels chosen from the centre pass drop their centre and take a first net of 4 scrambled
// Sobol samples, whose variance then estimates them, with the centre's estimate counted as
// one more squared deviation.
//
// Each round gives more samples to the pixels short of their best count. With pixel p's
// samples varying as sigma^2 = e n (e its squared error at n samples), the image's error at a
// given total count is least when each n is proportional to sigma, sigma / sqrt(lambda),
// where lambda makes those counts' errors sum to the target; a pixel short of its count by
// more than a factor sqrt(2) takes its next one (a first net, or twice its samples, so every
// count is a power-of-two multiple of the net and each pixel's samples stay a net). When no
// pixel is short and the target is still above, the pixels that buy most double, by
// decreasing e / n, until the expected error reaches it. The sample variance assumes
// independent samples; the scrambled Sobol points are stratified, which makes the true error
// of a smooth pixel smaller (the estimate is conservative there), and an edge that no sample
// of a pixel has met gives no variance at all. So a pixel's first round after its first net
// ranks it by the largest estimate of its 3 x 3 neighbourhood's nets (edges are continuous
// across pixels); later rounds by its own. A pixel whose centre lies on a plane of its
// neighbours' (one surface, no shadow edge, no texture or highlight variation near it) has a
// zero estimate and takes no more samples: the centre is all it costs.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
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
    // The squared error of a pixel known by its centre alone (centre_error), which its own
    // samples cannot give.
    float prior = 0.0f;

    void add(const glm::vec3& sample) {
        const glm::vec3 c = glm::clamp(sample, glm::vec3(0.0f), glm::vec3(1.0f));
        ++n;
        const glm::vec3 d = c - mean;
        mean += d / float(n);
        m2 += d * (c - mean);
    }

    /// The squared standard error of the pixel's mean, averaged over the channels: from its
    /// samples' variance, with a centre's estimate `prior` counted as one more squared
    /// deviation (so that a net whose samples all missed the edge its centre pass saw still
    /// shows it, less as samples come); `prior` alone before two samples.
    float squared_error() const {
        if (n < 2) return prior;
        const float dof = float(n - 1) + (prior > 0.0f ? 1.0f : 0.0f);
        return ((m2.x + m2.y + m2.z) / 3.0f + prior) / (dof * float(n));
    }
};

/// The first net of a pixel's samples: `spp`, or 4 when spp is 1, at most max_spp.
inline int adaptive_first_pass(const RenderOptions& opts) {
    return std::min(opts.spp > 1 ? opts.spp : 4, opts.max_spp);
}

/// Whether every pixel first takes its centre alone: unless the caller gives a first pass of
/// several samples.
inline bool adaptive_centre_pass(const RenderOptions& opts) {
    return opts.spp <= 1;
}

/// The estimated squared error of pixel (x, y) known by its centre alone, from the centres of
/// the image (width x height; `at(u, v)` the centre of pixel (u, v), clamped to [0, 1]): the
/// mean over the channels of the squared second differences across x and across y, over 12.
/// A neighbour beyond the image's border counts as the pixel itself.
template <class At>
float centre_error(At at, int width, int height, int x, int y) {
    const glm::vec3 m = at(x, y);
    const glm::vec3 dx = at(std::max(0, x - 1), y) + at(std::min(width - 1, x + 1), y) - 2.0f * m;
    const glm::vec3 dy = at(x, std::max(0, y - 1)) + at(x, std::min(height - 1, y + 1)) - 2.0f * m;
    const glm::vec3 e = dx * dx + dy * dy;
    return (e.x + e.y + e.z) / (3.0f * 12.0f);
}

/// The next sample count of a pixel that needs more: twice what it has (so every count is a
/// power-of-two multiple of the first pass, and the scrambled Sobol prefix stays a net),
/// capped at max_spp.
inline int next_sample_count(int n, int max_spp) {
    return std::min(2 * n, max_spp);
}

/// Marks in `refine` the pixels the next round gives more samples, given each pixel's rank
/// value (its squared error, or its neighbourhood's after its first net): those below
/// max_spp whose count is short of its best, or, when none is, by decreasing rank / n until
/// the expected image mean squared error is at or below target2 (ties to the lower index).
/// The image is rows of `width` pixels, taken on `threads` workers (0: every core); the sums
/// go row by row and the rows' in order, so the choice does not depend on the thread count.
/// Returns how many it marked (0: the render is done).
std::size_t choose_refinements(std::span<const PixelMoments> m, std::span<const float> rank,
                               int width, double target2, int max_spp, int threads,
                               std::span<char> refine);

}  // namespace specula
