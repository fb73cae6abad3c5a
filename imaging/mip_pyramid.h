// SPDX-License-Identifier: Apache-2.0
// MipPyramid: the successive half-resolution levels of a float texture (Williams, "Pyramidal
// parametrics", SIGGRAPH 1983) and trilinear lookup in them, for texture filtering whose cost
// does not grow with the pixel's footprint.
#pragma once

#include <cstddef>
#include <vector>

#include "imaging/texture_wrap.h"

namespace specula {

/// One level of a pyramid: `width * height * channels` floats, row-major, row 0 at the top,
/// channels interleaved (the layout of Texture::texels).
struct MipLevel {
    const float* texels = nullptr;
    int width = 0;
    int height = 0;
    int channels = 0;

    const float* texel(int x, int y) const {
        return texels + (std::size_t(y) * width + x) * channels;
    }
};

/// Levels 0 (the source) to levels() - 1 (1x1). Level k + 1 has max(1, floor(n / 2)) texels
/// along each axis of n texels of level k (the OpenGL size rule), and each of its texels is
/// the exact area average of the level-k texels it covers: for even n that is the 2x2 box
/// filter; for odd n each output texel spans n / floor(n / 2) source texels, so it reads three
/// with weights proportional to their overlap (for n = 5: 0.4, 0.4, 0.2). Area weights keep
/// every level's mean equal to the source's and every level covering the same uv square, which
/// repeating the last row or column would not. Sums are taken in double.
///
/// Level 0 is borrowed, not copied: the caller (Texture) keeps it alive for the pyramid's
/// lifetime, so the pyramid costs a third of the source, not four thirds.
///
/// Coordinates: (u, v) in [0, 1) span the image, u along a row, v down the rows from row 0, so
/// texel (x, y) of a level of w x h texels has its centre at ((x + 0.5) / w, (y + 0.5) / h).
/// A renderer whose v grows upwards (POV-Ray's image_map) passes 1 - v.
///
/// Immutable after construction, so any number of threads may sample it at once.
class MipPyramid {
  public:
    /// `level0` holds width * height * channels floats and must outlive the pyramid.
    /// Throws std::invalid_argument for a non-positive size or channel count or a null source.
    MipPyramid(const float* level0, int width, int height, int channels);

    int levels() const { return int(levels_.size()) + 1; }
    int channels() const { return channels_; }

    /// Level k, 0 <= k < levels().
    MipLevel level(int k) const;

    /// Bytes owned by the pyramid: levels 1 and up (level 0 belongs to the caller).
    std::size_t bytes() const;

    /// The level whose texels match a footprint `du_texels` x `dv_texels` wide in level-0
    /// texels: log2 of the longer axis (isotropic, as trilinear filtering is), clamped to
    /// [0, levels() - 1]. A zero footprint (magnification, or a point) gives 0; an infinite or
    /// NaN one (a derivative at a mapping's pole or seam) gives the last level, the average of
    /// the whole image, rather than propagating NaN into the lookup.
    double lod_for_footprint(double du_texels, double dv_texels) const;

    /// Bilinear lookup in level k (clamped to the pyramid): the four texels around (u, v),
    /// their centres at +0.5, folded by `wrap`. Writes channels() values to `out`.
    void sample_bilinear(int k, double u, double v, Wrap wrap, float* out) const;

    /// Trilinear lookup: bilinear in levels floor(lod) and floor(lod) + 1, blended linearly by
    /// the fraction of `lod` (clamped to [0, levels() - 1]; NaN reads the last level, as in
    /// lod_for_footprint). At an integer lod this is exactly sample_bilinear on that level.
    void sample_trilinear(double u, double v, double lod, Wrap wrap, float* out) const;

  private:
    const float* level0_;
    int width_, height_, channels_;
    // Levels 1 to levels() - 1; each one's size follows from the one before.
    struct Owned {
        std::vector<float> texels;
        int width, height;
    };
    std::vector<Owned> levels_;
};

}  // namespace specula
