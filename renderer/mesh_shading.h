// SPDX-License-Identifier: Apache-2.0
// The ray tracer's side of mesh shading, kept out of the tracer: the interpolated normal turned
// to the viewer (Phong), and the vertex intensities interpolated over a face (Gouraud). Both use
// the hit's barycentrics, which are the ray's own and so perspective-correct.
#pragma once

#include <memory>
#include <vector>

#include <glm/geometric.hpp>

#include "materials/meshes/mesh_shading.h"

namespace specula {

/// A Phong mesh's shading normal: si.Ns flipped when it faces away from the ray, as POV-Ray
/// flips a smooth triangle's interpolated normal by its own sign (trace.cpp), not by the face's.
inline void turn_shading_normal(SurfaceInteraction& si, const glm::vec3& d) {
    if (si.Ns == glm::vec3(0.0f)) return;
    si.N = glm::dot(si.Ns, d) > 0.0f ? -si.Ns : si.Ns;
}

/// Gouraud: the face's three vertex intensities blended with the barycentrics (u, v) of
/// P = (1 - u - v) P0 + u P1 + v P2.
inline glm::vec3 gouraud_at(const VertexColors& vc, unsigned prim, const glm::vec2& b) {
    const glm::uvec3 i = vc.index[prim];
    return (1.0f - b.x - b.y) * vc.color[i.x] + b.x * vc.color[i.y] + b.y * vc.color[i.z];
}

/// Per object, the vertex intensities of the Gouraud-shaded meshes (empty for every other
/// object); an empty vector when the scene has none, so that other scenes pay nothing.
std::vector<VertexColors> gouraud_tables(const Scene& scene,
                                         const std::vector<std::unique_ptr<Shape>>& shapes,
                                         const Registry& reg);

}  // namespace specula
