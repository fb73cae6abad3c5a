// SPDX-License-Identifier: Apache-2.0
// Colour management: one OpenColorIO config, cached CPU processors, and the sRGB display
// transform used for previews and the 8-bit comparison metric. Textures (texture_cache.h) and
// validation images go through the same config, so both sides of a comparison agree.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "imaging/image.h"

namespace specula {

/// Wraps one OCIO config. Copies share the config and the processor cache; all const methods
/// are safe to call from several threads at once.
class ColorManager {
  public:
    /// Loads and validates the config at `path`;
    /// throws InputError("<path>: cannot load OCIO config: <why>").
    explicit ColorManager(const std::string& path);

    /// The config named by $OCIO if set and non-empty (as every OCIO tool does), else
    /// `default_path` (normally the shipped imaging/config.ocio, SPECULA_DEFAULT_OCIO_CONFIG).
    static ColorManager from_environment(const std::string& default_path);

    /// The path the config was loaded from.
    const std::string& config_path() const;

    /// True for colour space names, aliases and roles of the config.
    bool has_space(const std::string& name) const;

    /// The colour space that a name, alias or role resolves to ("sRGB" -> "srgb_tx" in the
    /// shipped config); "" when the config does not know it. Lets callers key caches by space.
    std::string canonical_space(const std::string& name) const;

    /// The names of the config's colour spaces (no aliases or roles), in config order.
    std::vector<std::string> space_names() const;

    /// Converts `img` in place from colour space `from` to `to` (names, aliases or roles).
    /// Uses lossless optimisation. An unknown space throws InputError naming it and listing
    /// the known ones.
    void convert(Image& img, const std::string& from, const std::string& to) const;

    /// The same conversion on interleaved float pixels with 3 (RGB) or 4 (RGBA) channels,
    /// row-major; a fourth channel is alpha and is left untouched. For buffers that are not an
    /// Image (textures with alpha), so they need no copy.
    void convert(float* pixels, int width, int height, int channels, const std::string& from,
                 const std::string& to) const;

    /// convert(img, from, role scene_linear).
    void to_scene_linear(Image& img, const std::string& from) const;

    /// convert(img, role scene_linear, to).
    void from_scene_linear(Image& img, const std::string& to) const;

    /// Scene-linear -> display-encoded values through display "sRGB", view "Standard".
    /// Values are not clamped: out-of-range input stays out of range.
    Image to_display(const Image& linear) const;

  private:
    struct Impl;
    std::shared_ptr<Impl> impl_;
};

}  // namespace specula
