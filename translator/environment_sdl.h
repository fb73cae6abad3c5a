// SPDX-License-Identifier: Apache-2.0
// The environment map in POV-Ray SDL: a sky_sphere whose pigment reads the map by direction
// (docs/povray-semantics.md 8), with the same conventions as materials/mapping/environment_mapping.h.
#pragma once

#include <string>

#include "translator/pov_impl.h"

namespace specula {

/// The scene's sky_sphere, and, when the map is not the camera's background, the sphere that
/// shows the background colour to unreflected rays; "" for a scene without a map.
std::string environment_sdl(const Registry& reg, const PovContext& ctx);

/// What every object carries for the map's mode: " no_reflection" in classic mode (mirror
/// rays see no object, only the sky_sphere), else "".
std::string environment_object_modifiers(const Scene& scene);

}  // namespace specula
