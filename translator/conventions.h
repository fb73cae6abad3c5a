// SPDX-License-Identifier: Apache-2.0
// Every convention conversion between Specula and POV-Ray 3.7, one named function each.
#pragma once

#include <glm/vec3.hpp>

#include "materials/scene.h"

namespace specula {

/// Specula is right-handed (y up, camera along -z); POV-Ray is left-handed (y up, +z into the
/// screen). Mirroring z maps one onto the other for points and directions alike, and keeps
/// the picture unmirrored because the camera's right vector mirrors with the scene
/// (POVRAY.md 1.1; proved by the asymmetric-scene test).
glm::dvec3 to_pov(const glm::dvec3& v);

/// Phong exponent -> `phong_size`: the same number. POV-Ray evaluates (R_view . L)^phong_size,
/// which equals (V . R_light)^ns (POVRAY.md 2.2).
double phong_size_from_ns(double ns);

/// Blinn exponent -> `roughness`: POV-Ray stores 1/roughness as the exponent of N.H
/// (POVRAY.md 2.2), so roughness = 1/ns.
double roughness_from_blinn_ns(double ns);

/// A sphere that holds every finite object and the camera (planes are infinite and left out).
struct Bounds {
    glm::dvec3 center{0, 0, 0};
    double radius = 0;
};
Bounds finite_bounds(const Scene& scene);

/// Where a POV-Ray `parallel` light must sit: POV-Ray only looks for shadow blockers between
/// the lit point and the plane through `center` perpendicular to the light (POVRAY.md 3), so
/// `center` goes upstream of every finite object, by the bounds' diameter plus a margin.
/// Returned in Specula coordinates; `direction` is the direction the light travels.
glm::dvec3 parallel_light_center(const Bounds& b, const glm::dvec3& direction);

/// Margin added beyond the scene bounds for parallel_light_center, in scene units.
inline constexpr double kParallelLightMargin = 1000.0;

}  // namespace specula
