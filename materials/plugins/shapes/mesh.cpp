// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `mesh` (shape): a triangle mesh, read from a Wavefront OBJ file or tessellated from
 * a primitive, shaded flat, by Gouraud's method or by Phong's.
 *
 * | parameter    | type    | default | range       | doc                                     |
 * |--------------|---------|---------|-------------|-----------------------------------------|
 * | source       | enum    | file    |             | file, uv_sphere, cylinder, torus        |
 * | file         | string  | ""      |             | the OBJ file, relative to the scene file |
 * | radius       | number  | 1       | > 0         | sphere and cylinder radius, torus major radius |
 * | minor_radius | number  | 0.25    | > 0         | torus tube radius                       |
 * | height       | number  | 2       | > 0         | cylinder height (an open tube about y)  |
 * | segments     | integer | 32      | [3, 100000] | divisions around the axis               |
 * | rings        | integer | 16      | [2, 100000] | divisions along it (the torus: round the tube) |
 * | normals      | enum    | average |             | average, angle, file                    |
 * | shading      | enum    | phong   |             | flat, gouraud, phong                    |
 *
 * Vertex normals: `average` is the plain N_v = sum_k N_k / |sum_k N_k| over the unit normals
 * of the faces around the vertex, `angle` weights each by the face's angle there, `file` takes
 * the OBJ's `vn` (materials/meshes/mesh.h; degenerate input is handled there). Shading: `flat` uses
 * the face normal; `phong` interpolates the vertex normals with the hit's barycentrics
 * (perspective-correct, since they are the ray's), renormalises, and the illumination model
 * runs per pixel; `gouraud` evaluates the model at the vertices and interpolates the
 * intensities (renderer/mesh_shading.h). The mesh is not a solid (POV-Ray's mesh without
 * inside_vector): inside() is false. (u, v) are the mesh's own, interpolated, when it has
 * them; the primitives' run round the axis from +x and along it. POV-Ray: `mesh2`
 * (normal_vectors for phong, per-vertex textures for gouraud).
 */
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "imaging/error.h"
#include "materials/meshes/mesh.h"
#include "materials/model/builtin.h"

namespace specula {
namespace {

class MeshShape final : public Shape, public MeshSurface {
  public:
    MeshShape(const ParamSet& p, const Transform& t, const RenderFrame& f)
        : Shape(t, f), m_mesh(build_mesh(p)), m_shading(mesh_shading_from(p.str("shading"))) {
        const MeshData& m = *m_mesh;
        for (const glm::dvec3& q : m.positions)
            m_render.emplace_back(t.point(q));
        // The inverse transpose without normalising: it is linear, so interpolating the
        // carried normals and normalising once is POV-Ray's order (interpolate, transform,
        // normalise).
        const glm::dmat3 A = glm::transpose(glm::inverse(glm::dmat3(t.matrix())));
        if (m_shading == MeshShading::Phong)
            for (const glm::dvec3& n : m.normals)
                m_normals.emplace_back(A * n);
    }

    void attach(GeometrySink& sink) const override { sink.triangles(m_render, m_mesh->faces); }

    void decode(const RayHit& h, SurfaceInteraction& si, const Fill& fill) const override {
        const glm::uvec3 f = m_mesh->faces[h.prim];
        const glm::vec3 &a = m_render[f.x], &b = m_render[f.y], &c = m_render[f.z];
        const glm::vec3 ng = glm::cross(b - a, c - a);
        si.Ng = ng / glm::length(ng);  // Embree reports no hit on a zero-area face
        const float u = h.bary.x, v = h.bary.y, w = 1.0f - u - v;
        si.bary = h.bary;
        if (m_shading == MeshShading::Phong) {
            const glm::uvec3 n = m_mesh->normal_index[h.prim];
            const glm::vec3 s = w * m_normals[n.x] + u * m_normals[n.y] + v * m_normals[n.z];
            const float len = glm::length(s);
            // Normals that cancel here (a fold) give no direction: the face's then.
            si.Ns = len > 0.0f && std::isfinite(len) ? s / len : si.Ng;
        }
        if (!fill.object_point && !fill.uv) return;
        // The hit again in object space and in double, so that patterns see a point on the
        // triangle to double precision wherever the mesh is.
        const glm::dvec3 ro = to_render().inverse_point(glm::dvec3(h.o));
        const glm::dvec3 rd = glm::dmat3(to_render().inverse()) * glm::dvec3(h.d);
        const glm::dvec3 &A = m_mesh->positions[f.x], &B = m_mesh->positions[f.y],
                         &C = m_mesh->positions[f.z];
        glm::dvec3 bary(w, u, v);
        const glm::dvec3 e1 = B - A, e2 = C - A, pv = glm::cross(rd, e2);
        const double det = glm::dot(e1, pv);
        if (det != 0.0) {
            const glm::dvec3 tv = ro - A, qv = glm::cross(tv, e1);
            const double bu = glm::dot(tv, pv) / det, bv = glm::dot(rd, qv) / det;
            bary = {1.0 - bu - bv, bu, bv};
        }
        si.P_object = bary.x * A + bary.y * B + bary.z * C;
        if (!fill.uv || !m_mesh->has_uv()) return;
        const glm::uvec3 t = m_mesh->uv_index[h.prim];
        const glm::dvec2 &ta = m_mesh->uvs[t.x], &tb = m_mesh->uvs[t.y], &tc = m_mesh->uvs[t.z];
        si.uv = glm::vec2(bary.x * ta + bary.y * tb + bary.z * tc);
        if (!fill.tangents) return;
        // dP = dpdu du + dpdv dv along both edges: a 2 x 2 system per face.
        const glm::dvec2 d1 = tb - ta, d2 = tc - ta;
        const double det_uv = d1.x * d2.y - d1.y * d2.x;
        if (det_uv == 0.0) return;
        const glm::dvec3 dpdu = (d2.y * e1 - d1.y * e2) / det_uv;
        const glm::dvec3 dpdv = (d1.x * e2 - d2.x * e1) / det_uv;
        si.dpdu = glm::vec3(to_render().vector(dpdu));
        si.dpdv = glm::vec3(to_render().vector(dpdv));
    }

    bool inside(const glm::dvec3&) const override { return false; }

    Aabb bounds() const override {
        Aabb b{glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};
        for (const glm::dvec3& q : m_mesh->positions) {
            const glm::dvec3 r = to_render().point(q);
            b.lo = glm::min(b.lo, r);
            b.hi = glm::max(b.hi, r);
        }
        return b;
    }

    const MeshSurface* as_mesh() const override { return this; }
    const MeshData& mesh() const override { return *m_mesh; }
    MeshShading shading() const override { return m_shading; }

  private:
    std::shared_ptr<const MeshData> m_mesh;
    MeshShading m_shading;
    std::vector<glm::vec3> m_render;   // vertices in render space, the structure's
    std::vector<glm::vec3> m_normals;  // Phong: vertex normals by the inverse transpose
};

std::string check_mesh(const ParamSet& p) {
    const bool file = p.str("source") == "file";
    if (file && p.str("file").empty()) return "file: expected an OBJ file for source \"file\"";
    if (!file && !p.str("file").empty())
        return "file: a file is read only with \"source\": \"file\"";
    if (!file && p.str("normals") == "file")
        return "normals: a tessellated primitive has no file normals; use average or angle";
    // The file is read here, so that its errors carry the scene's JSON location; the mesh
    // stays cached for the shape that the renderer makes from the same parameters.
    try {
        build_mesh(p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

Need mesh_needs(const ParamSet& p) {
    const std::string s = p.str("shading");
    return s == "phong" ? Need::ShadingNormals : s == "gouraud" ? Need::VertexShading : Need::None;
}

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Shape,
        .name = "mesh",
        .summary = "Triangle mesh from an OBJ file or a tessellated primitive",
        .doc = "Flat, Gouraud or Phong shading; POV-Ray `mesh2`.",
        .schema = {choice("source", "file", {"file", "uv_sphere", "cylinder", "torus"},
                          "where the triangles come from"),
                   path("file", "the OBJ file, relative to the scene file"),
                   positive("radius", 1, "sphere and cylinder radius, torus major radius"),
                   positive("minor_radius", 0.25, "torus tube radius"),
                   positive("height", 2, "cylinder height (an open tube about y)"),
                   integer("segments", 32, 3, 100000, "divisions around the axis"),
                   integer("rings", 16, 2, 100000,
                           "divisions along it (the torus: round the tube)"),
                   choice("normals", "average", {"average", "angle", "file"},
                          "vertex normals: the plain average, angle-weighted, or the file's"),
                   choice("shading", "phong", {"flat", "gouraud", "phong"},
                          "flat (face normal), gouraud (vertex intensities), phong (normals)")},
        .needs = Need::ShadingNormals | Need::VertexShading,
        .check = check_mesh,
        .needs_of = mesh_needs};
    return i;
}

}  // namespace

SPECULA_PLUGIN(mesh, ShapePlugin, MeshShape, info)
}  // namespace specula
