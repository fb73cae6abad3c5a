// SPDX-License-Identifier: Apache-2.0
// Image comparison metrics (absolute error, RMSE/PSNR, an 8-bit display-space tail count,
// CIEDE2000 of the displayed colours, non-finite pixels), the per-channel statistics of two
// images, and the difference heat map drawn in reports.
#pragma once

#include <array>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "imaging/color.h"
#include "imaging/image.h"

namespace specula {

/// Comparison of two scene-linear images of equal size.
struct Metrics {
    /// Over all channel values (pixels x 3) of the linear images, accumulated in double.
    double mean_abs = 0, max_abs = 0, rmse = 0;
    /// 20 log10(peak / rmse), peak = max(1, largest finite |value| in either image).
    /// +inf when rmse == 0; -inf when there are non-finite pixels.
    double psnr = 0;
    /// Fraction of pixels whose 8-bit sRGB codes (display transform, quantize_8bit) differ by
    /// more than 1 in any channel. Non-finite pixels count as over.
    double frac_over_1_255 = 0;
    /// Pixels with a NaN/Inf channel in either image. Any makes mean/max/rmse = +inf, so a
    /// threshold test can never pass with non-finite pixels.
    std::size_t nonfinite = 0;
    /// Location of max_abs (of the first non-finite pixel, when there is one).
    int max_x = 0, max_y = 0;
    /// Per-pixel CIEDE2000 (kL = kC = kH = 1) of the colours the sRGB display shows: each
    /// channel clamped to [0, 1], then Rec.709 -> XYZ -> L*a*b* (D65). Mean, 95th percentile
    /// (nearest rank) and maximum over the finite pixels only: non-finite ones are already in
    /// `nonfinite`, and skipping them keeps these informative about the rest of the image.
    /// Informational (no threshold): catches colour and gamma mistakes that absolute errors
    /// weigh poorly.
    double de2000_mean = 0, de2000_p95 = 0, de2000_max = 0;
};

/// Compares `a` with `b`, both scene-linear and of equal size (else InputError naming both
/// sizes). `cm` supplies the display transform for frac_over_1_255.
Metrics compare_images(const Image& a, const Image& b, const ColorManager& cm);

/// Per-channel (R, G, B) statistics of two scene-linear images over all their pixels, for
/// scenes whose every pixel has the same expected value but random noise around it (POV-Ray's
/// unseeded crand): there a pixel-wise comparison measures the noise, these its distribution.
/// Accumulated in double; std is the population standard deviation (divided by the count).
struct ImageStatistics {
    std::array<double, 3> mean_a{}, std_a{}, mean_b{}, std_b{};
    /// max over channels of |mean_a - mean_b|.
    double mean_difference = 0;
    /// max over channels of |std_a / std_b - 1|; a channel whose std_b is 0 counts 0 when
    /// std_a is 0 too, else +inf.
    double std_ratio_error = 0;
};

/// The statistics of `a` and `b`, of equal size (else InputError naming both sizes). Both
/// errors are +inf when either image has a non-finite value, so no threshold can pass; the
/// means and stds are then those of the values as they are (possibly NaN or infinite). An
/// empty image gives all zeros.
ImageStatistics image_statistics(const Image& a, const Image& b);

/// Heat map of the per-pixel maximum channel |a - b|, display-encoded (write it with
/// write_png8): exactly 0 is black, then a ramp dark blue -> blue -> green -> yellow -> red
/// -> white that reaches white at `full_scale` (> 0) and stays white above. Pixels that are
/// non-finite in either image are magenta.
Image heatmap(const Image& a, const Image& b, double full_scale);

/// Keys mean_abs, max_abs, rmse, psnr, frac_over_1_255, nonfinite, max_x, max_y, de2000_mean,
/// de2000_p95, de2000_max.
/// Infinities become null: psnr null means identical images when nonfinite == 0.
nlohmann::json to_json(const Metrics& m);

/// Keys mean_a, std_a, mean_b, std_b (arrays R, G, B), mean_difference, std_ratio_error.
/// Non-finite values become null: an error null means +inf.
nlohmann::json to_json(const ImageStatistics& s);

}  // namespace specula
