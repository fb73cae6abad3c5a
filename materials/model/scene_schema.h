// SPDX-License-Identifier: Apache-2.0
// The scene's own keys (image, camera, trace settings, a material's colour and ior, a bump
// map's size and method, an environment's layout), declared with the typed schema plugins
// use: one validation path, one form of message ("scene.json: /camera/angle: expected a number
// in (0, 180) degrees, got 180") for JSON and the C++ builder alike, and generated docs.
// What relates keys to each other (look_at apart from location, the narrowest angle for the
// image's width) is check_scene's (materials/model/scene.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "materials/model/scene.h"
#include "materials/params/params.h"

namespace specula {

const ParamSchema& image_schema();     // "/image"
const ParamSchema& camera_schema();    // "/camera"
const ParamSchema& settings_schema();  // the top level's single values
/// A material's own keys: its colour (the first input of its record) and its solid's interior
/// (ior, fade).
const ParamSchema& material_schema();
const ParamSchema& bump_schema();         // a material's "normal", besides its pattern's keys
const ParamSchema& environment_schema();  // "/environment", besides its image's keys

/// One group of scene keys for the generated docs: where it sits, what it is, its schema.
struct SceneKeyGroup {
    const char* pointer;
    const char* doc;
    const ParamSchema* schema;
};
std::vector<SceneKeyGroup> scene_key_groups();

/// The values a description holds, as its schema names them, and back from a validated set.
std::map<std::string, ParamValue> values_of(const CameraDesc& c);
CameraDesc camera_of(const ParamSet& p);
std::map<std::string, ParamValue> image_values(const Scene& s);
std::map<std::string, ParamValue> settings_values(const Scene& s);
std::map<std::string, ParamValue> material_values(const MaterialDesc& m);
/// Sets m's colour and interior from a set validated against material_schema().
void set_material_values(MaterialDesc& m, const ParamSet& p);

}  // namespace specula
