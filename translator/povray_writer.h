// SPDX-License-Identifier: Apache-2.0
// Scene -> a self-contained, human-readable POV-Ray 3.7 scene.
#pragma once

#include <string>
#include <vector>

#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "translator/pov_impl.h"

namespace specula {

/// The whole .pov text. Throws InputError when the scene uses something POV-Ray cannot
/// express (a plugin without a POV-Ray implementation, two terms that map to one finish
/// keyword), naming the material or light; nothing is ever silently dropped.
std::string export_povray(const Scene& scene, const Registry& reg = Registry::global());

/// The .pov text for a file written into `dir`, and the textures to bake there first (see
/// PovTextureBake); export_povray refuses scenes that need any.
struct PovExport {
    std::string text;
    std::vector<PovTextureBake> bakes;
    std::vector<PovImageFile> images;  // the images it names as they are, to check first
};
PovExport export_povray_to(const Scene& scene, const std::string& dir,
                           const Registry& reg = Registry::global());

/// The POV-Ray command that renders the exported `pov_file` as the export means it: its
/// resolution, a float EXR named `pov_file`.exr (never the native render's name), no
/// antialiasing, no display. `pov_file` is used as given (quote it for a shell first).
std::string povray_command(const std::string& pov_file, const Scene& scene);

}  // namespace specula
