// SPDX-License-Identifier: Apache-2.0
// Writing the linear texture copies an exported POV-Ray scene reads (translator: PovTextureBake),
// shared by `specula export` and the validation suite so both name failures the same way.
#pragma once

#include <vector>

#include "imaging/texture_cache.h"
#include "translator/pov_impl.h"

namespace specula {

/// Writes every bake's copy through `cache` (imaging: write_working_copy). A bad texture
/// throws InputError "<scene>: <JSON path>/file: <image>: <why>": the cache names the image,
/// the bake the scene and the binding.
void write_pov_bakes(TextureCache& cache, const std::vector<PovTextureBake>& bakes);

/// Opens every image the exported SDL names as it is, before anything is written: each is read
/// through `cache` as the render reads it (a missing, empty, corrupt or oversized file, or a
/// folder, is refused as there), and its content must be the format the SDL's keyword reads
/// (a JPEG named .png is refused: POV-Ray goes by the keyword) in a form POV-Ray 3.7 decodes
/// (not a floating-point TIFF, which aborts it). InputError "<scene>: <JSON path>/file: ...".
/// Also refused: a bake whose copy would replace one of the scene's own images.
void check_pov_images(TextureCache& cache, const std::vector<PovImageFile>& images,
                      const std::vector<PovTextureBake>& bakes);

}  // namespace specula
