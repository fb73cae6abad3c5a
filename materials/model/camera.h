// SPDX-License-Identifier: Apache-2.0
// Camera frame and primary rays with POV-Ray 3.7's perspective semantics (docs/povray-semantics.md 1.1-1.2).
#pragma once

#include <glm/vec3.hpp>

#include "materials/model/scene.h"

namespace specula {

/// The scaled vectors of a perspective camera: ray(x0, y0) = direction + x0 right + y0 up.
struct CameraFrame {
    glm::dvec3 origin, direction, right, up;
};

/// Builds the frame like POV-Ray: direction length |right| / (2 tan(angle/2)), then look_at
/// re-orients direction, right and up, keeping their lengths and the handedness of right.
CameraFrame camera_frame(const CameraDesc& cam, int width, int height);

/// Unnormalised direction through image position (px, py) in pixel units, where (i + 0.5,
/// j + 0.5) is the centre of pixel column i, row j (row 0 at the top).
inline glm::dvec3 camera_ray(const CameraFrame& f, double px, double py, int width, int height) {
    const double x0 = px / width - 0.5;
    const double y0 = 0.5 - py / height;
    return f.direction + x0 * f.right + y0 * f.up;
}

}  // namespace specula
