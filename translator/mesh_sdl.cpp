// SPDX-License-Identifier: Apache-2.0
#include "translator/mesh_sdl.h"

#include <charconv>

#include "imaging/error.h"
#include "materials/meshes/mesh.h"
#include "materials/meshes/mesh_shading.h"
#include "translator/sdl.h"

namespace specula {
namespace {

// POV-Ray keeps mesh data in float32: the shortest text that reads back as the same float.
void put(std::string& s, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, float(v));
    s.append(buf, r.ptr);
}
void put3(std::string& s, const glm::dvec3& v) {
    s += '<';
    put(s, v.x);
    s += ',';
    put(s, v.y);
    s += ',';
    put(s, v.z);
    s += '>';
}
void put_index(std::string& s, const glm::uvec3& f) {
    s += '<' + std::to_string(f.x) + ',' + std::to_string(f.y) + ',' + std::to_string(f.z) + '>';
}

// "name { n,\n  item, item, ...\n}" with `each` writing item i.
template <class F>
void block(std::string& s, const char* name, std::size_t n, F each) {
    s += "\n  ";
    s += name;
    s += " { " + std::to_string(n);
    for (std::size_t i = 0; i < n; ++i) {
        s += i % 8 == 0 ? ",\n    " : ", ";
        each(i);
    }
    s += "\n  }";
}

}  // namespace

void pov_mesh_args(const ParamSet& p, const PovContext& ctx, TemplateArgs& a) {
    const std::shared_ptr<const MeshData> mesh = build_mesh(p);
    const MeshData& m = *mesh;
    const MeshShading shading = mesh_shading_from(p.str("shading"));
    for (const ParamSpec& spec : ctx.registry->find_info(PluginKind::Shape, "mesh")->schema.specs())
        a.erase(spec.name);
    std::string s;
    block(s, "vertex_vectors", m.positions.size(),
          [&](std::size_t i) { put3(s, to_pov(m.positions[i])); });
    if (shading == MeshShading::Phong)
        block(s, "normal_vectors", m.normals.size(),
              [&](std::size_t i) { put3(s, to_pov(m.normals[i])); });
    if (m.has_uv())
        block(s, "uv_vectors", m.uvs.size(), [&](std::size_t i) {
            s += '<';
            put(s, m.uvs[i].x);
            s += ',';
            put(s, m.uvs[i].y);
            s += '>';
        });
    VertexColors vc;
    if (shading == MeshShading::Gouraud) {
        if (ctx.object < 0)
            throw std::logic_error(ctx.where + ": a Gouraud mesh is exported within its scene");
        const ObjectDesc& o = ctx.scene.objects[std::size_t(ctx.object)];
        const auto shape =
            ctx.registry->find<ShapePlugin>("mesh")->create(p, o.transform, RenderFrame{});
        vc = gouraud_vertex_colors(ctx.scene, std::size_t(ctx.object), *shape, *ctx.registry);
        // The intensities as emission only: no ambient, no diffuse, no highlight of its own.
        block(s, "texture_list", vc.color.size(), [&](std::size_t i) {
            s += "texture { pigment { rgb ";
            s += sdl_vector(glm::dvec3(vc.color[i]));
            s += " } finish { ambient 0 diffuse 0 emission 1 } }";
        });
    }
    block(s, "face_indices", m.faces.size(), [&](std::size_t i) {
        put_index(s, m.faces[i]);
        if (!vc.empty())
            s += ',' + std::to_string(vc.index[i].x) + ',' + std::to_string(vc.index[i].y) + ',' +
                 std::to_string(vc.index[i].z);
    });
    if (shading == MeshShading::Phong)
        block(s, "normal_indices", m.normal_index.size(),
              [&](std::size_t i) { put_index(s, m.normal_index[i]); });
    if (m.has_uv())
        block(s, "uv_indices", m.uv_index.size(),
              [&](std::size_t i) { put_index(s, m.uv_index[i]); });
    a["body"] = s;
}

}  // namespace specula
