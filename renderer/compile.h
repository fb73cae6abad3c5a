// SPDX-License-Identifier: Apache-2.0
// The scene bound to native plugin instances, built once per render: its materials compiled
// (materials/model/compiled_material.h), its lights, media and shapes created, and what each hit
// looks up per object (its material, facets, Gouraud intensities).
#pragma once

#include <memory>
#include <vector>

#include <glm/mat3x3.hpp>

#include "materials/mapping/facets.h"
#include "materials/meshes/mesh_shading.h"
#include "materials/model/compiled_material.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/model/shape.h"
#include "renderer/environment.h"
#include "renderer/internal.h"

namespace specula {

struct CompiledScene {
    std::vector<CompiledMaterial> materials;
    std::vector<std::unique_ptr<Light>> lights;
    std::vector<std::unique_ptr<Atmosphere>> atmosphere;
    std::vector<std::unique_ptr<Shape>> shapes;
    std::vector<int> object_material;
    /// Per object: render-space directions into its own space (the inverse transformation's
    /// linear part), so that a footprint reaches solid patterns.
    std::vector<glm::dmat3> object_from_render;
    /// Per object, a Gouraud mesh's vertex intensities; empty when no object has them.
    std::vector<VertexColors> vertex_colors;
    /// Per object, its facets (materials/mapping/facets.h); empty when no object has any.
    std::vector<FacetLookup> facets;
    /// Per object, whether its shadow is black wherever a shadow ray crosses it: its material
    /// transmits nothing and no facet can change that (Geometry::blocked_from).
    std::vector<char> shadow_opaque;
    glm::vec3 ambient_light{1.0f}, background{0.0f};
    std::unique_ptr<EnvironmentLookup> environment;  // null: the scene has none
    int max_trace_level = 5;
    float adc_bailout = 1.0f / 255.0f;

    /// Whether object `object` is a mesh shaded by its vertex intensities (Gouraud).
    bool vertex_shaded(int object) const {
        return !vertex_colors.empty() && !vertex_colors[std::size_t(object)].empty();
    }
    /// Whether object `object` carries facets.
    bool faceted(int object) const {
        return !facets.empty() && !facets[std::size_t(object)].empty();
    }
};

/// Compiles `scene` (already in render space, `frame` says where that sits in the world);
/// image files come through `textures`, POV-Ray's noise through `pov_noise`. Throws InputError naming the scene for what cannot
/// be bound (an unknown plugin, facets on a shape that has none).
SPECULA_RENDERER_INTERNAL CompiledScene compile_scene(const Scene& scene, const Registry& reg,
                                                      const RenderFrame& frame,
                                                      TextureSource* textures,
                                                      PovNoiseSource* pov_noise);

}  // namespace specula
