// SPDX-License-Identifier: Apache-2.0
// Gouraud shading's first half: the illumination model evaluated at a mesh's vertices. The
// native renderer interpolates these intensities over each triangle and the POV-Ray export
// writes them as per-vertex textures that add no light of their own, so both read the same
// function (in their own frames: render space natively, world space for the export).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "materials/registry.h"
#include "materials/scene.h"
#include "materials/shape.h"

namespace specula {

/// One intensity per distinct (vertex, vertex normal) pair of a mesh, and per face the three
/// indices into them, in the face's corner order.
struct VertexColors {
    std::vector<glm::vec3> color;
    std::vector<glm::uvec3> index;
    bool empty() const { return index.empty(); }
};

/// The local model of object `object`'s material (its ambient and direct terms, every light
/// of the scene with its attenuation, no shadows) at each vertex of its mesh `shape` (placed in
/// the frame of `scene`, world or camera-relative: the result is the same, evaluated relative
/// to the camera); the viewer is the camera. The vertex normal is turned
/// towards the viewer, as every surface normal is. Throws InputError (naming the object's JSON
/// location) for what the method cannot express: inputs that follow patterns, bump maps,
/// mirror or transparent terms.
VertexColors gouraud_vertex_colors(const Scene& scene, std::size_t object, const Shape& shape,
                                   const Registry& reg);

}  // namespace specula
