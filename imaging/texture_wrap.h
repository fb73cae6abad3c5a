// SPDX-License-Identifier: Apache-2.0
// Texture wrap modes shared by the texture filters (MipPyramid, SummedAreaTable): what a lookup
// sees outside [0, 1), decided in one place so that every filter agrees at the edges.
#pragma once

#include <cmath>

namespace specula {

/// How texture coordinates outside [0, 1) are read. `repeat` tiles the image (POV-Ray's
/// image_map default); `clamp` extends the edge texels outwards (POV-Ray's `once` without the
/// transparent border), so a footprint off the edge sees the nearest edge texel.
enum class Wrap { repeat, clamp };

/// Texel index `i` of an axis of `n` texels, folded into [0, n) by `wrap`.
inline int wrap_index(int i, int n, Wrap wrap) {
    if (wrap == Wrap::repeat) {
        const int r = i % n;
        return r < 0 ? r + n : r;
    }
    return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

/// A texture coordinate made safe to scale to texels: NaN and infinities become 0 (a lookup
/// must not turn a bad derivative into undefined behaviour), repeat keeps only the fraction
/// (so that u = 1e12 does not overflow an int), clamp keeps a margin of one image either side,
/// beyond which every value reads the same edge texel anyway.
inline double wrap_coordinate(double u, Wrap wrap) {
    if (!std::isfinite(u)) return 0.0;
    if (wrap == Wrap::repeat) return u - std::floor(u);
    return u < -1.0 ? -1.0 : (u > 2.0 ? 2.0 : u);
}

}  // namespace specula
