// SPDX-License-Identifier: Apache-2.0
// Texture lookups by filter: POV-Ray's own three (nearest, bilinear, bicubic, matched exactly,
// docs/povray-semantics.md 9.2) and the anti-aliasing filters of the model (trilinear mip-mapping,
// its anisotropic variant, the summed-area table), all over one footprint description.
#pragma once

#include <string>

#include "imaging/texture.h"
#include "imaging/texture_wrap.h"

namespace specula {

enum class TextureFilter {
    nearest,      // the texel containing the point (POV-Ray's default)
    bilinear,     // the four nearest texel centres (POV-Ray `interpolate 2`)
    bicubic,      // Catmull-Rom over 4x4 texels (POV-Ray `interpolate 3`)
    mipmap,       // trilinear in the mip pyramid, level from the footprint's longer axis
    anisotropic,  // several trilinear probes along the longer axis, level from the shorter
    sat,          // the footprint's bounding box averaged exactly by the summed-area table
};

/// The filters' names, in the enumeration's order: what scene files and the POV-Ray export
/// spell them as.
inline constexpr const char* kTextureFilterNames[] = {"nearest", "bilinear",    "bicubic",
                                                      "mipmap",  "anisotropic", "sat"};

/// The filter named `name` (one of kTextureFilterNames), nearest for any other.
TextureFilter texture_filter(const std::string& name);
inline const char* to_string(TextureFilter f) {
    return kTextureFilterNames[int(f)];
}

/// Whether the filter integrates over the pixel's footprint (and so needs ray differentials).
inline bool integrates_footprint(TextureFilter f) {
    return f == TextureFilter::mipmap || f == TextureFilter::anisotropic || f == TextureFilter::sat;
}

/// Where on the image a lookup falls and how far the pixel's footprint reaches: (x, y) in
/// level-0 texel units, x along a row, y down the rows from row 0 (POV-Ray's image
/// coordinates after its row flip, docs/povray-semantics.md 9.1), a texel's centre at +0.5; and the
/// texel offsets of one pixel step in the image's x and y (zero when nothing is known: a point).
struct TexelFootprint {
    double x = 0, y = 0;
    double dxdx = 0, dydx = 0;  // one pixel to the right
    double dxdy = 0, dydy = 0;  // one pixel down
};

/// The filtered colour at `at`: the first three channels into `rgb`. `wrap` folds texels beyond
/// the image: repeat tiles it; clamp repeats the edge texels (POV-Ray's `once` inside the
/// image). The point filters (nearest, bilinear, bicubic) ignore the footprint and follow
/// POV-Ray's arithmetic, in double, to the last bit that matters.
void sample_texture(const Texture& tex, TextureFilter filter, const TexelFootprint& at, Wrap wrap,
                    double rgb[3]);

/// The anisotropic filter's probe count limit (as GPUs' 16x).
constexpr int kMaxAnisotropy = 16;

/// POV-Ray's cubic weights for the four texels ix - 2 ... ix + 1 around a point whose shifted
/// coordinate has fraction p (Catmull-Rom, docs/povray-semantics.md 9.2). Exposed for the
/// unit tests.
void cubic_weights(double p, double w[4]);

}  // namespace specula
