// SPDX-License-Identifier: Apache-2.0
// Camera-relative rendering: the native renderer works in float, whose spacing at 1e4 is
// 1e-3, enough to ruin normals and shadows of a scene far from the origin. Moving the scene
// so that the camera sits at the origin keeps what is near the camera (what the picture is
// made of) precise, wherever the scene is.
#pragma once

#include <glm/vec3.hpp>

#include "materials/model/registry.h"
#include "materials/model/scene.h"

namespace specula {

/// `scene` translated by -offset: each object's placement (its shape's own parameters stay in
/// object space), the camera, and every light, effect or term parameter declared as a point
/// (ParamSpec::is_point). Directions and everything else stay as they are.
Scene translated(const Scene& scene, const glm::dvec3& offset, const Registry& reg);

}  // namespace specula
