// SPDX-License-Identifier: Apache-2.0
// Material libraries a scene names by file (`"libraries": ["metals.json"]`, what `specula
// import` writes for POV-Ray's include files): the materials the scene's objects, facets and
// layered materials use and do not define themselves, found by name in those files. Only
// those are read, each from its own file, so that a scene naming one item of a hundred-item
// library loads one material (docs/scene-format.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace specula {

/// A JSON scene or library file's text, read as the scene loader reads it: a regular file
/// (no device, FIFO or folder), at most kMaxSceneFileBytes, with the reason it cannot be.
std::string read_scene_json_text(const std::string& path, const std::string& what);

/// The largest scene or library file, in bytes. Scene files hold a description of the scene,
/// not its data (meshes come from OBJ files, textures from images): the largest suite scene is
/// 6 KB. 64 MiB leaves four orders of magnitude and bounds what a file can make the loader
/// hold (its DOM takes about 10x the text).
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(64) << 20;

/// The message for a scene file of `size` bytes (0: unknown) over that limit.
std::string scene_too_large(const std::string& source, std::uintmax_t size);

/// One material taken from a library: its name, its JSON and the file it came from.
struct LibraryMaterial {
    std::string name;
    nlohmann::ordered_json body;
    std::string file;
};

/// The materials `root` (the scene read from `source`) uses from its "libraries", in a
/// stable order: every name an object, a facet set or a layered material refers to that the
/// scene's own "materials" lack, looked up in the libraries (paths relative to the scene's
/// folder), and the layers of those in turn. A name no library holds is left for the scene's
/// own "unknown material" message. Throws InputError naming the scene and JSON pointer for a
/// bad "libraries" value, naming the library file for a file that is not a library, and both
/// files when two libraries hold a material the scene uses.
std::vector<LibraryMaterial> library_materials(const nlohmann::ordered_json& root,
                                               const std::string& source);

}  // namespace specula
