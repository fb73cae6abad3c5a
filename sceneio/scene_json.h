// SPDX-License-Identifier: Apache-2.0
// JSON scene files (docs/scene-format.md). Every error names the file, the JSON pointer of the
// offending value and what was expected; unknown keys are errors.
#pragma once

#include <string>

#include "materials/model/registry.h"
#include "materials/model/scene.h"

namespace specula {

/// Reads and validates a scene file. InputError on any problem, e.g.
/// "scene.json: /materials/red/phong/ns: expected a number >= 0, got -3".
Scene load_scene_file(const std::string& path, const Registry& reg = Registry::global());

/// Same, from text; `source` names it in messages.
Scene load_scene_text(const std::string& text, const std::string& source,
                      const Registry& reg = Registry::global());

}  // namespace specula
