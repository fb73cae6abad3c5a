// SPDX-License-Identifier: Apache-2.0
// The local illumination model of one object's material at any point and normal, evaluated
// apart from the ray tracer: Gouraud shading's vertex intensities (the native renderer
// interpolates them over each triangle, the POV-Ray export writes them as per-vertex textures
// that add no light of their own) and the scanline rasterizer's shading (renderer/scanline.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "materials/model/compiled_material.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/model/shape.h"

namespace specula {

/// The material's ambient and direct terms with every light of the scene and its attenuation,
/// no shadows, the viewer at the camera. Evaluated camera-relative in float, as the renderer
/// shades: the lights and points move by the camera's position in double first, so a scene
/// given in world space (the export) and the same scene already camera-relative (the
/// renderer) give the same intensities wherever they are.
class LocalModel {
  public:
    /// Throws InputError "<scene>: /objects/<i>/<param>: <method> ... material '<m>' ..." for
    /// what a model without rays cannot express: inputs that follow patterns, bump maps,
    /// mirror or transparent terms. `method` names the user ("gouraud shading").
    LocalModel(const Scene& scene, std::size_t object, const Registry& reg,
               const std::string& param, const std::string& method);
    ~LocalModel();
    LocalModel(LocalModel&&) noexcept;

    /// The intensity at world-frame point P (the frame of the scene given) with outward unit
    /// normal N, turned towards the viewer first, as every surface normal is.
    glm::vec3 at(const glm::dvec3& P, const glm::vec3& N) const;

  private:
    CompiledMaterial m_material;
    std::vector<std::unique_ptr<Light>> m_lights;
    glm::dvec3 m_shift{0.0};
    glm::vec3 m_ambient_light{1.0f};
    int m_object = -1;
};

/// One intensity per distinct (vertex, vertex normal) pair of a mesh, and per face the three
/// indices into them, in the face's corner order.
struct VertexColors {
    std::vector<glm::vec3> color;
    std::vector<glm::uvec3> index;
    bool empty() const { return index.empty(); }
};

/// The LocalModel of object `object` at each vertex of its mesh `shape` (placed in the frame
/// of `scene`), with the vertex normal carried by the placement.
VertexColors gouraud_vertex_colors(const Scene& scene, std::size_t object, const Shape& shape,
                                   const Registry& reg);

}  // namespace specula
