// SPDX-License-Identifier: Apache-2.0
// Scene overrides, "POINTER=VALUE": one value of a scene file replaced before it is loaded
// (`specula render --set`, `specula bench`'s knobs). The scene is then loaded as its own file,
// so relative texture paths and messages stay the file's.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace specula {

/// One override: `pointer` (a JSON pointer, "/lights/0/samples1") set to `value`.
struct SceneOverride {
    std::string pointer;
    nlohmann::json value;
};

/// Parses "POINTER=VALUE". VALUE is read as JSON when it parses ("8", "[1, 0, 0]", "true",
/// "\"phong\""), else taken as a string ("phong"). InputError naming `what` (e.g. "--set")
/// when there is no '=' or the pointer is malformed.
SceneOverride parse_override(const std::string& text, const std::string& what);

/// "POINTER=VALUE", VALUE as compact JSON: what parse_override reads back.
std::string override_text(const SceneOverride& o);

/// Sets each override in `scene` (the parsed file `file`). The parent of each pointer must
/// exist (a new key may be added to an object, an existing element replaced); else InputError
/// "<file>: <pointer>: ...".
void apply_overrides(nlohmann::json& scene, const std::vector<SceneOverride>& overrides,
                     const std::string& file);

/// Reads `file`, applies the overrides and returns the text to load as `file`.
std::string scene_text_with(const std::string& file, const std::vector<SceneOverride>& overrides);

}  // namespace specula
