// SPDX-License-Identifier: Apache-2.0
// The memory a texture costs with its filter's data (the mip pyramid, the summed-area table),
// estimated from its size alone, so that a header asking for more than the process can
// allocate is refused before the texels are decoded, and a filter before its table is built.
#pragma once

#include <cstdint>
#include <string>

#include "imaging/texture.h"
#include "imaging/texture_sample.h"

namespace specula {

/// Bytes `filter`'s data takes while it is built from a width x height x channels texture:
/// what it keeps (MipPyramid::bytes(), SummedAreaTable::bytes()) and, for the pyramid, the
/// double-precision rows of its first halving, alive at once with it. 0 for the point
/// filters, which need no data.
std::uint64_t filter_build_bytes(TextureFilter filter, int width, int height, int channels);

/// InputError "PATH: a WxH texture with filter 'F' needs N (texels T, summed-area table S);
/// only A can be allocated (...)" when `texel_bytes` (what reading the texels takes) and
/// filter_build_bytes() together exceed `allocatable`.
void check_texture_fits(const std::string& path, int width, int height, int channels,
                        std::uint64_t texel_bytes, TextureFilter filter, std::uint64_t allocatable);

/// Builds `filter`'s data of `tex` now (mips() or summed_area()), after checking that it fits
/// in `allocatable` beside what is already allocated; nothing for the point filters or data
/// already built. `path` is the caller's spelling of the file, for the message. Building here
/// rather than on first lookup makes each texture's check see the memory the previous ones
/// took, and refuses before the render starts.
void build_filter(const Texture& tex, TextureFilter filter, const std::string& path,
                  std::uint64_t allocatable);

}  // namespace specula
