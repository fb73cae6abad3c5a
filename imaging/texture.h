// SPDX-License-Identifier: Apache-2.0
// Texture: one image as the renderer samples it (float texels and their lazily built filters),
// and TextureSource, what hands textures out. This half of the imaging layer has no image
// library in it, so the materials library can sample textures without linking OIIO or OCIO;
// the cache that reads files (texture_cache.h) implements TextureSource.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "imaging/lazy_filter.h"
#include "imaging/mip_pyramid.h"
#include "imaging/summed_area.h"

namespace specula {

enum class TextureFilter;  // texture_sample.h

/// One image file as the renderer samples it: the first subimage's data window as float
/// texels, row-major, row 0 at the top (as in the file and in Image), channels interleaved.
///
/// The texels are level 0. The mip pyramid and the summed-area table are built from them on
/// first use only (building them unasked would cost a third more, or twice, the memory of every
/// point-sampled texture; the image pattern asks for its filter's data while it is prepared,
/// after checking that it fits, texture_memory.h), once per texture however many threads ask,
/// and live beside the texels so that the cache's read-and-convert-once rule covers them too and memory_bytes()
/// counts everything a texture holds.
struct Texture {
    std::string path;        // canonical absolute path of the file read
    std::string colorspace;  // the colour space converted from; "raw" = not converted
    int width = 0;
    int height = 0;
    int channels = 0;           // 3 (RGB) or 4 (RGBA); grey files are expanded to RGB
    std::vector<float> texels;  // width * height * channels values

    /// Alpha, when present, is straight (unassociated): RGB is the colour of the opaque
    /// surface, as POV-Ray's image_map reads PNG alpha, and the colour conversion is applied
    /// to it before any later filter premultiplies.
    bool has_alpha() const { return channels == 4; }

    /// The first value of texel (x, y); the next channels - 1 values follow it.
    const float* texel(int x, int y) const {
        return texels.data() + (std::size_t(y) * width + x) * channels;
    }

    /// The mip pyramid of the texels, built on the first call (the texels must not change
    /// after it; in the cache they are const). Thread-safe.
    const MipPyramid& mips() const {
        return mips_.get([this] { return MipPyramid(texels.data(), width, height, channels); });
    }

    /// The summed-area table of the texels, built on the first call. Thread-safe.
    const SummedAreaTable& summed_area() const {
        return summed_area_.get(
            [this] { return SummedAreaTable(texels.data(), width, height, channels); });
    }

    bool mips_built() const { return mips_.built(); }
    bool summed_area_built() const { return summed_area_.built(); }

    /// Bytes of texel storage and of the filters built so far (what memory_bytes() sums;
    /// bookkeeping strings are not counted).
    std::size_t bytes() const {
        return texels.size() * sizeof(float) + mips_.bytes() + summed_area_.bytes();
    }

  private:
    LazyFilter<MipPyramid> mips_;
    LazyFilter<SummedAreaTable> summed_area_;
};

/// Where patterns get their textures: the render's TextureCache, or a test's own images.
class TextureSource {
  public:
    virtual ~TextureSource() = default;
    /// The texture of the file at `path` (absolute, or relative to the working directory)
    /// whose colour is encoded in `colorspace`, converted to the working space ("raw" or
    /// "data": not converted). Throws InputError("<path>: ... expected ...") for bad input.
    virtual std::shared_ptr<const Texture> get(const std::string& path,
                                               const std::string& colorspace) = 0;
    /// The same texture with `filter`'s data built, refused (InputError naming `path`, the
    /// cost and the limit) when it would not fit in what the process can allocate. The
    /// default gets the texture, then checks and builds (texture_memory.h: build_filter).
    virtual std::shared_ptr<const Texture> get_filtered(const std::string& path,
                                                        const std::string& colorspace,
                                                        TextureFilter filter);
    /// For reports: how many textures the source holds and their bytes (texels and filters).
    virtual std::size_t count() const { return 0; }
    virtual std::size_t memory_bytes() const { return 0; }
};

}  // namespace specula
