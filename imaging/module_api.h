// SPDX-License-Identifier: Apache-2.0
// The imaging module: what specula_imaging asks of OpenImageIO and OpenColorIO, behind an
// interface that a separately loaded shared object implements (imaging/module/). Debian's
// OpenImageIO maps some 260 shared objects and costs half a second of dynamic linking at
// start; behind dlopen, only a process that reads an image, writes a non-EXR one or converts a
// colour pays it, and every other command starts in milliseconds (README, Performance).
//
// Not a public API: specula_imaging and the module are built from the same tree by the same
// compiler, so C++ types cross the boundary; the entry point's name carries a version that
// changes with this interface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "imaging/image.h"
#include "imaging/texture.h"

namespace specula {

struct TextureLimits;

namespace detail {

/// One loaded OpenColorIO config with its processor cache. Const methods are thread-safe.
class ColorConfig {
  public:
    virtual ~ColorConfig() = default;
    virtual bool has_space(const std::string& name) const = 0;
    /// The name a colour space, alias or role resolves to; "" when unknown.
    virtual std::string canonical_space(const std::string& name) const = 0;
    virtual std::vector<std::string> space_names() const = 0;
    /// Converts interleaved RGB or RGBA (alpha untouched) pixels in place; InputError naming an
    /// unknown space.
    virtual void convert(float* pixels, int width, int height, int channels,
                         const std::string& from, const std::string& to) const = 0;
    /// Scene-linear RGB to display "sRGB", view "Standard", in place.
    virtual void to_display(float* rgb, int width, int height) const = 0;
};

/// What the module does; every error that names a file is an InputError, as before.
class ImagingModule {
  public:
    virtual ~ImagingModule() = default;
    /// Loads and validates an OCIO config: InputError("<path>: cannot load OCIO config: ...").
    virtual std::shared_ptr<const ColorConfig> load_config(const std::string& path) const = 0;
    /// read_image of image_io.h for an existing `path`.
    virtual Image read_image(const std::string& path) const = 0;
    /// Writes 8-bit RGB bytes as an sRGB-tagged PNG to `file`; "" on success, else why not.
    virtual std::string write_png8(const std::string& file, const std::uint8_t* rgb, int width,
                                   int height) const = 0;
    /// Fills `out`'s size, channels and texels (straight alpha, colour as stored) from the
    /// existing image file `file`; `path` is the caller's spelling for messages. The header
    /// checks, channel rules and errors of TextureCache::get.
    virtual void read_texture(const std::string& path, const std::string& file,
                              const TextureLimits& limits, Texture& out) const = 0;
    /// The format of the existing image file `file` as its content says, OpenImageIO's name
    /// for it ("png", "jpeg", "openexr", "tiff", "hdr", ...), and whether its pixels are
    /// stored as floating point; InputError("<file>: cannot read image: <why>") when no
    /// reader takes it.
    virtual std::pair<std::string, bool> image_format(const std::string& file) const = 0;
};

/// The module's one exported symbol: a function returning its ImagingModule.
inline constexpr const char* kImagingModuleEntry = "specula_imaging_module_v2";
using ImagingModuleEntry = const ImagingModule* (*)();

/// The module, loaded on the first call (thread-safe): the file named by
/// $SPECULA_IMAGING_MODULE if set, else SPECULA_IMAGING_MODULE_FILE in the specula/ folder
/// beside libspecula_imaging.so (so in the build tree and in an installed prefix alike). A
/// module that cannot be loaded throws ToolError naming the file, the loader's reason and
/// where the module was looked for; the next call tries again.
const ImagingModule& imaging_module();

/// Where imaging_module() looks for the module (the same rule, nothing loaded).
std::string imaging_module_path();

/// True once the module has been loaded by this process (for tests of the laziness).
bool imaging_module_loaded();

}  // namespace detail
}  // namespace specula
