// SPDX-License-Identifier: Apache-2.0
#include "materials/mesh_shading.h"

#include <cstdint>
#include <memory>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "materials/error.h"
#include "materials/mesh.h"
#include "materials/plugin.h"

namespace specula {

VertexColors gouraud_vertex_colors(const Scene& scene, std::size_t object, const Shape& shape,
                                   const Registry& reg) {
    const MeshData* mesh = shape.mesh();
    if (!mesh) return {};
    const ObjectDesc& o = scene.objects[object];
    const MaterialDesc& m = scene.materials[std::size_t(o.material)];
    const std::string where = scene.source + ": /objects/" + std::to_string(object);
    const auto refuse = [&](const std::string& what) {
        throw InputError(where +
                         "/shading: gouraud shading evaluates the local illumination "
                         "model at the vertices; material '" +
                         m.name + "' " + what);
    };
    if (m.normal) refuse("has a bump map, which needs the model per pixel (use phong)");
    if (std::holds_alternative<BindingPtr>(m.color))
        refuse("has a colour that follows a pattern (use phong)");

    // The material's record (colour, then each term's inputs) and its terms, as the renderer
    // lays them out (renderer/render.cpp: compile_material).
    std::vector<float> record;
    const ParamSet colour = validate_params(material_schema(), {{"color", m.color}}, where);
    record = colour.record();
    std::vector<std::unique_ptr<ShadingTerm>> terms;
    for (const PluginUse& t : m.terms) {
        const TermPlugin* plugin = reg.find<TermPlugin>(t.type);
        if (!plugin) refuse("uses the unknown term '" + t.type + "'");
        const Need n = plugin->info().instance_needs(t.params);
        if (has(n, Need::ReflectionRays) || has(n, Need::RefractionRays))
            refuse("reflects or transmits light ('" + t.type +
                   "'), which vertex intensities cannot carry");
        if (t.params.any_binding()) refuse("has inputs that follow patterns (use phong)");
        ParamSet params = t.params;
        params.set_base(int(record.size()));
        record.insert(record.end(), params.record().begin(), params.record().end());
        terms.push_back(plugin->create(params));
    }
    // Evaluated camera-relative in float, as the renderer shades (renderer/rebase.h): the
    // lights' positions and the vertices move by the camera's position in double first, so
    // the export (in world space) and the renderer (already camera-relative) agree exactly.
    const glm::dvec3 shift = scene.camera.location;
    std::vector<std::unique_ptr<Light>> lights;
    for (const PluginUse& l : scene.lights)
        if (const LightPlugin* plugin = reg.find<LightPlugin>(l.type)) {
            ParamSet params = l.params;
            for (const ParamSpec& spec : plugin->info().schema.specs())
                if (spec.is_point) params.set_unchecked(spec.name, params.vec(spec.name) - shift);
            lights.push_back(plugin->create(params));
        }

    const glm::vec3 eye(0.0f), Ia(scene.ambient_light);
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
            SurfacePoint sp;
            sp.P = glm::vec3(shape.to_render().point(mesh->positions[pi]) - shift);
            sp.Ng = glm::vec3(shape.to_render().normal(mesh->normals[ni]));
            sp.V = glm::normalize(eye - sp.P);
            sp.N = glm::dot(sp.Ng, sp.V) < 0.0f ? -sp.Ng : sp.Ng;
            sp.object = int(object);
            sp.inputs = record.data();
            sp.base = glm::vec3(record[0], record[1], record[2]);
            for (const auto& t : terms)
                t->prepare(sp);
            glm::vec3 I(0.0f);
            for (const auto& t : terms)
                I += t->ambient(sp, Ia);
            for (const auto& light : lights) {
                LightSample ls;
                if (!light->illuminate(sp.P, ls)) continue;
                if (!(glm::dot(sp.N, ls.L) > kBacklightEpsilon)) continue;
                for (const auto& t : terms)
                    I += t->direct(sp, ls);
            }
            out.color.push_back(I);
        }
    return out;
}

}  // namespace specula
