// SPDX-License-Identifier: Apache-2.0
// TextureCache: every image texture of one render, read once through OIIO and converted once
// through OCIO to the working space, shared by all materials and threads, its memory reported.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "imaging/color.h"
#include "imaging/texture.h"
#include "imaging/texture_sample.h"

namespace specula {

/// The largest image the cache accepts, checked on the file header before any pixel is read,
/// so that a corrupt or hostile header (100000 x 100000 asks for 160 GB as RGBA float) fails
/// with a message instead of an allocation failure or an exhausted machine.
struct TextureLimits {
    int max_side = 65536;  // texels per side
    // width * height: 16384^2, 4 GiB as RGBA float; room for any texture a scene needs.
    std::uint64_t max_texels = std::uint64_t{1} << 28;
    // Set by the cache for each read: the filter whose data the texture is read for and the
    // bytes the process may still allocate. The texels, the buffer they are decoded into and
    // that data must fit together (texture_memory.h), checked on the header too.
    // A test lowers `allocatable` to check the refusal; the cache takes the smaller of it and
    // allocatable_bytes() (memory_budget.h).
    TextureFilter filter = TextureFilter::nearest;
    std::uint64_t allocatable = UINT64_MAX;
};

/// Thread-safe: every method may be called from several threads at once. One cache serves one
/// render, so each (file, colour space) is read and converted once however many materials and
/// tiles use it; concurrent first requests for the same key wait for a single read.
class TextureCache final : public TextureSource {
  public:
    /// A cached texture, for reports ("what did this render load, and what did it cost").
    struct Entry {
        std::string path;
        std::string colorspace;
        int width = 0;
        int height = 0;
        std::size_t bytes = 0;
    };

    /// `colors` converts every texture to its role scene_linear (the working space).
    explicit TextureCache(ColorManager colors, TextureLimits limits = {});

    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    /// The texture of the file at `path` whose colour is encoded in `colorspace` (an OCIO
    /// space, alias or role of the config), converted to scene_linear. "raw" or "data" means
    /// the values are data (bump heights, masks) and are never converted. The key is the
    /// canonical absolute path and the canonical colour space, so "sRGB" and "srgb_tx" share one
    /// texture. Every call with the same key returns the same pointer; the file is read on the
    /// first call only. Bad input throws InputError("<path>: ... expected ..."): a missing or
    /// unreadable file, an unknown colour space, a zero-size image, a header over the limits
    /// or whose texels would not fit in what the process can allocate (TextureLimits),
    /// NaN or infinite texels. A failed read is not cached: the next call tries again.
    std::shared_ptr<const Texture> get(const std::string& path,
                                       const std::string& colorspace) override;

    /// As get(), with `filter`'s data built (texture_memory.h: build_filter);
    /// a file not yet read is refused on its header when its texels and that data would not
    /// fit in what the process can allocate.
    std::shared_ptr<const Texture> get_filtered(const std::string& path,
                                                const std::string& colorspace,
                                                TextureFilter filter) override;

    /// Bytes of texel storage held by all cached textures.
    std::size_t memory_bytes() const override;
    /// Textures cached.
    std::size_t count() const override;

    /// Every cached texture, ordered by path then colour space.
    std::vector<Entry> entries() const;

    const TextureLimits& limits() const { return limits_; }

  private:
    using Key = std::pair<std::string, std::string>;  // (canonical path, canonical space)
    using Ptr = std::shared_ptr<const Texture>;

    // get(), with the header checked for `filter`'s data beside the texels.
    Ptr read(const std::string& path, const std::string& colorspace, TextureFilter filter);
    // The limit's allocatable, or what the process can allocate now when that is less.
    std::uint64_t allocatable() const;

    ColorManager colors_;
    TextureLimits limits_;
    mutable std::mutex mutex_;
    std::map<Key, Ptr> loaded_;
    // Reads in progress, so that a second thread waits for the first instead of reading too;
    // the lock is not held while reading, so different files load in parallel.
    std::map<Key, std::shared_future<Ptr>> loading_;
};

/// A TextureCache made on the first request for a texture or for its colours, so that a render
/// whose scene has no image texture and whose output needs no colour transform never loads the
/// colour config, nor the imaging module behind it (module_api.h). Thread-safe, as
/// TextureCache; a failed `make_colors` (a bad config) is reported by that request and tried
/// again by the next.
class LazyTextureCache final : public TextureSource {
  public:
    explicit LazyTextureCache(std::function<ColorManager()> make_colors, TextureLimits limits = {});

    std::shared_ptr<const Texture> get(const std::string& path,
                                       const std::string& colorspace) override;
    std::shared_ptr<const Texture> get_filtered(const std::string& path,
                                                const std::string& colorspace,
                                                TextureFilter filter) override;
    std::size_t memory_bytes() const override;
    std::size_t count() const override;

    /// The cache, made now if it was not yet.
    TextureCache& cache();
    /// The cache's colours (loading the config now if it was not yet).
    const ColorManager& colors();
    /// True once the cache exists.
    bool made() const;

  private:
    std::function<ColorManager()> make_colors_;
    TextureLimits limits_;
    mutable std::mutex mutex_;
    std::unique_ptr<ColorManager> colors_;
    std::unique_ptr<TextureCache> cache_;
};

/// Writes the texture of (`path`, `colorspace`) as `cache` holds it (converted to the working
/// space) to `target`, a linear float OpenEXR: the copy an exported POV-Ray scene reads where
/// POV-Ray cannot decode the original (translator: PovTextureBake). Atomic, as write_exr; the
/// cache's errors for bad input. RGBA textures keep RGB only (the image pattern refuses alpha).
void write_working_copy(TextureCache& cache, const std::string& path, const std::string& colorspace,
                        const std::string& target);

}  // namespace specula
