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

}  // namespace specula
