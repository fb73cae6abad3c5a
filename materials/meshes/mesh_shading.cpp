// SPDX-License-Identifier: Apache-2.0
#include "materials/meshes/mesh_shading.h"

#include <cstdint>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/meshes/mesh.h"
#include "materials/model/local_model.h"
#include "materials/model/plugin.h"

namespace specula {

LocalModel::LocalModel(const Scene& scene, std::size_t object, const Registry& reg,
                       const std::string& param, const std::string& method)
    : m_object(int(object)) {
    const ObjectDesc& o = scene.objects[object];
    const MaterialDesc& m = scene.materials[std::size_t(o.material)];
    const std::string where = scene.source + ": /objects/" + std::to_string(object);
    const auto refuse = [&](const std::string& what) {
        throw InputError(where + "/" + param + ": " + method +
                         " evaluates the local illumination model without rays; material '" +
                         m.name + "' " + what);
    };
    if (m.normal) refuse("has a bump map, which needs the model per pixel (use phong)");
    if (!m.layers.empty()) refuse("is layered, which needs the layers per pixel (use phong)");
    if (m.turbulent_film())
        refuse("has a turbulent iridescent film, whose thickness follows the point (use phong)");
    if (std::holds_alternative<BindingPtr>(m.color))
        refuse("has a colour that follows a pattern (use phong)");
    for (const PluginUse& t : m.terms) {
        const TermPlugin* plugin = reg.find<TermPlugin>(t.type);
        if (!plugin) refuse("uses the unknown term '" + t.type + "'");
        const Need n = plugin->info().instance_needs(t.params);
        if (has(n, Need::ReflectionRays) || has(n, Need::RefractionRays))
            refuse("reflects or transmits light ('" + t.type + "')");
        if (t.params.any_binding()) refuse("has inputs that follow patterns (use phong)");
    }
    m_material = CompiledMaterial::compile(m, reg, scene, nullptr);
    m_shift = scene.camera.location;
    for (const PluginUse& l : scene.lights)
        if (const LightPlugin* plugin = reg.find<LightPlugin>(l.type)) {
            ParamSet params = l.params;
            for (const ParamSpec& spec : plugin->info().schema.specs())
                if (spec.is_point && params.has(spec.name))
                    params.set_unchecked(spec.name, params.vec(spec.name) - m_shift);
            m_lights.push_back(plugin->create(params));
        }
    m_ambient_light = glm::vec3(scene.ambient_light);
}

LocalModel::~LocalModel() = default;
LocalModel::LocalModel(LocalModel&&) noexcept = default;

glm::vec3 LocalModel::at(const glm::dvec3& P, const glm::vec3& N) const {
    SurfacePoint sp;
    sp.P = glm::vec3(P - m_shift);
    sp.Ng = N;
    sp.V = glm::normalize(-sp.P);  // the camera is at the origin of this frame
    sp.N = glm::dot(N, sp.V) < 0.0f ? -N : N;
    sp.object = m_object;
    sp.inputs = m_material.record.data();
    sp.base = glm::vec3(sp.inputs[0], sp.inputs[1], sp.inputs[2]);
    return shade_point(m_material, sp, m_lights, m_ambient_light);
}

VertexColors gouraud_vertex_colors(const Scene& scene, std::size_t object, const Shape& shape,
                                   const Registry& reg) {
    const MeshSurface* surface = shape.as_mesh();
    if (!surface) return {};
    const MeshData* mesh = &surface->mesh();
    const LocalModel model(scene, object, reg, "shading", "gouraud shading");
    VertexColors out;
    out.index.resize(mesh->faces.size());
    std::unordered_map<std::uint64_t, unsigned> seen;
    for (std::size_t f = 0; f < mesh->faces.size(); ++f)
        for (int c = 0; c < 3; ++c) {
            const unsigned pi = mesh->faces[f][c], ni = mesh->normal_index[f][c];
            const std::uint64_t key = (std::uint64_t(pi) << 32) | ni;
            const auto [it, fresh] = seen.emplace(key, unsigned(out.color.size()));
            out.index[f][c] = it->second;
            if (!fresh) continue;
            out.color.push_back(model.at(shape.to_render().point(mesh->positions[pi]),
                                         glm::vec3(shape.to_render().normal(mesh->normals[ni]))));
        }
    return out;
}

}  // namespace specula
