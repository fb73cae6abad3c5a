// SPDX-License-Identifier: Apache-2.0
#include "renderer/mesh_shading.h"

#include "materials/meshes/mesh.h"

namespace specula {

std::vector<VertexColors> gouraud_tables(const Scene& scene,
                                         const std::vector<std::unique_ptr<Shape>>& shapes,
                                         const Registry& reg) {
    std::vector<VertexColors> out;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        const MeshSurface* mesh = shapes[i]->as_mesh();
        if (!mesh || mesh->shading() != MeshShading::Gouraud) continue;
        out.resize(shapes.size());
        out[i] = gouraud_vertex_colors(scene, i, *shapes[i], reg);
    }
    return out;
}

}  // namespace specula
