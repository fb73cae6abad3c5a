// SPDX-License-Identifier: Apache-2.0
// The difference images of one comparison as the report shows them: a false-colour heat map
// on a stated scale, the mask of pixels off by more than 1/255, and the signed linear
// difference as EXR for tools (oiiotool, tev). The colour bar is drawn by the same heatmap()
// as the maps, so the legend cannot drift from the pictures.
#pragma once

#include <string>

#include "imaging/color.h"
#include "imaging/image.h"

namespace specula {

/// What write_diff_images wrote, paths relative to the report folder.
struct DiffImages {
    std::string heatmap, mask, diff_exr;
    /// The heat map's full scale: white at and above this max-channel |a - b| (linear).
    double scale = 0;
};

/// The heat map scale for a largest finite difference `max_abs`: the smallest 1, 2 or 5 x 10^k
/// at or above it (a round number a legend can state), and at least kMinHeatmapScale so that
/// identical images do not ask for a zero scale.
inline constexpr double kMinHeatmapScale = 1e-6;
double heatmap_scale(double max_abs);

/// Largest per-pixel max-channel |a - b| over the pixels finite in both images; 0 if none.
double max_finite_difference(const Image& a, const Image& b);

/// White where the 8-bit sRGB codes of `a` and `b` differ by more than 1 in any channel (the
/// frac_over_1_255 rule of compare_images), magenta where either is non-finite, else black.
Image over_1_255_mask(const Image& a, const Image& b, const ColorManager& cm);

/// a - b per channel (signed, linear; NaN/Inf propagate). Equal sizes (else InputError).
Image signed_difference(const Image& a, const Image& b);

/// A horizontal colour bar: column x shows heatmap() at the fraction x / (width - 1) of full
/// scale, display-encoded.
Image heatmap_colorbar(int width, int height);

/// Writes <dir>/heatmap_<pair>.png, mask_<pair>.png and diff_<pair>.exr (a - b, float) for `a`
/// against `b`, both scene-linear; `rel` is `dir` relative to the report folder.
DiffImages write_diff_images(const Image& a, const Image& b, const ColorManager& cm,
                             const std::string& dir, const std::string& rel,
                             const std::string& pair);

}  // namespace specula
