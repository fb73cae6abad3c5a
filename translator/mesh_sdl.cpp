// SPDX-License-Identifier: Apache-2.0
#include "translator/mesh_sdl.h"

#include <charconv>
#include <cstdint>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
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
void put(std::string& s, unsigned v) {
    char buf[16];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
}
// "<x,y,z>": a position or normal (dvec3), or a face's three indices (uvec3).
template <class Vec3>
void put3(std::string& s, const Vec3& v) {
    s += '<';
    put(s, v.x);
    s += ',';
    put(s, v.y);
    s += ',';
    put(s, v.z);
    s += '>';
}

// The longest text of one item, its separator included: a float's shortest round-trip form
// takes at most 15 characters ("-1.17549435e-38"), an index as many digits as the largest
// index, the separator at most ",\n    ".
constexpr std::uint64_t kFloatChars = 15, kSeparatorChars = 6;
std::uint64_t vector_chars(int n) {
    return n * kFloatChars + (n - 1) + 2 + kSeparatorChars;
}
std::uint64_t index_chars(std::size_t count) {
    return 3 * std::to_string(count).size() + 4 + kSeparatorChars;
}

// The mesh2 text takes up to twice its length while it grows, then is copied into the
// object's filled template and from there into the scene's text, one copy living beside the
// one before it: three times the longest text it can be is what it may take at once, refused
// before any of it is written when that cannot be allocated.
void check_text_fits(const MeshData& m, bool normals, std::size_t gouraud_colors,
                     const std::string& where) {
    const std::uint64_t faces = m.faces.size();
    std::uint64_t chars =
        m.positions.size() * vector_chars(3) + faces * index_chars(m.positions.size());
    if (normals)
        chars += m.normals.size() * vector_chars(3) + faces * index_chars(m.normals.size());
    if (m.has_uv()) chars += m.uvs.size() * vector_chars(2) + faces * index_chars(m.uvs.size());
    // A vertex texture: "texture { pigment { rgb <r, g, b> } finish { ... } }", a colour's
    // components written in full precision.
    if (gouraud_colors > 0)
        chars += gouraud_colors * (3 * 26 + 80) + faces * index_chars(gouraud_colors);
    constexpr std::uint64_t kCopies = 3;
    if (const std::uint64_t need = kCopies * chars, can = allocatable_bytes(); need > can)
        throw InputError(where + ": the mesh2 text of " + std::to_string(faces) +
                         " triangles needs up to " + byte_size(need) + "; " +
                         allocatable_phrase(can));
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
    VertexColors vc;
    if (shading == MeshShading::Gouraud) {
        if (ctx.object < 0)
            throw std::logic_error(ctx.where + ": a Gouraud mesh is exported within its scene");
        const ObjectDesc& o = ctx.scene.objects[std::size_t(ctx.object)];
        const auto shape =
            ctx.registry->find<ShapePlugin>("mesh")->create(p, o.transform, RenderFrame{});
        vc = gouraud_vertex_colors(ctx.scene, std::size_t(ctx.object), *shape, *ctx.registry);
    }
    check_text_fits(m, shading == MeshShading::Phong, vc.color.size(), ctx.where);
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
    if (!vc.empty()) {
        // The intensities as emission only: no ambient, no diffuse, no highlight of its own.
        block(s, "texture_list", vc.color.size(), [&](std::size_t i) {
            s += "texture { pigment { rgb ";
            s += sdl_vector(glm::dvec3(vc.color[i]));
            s += " } finish { ambient 0 diffuse 0 emission 1 } }";
        });
    }
    block(s, "face_indices", m.faces.size(), [&](std::size_t i) {
        put3(s, m.faces[i]);
        if (!vc.empty()) {
            s += ',';
            put(s, vc.index[i].x);
            s += ',';
            put(s, vc.index[i].y);
            s += ',';
            put(s, vc.index[i].z);
        }
    });
    if (shading == MeshShading::Phong)
        block(s, "normal_indices", m.normal_index.size(),
              [&](std::size_t i) { put3(s, m.normal_index[i]); });
    if (m.has_uv())
        block(s, "uv_indices", m.uv_index.size(), [&](std::size_t i) { put3(s, m.uv_index[i]); });
    a["body"] = std::move(s);
}

}  // namespace specula
