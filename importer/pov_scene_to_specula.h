// SPDX-License-Identifier: Apache-2.0
// A POV-Ray scene as read (importer/pov_value.h: SceneItems) in Specula's scene format: the
// camera, the lights, the objects with one material each (importer/pov_to_specula.h), the
// global settings, background and fogs. Unions are flattened into their objects, each object
// keeping the union's placement after its own. POV-Ray's left-handed placements go through the
// export's convention functions backwards (translator/conventions.h), and a texture keeps
// POV-Ray's rule that an object's steps written before it do not move it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "importer/pov_to_specula.h"
#include "importer/pov_value.h"

namespace specula::pov {

struct SceneImport {
    int width = 320, height = 240;  // POV-Ray's +W and +H
    /// Where each mesh2 goes as an OBJ: "<mesh_base>-mesh<k>.obj", which the scene names by its
    /// file name alone (the scene file is written beside it). The OBJ texts are appended to
    /// `files` as (path, text) for the caller to write; without `files` a mesh2 is refused.
    std::string mesh_base = "scene";
    std::vector<std::pair<std::string, std::string>>* files = nullptr;
    const Registry* registry = &Registry::global();
    DefaultMaps default_maps;
};

/// The Specula scene of `items`. Throws SyntaxError at what Specula cannot express.
nlohmann::json scene_to_specula(const SceneItems& items, const SceneImport& opts);

}  // namespace specula::pov
