// SPDX-License-Identifier: Apache-2.0
#include "materials/model/camera.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace specula {

CameraFrame camera_frame(const CameraDesc& cam, int width, int height) {
    // Right-handed: with the defaults the camera looks down -z with +x right and +y up, which
    // the translator's z flip maps onto POV-Ray's defaults (+z forward).
    const glm::dvec3 right0 = cam.right.value_or(glm::dvec3(double(width) / height, 0, 0));
    const glm::dvec3 up0 = cam.up.value_or(glm::dvec3(0, 1, 0));
    const glm::dvec3 dir0(0, 0, -1);

    const double rl = glm::length(right0), ul = glm::length(up0);
    const double pi = std::acos(-1.0);
    const double dl = rl / (2.0 * std::tan(cam.angle * pi / 360.0));
    // Handedness of the given right vector relative to (dir, up): POV-Ray keeps its sign.
    const double h = glm::dot(glm::cross(dir0, up0), right0);

    const glm::dvec3 D = glm::normalize(cam.look_at - cam.location);
    glm::dvec3 R = glm::cross(D, cam.sky);
    R = glm::length(R) > 1e-12 ? glm::normalize(R) : glm::normalize(right0);
    const glm::dvec3 U = glm::cross(R, D);

    CameraFrame f;
    f.origin = cam.location;
    f.direction = dl * D;
    f.right = (h < 0 ? -rl : rl) * R;
    f.up = ul * U;
    return f;
}

}  // namespace specula
