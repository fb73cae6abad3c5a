// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `box` (shape): an axis-aligned box in object space (a parallelepiped once placed).
 *
 * | parameter | type   | default      | range     | doc             |
 * |-----------|--------|--------------|-----------|-----------------|
 * | min       | vector | [-1, -1, -1] | < max     | lowest corner   |
 * | max       | vector | [1, 1, 1]    | > min     | highest corner  |
 *
 * Twelve triangles with their corners carried to render space: an affine map keeps faces
 * flat, so this is exact under any placement. Normals are the faces' object normals carried
 * by the inverse transpose. (u, v) is POV-Ray's 4 x 3 cube cross (Box::UVCoord): the hit
 * scaled into [0, 1]^3 of the box in object space, in POV-Ray's axes (z' = -z), each face in
 * its cell: -x, +z', +x, -z' along the middle row, +y above +z', -y below. From outside the
 * side faces read mirrored, as in POV-Ray. POV-Ray: `box { min, max }`.
 */
#include <algorithm>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"

namespace specula {
namespace {

// Outward normals of a box's faces in the order the triangles are built below.
const glm::dvec3 kFaceNormals[6] = {{-1, 0, 0}, {1, 0, 0},  {0, -1, 0},
                                    {0, 1, 0},  {0, 0, -1}, {0, 0, 1}};
// Corner indices (bit 0: x max, bit 1: y max, bit 2: z max), two triangles per face.
const unsigned kTris[12][3] = {{0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}, {0, 1, 5}, {0, 5, 4},
                               {2, 6, 7}, {2, 7, 3}, {0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}};

class BoxShape final : public Shape {
  public:
    BoxShape(const ParamSet& p, const Transform& t, const RenderFrame& f)
        : Shape(t, f), m_min(p.vec("min")), m_max(p.vec("max")) {
        for (int f = 0; f < 6; ++f)
            m_normals[f] = glm::vec3(t.normal(kFaceNormals[f]));
    }

    glm::dvec3 corner(int c) const {
        return {c & 1 ? m_max.x : m_min.x, c & 2 ? m_max.y : m_min.y, c & 4 ? m_max.z : m_min.z};
    }

    void attach(GeometrySink& sink) const override {
        std::vector<glm::vec3> v;
        for (int c = 0; c < 8; ++c)
            v.emplace_back(to_render().point(corner(c)));
        std::vector<glm::uvec3> idx;
        for (const auto& t : kTris)
            idx.emplace_back(t[0], t[1], t[2]);
        sink.triangles(v, idx);
    }

    void decode(const RayHit& h, SurfaceInteraction& si, const Fill& fill) const override {
        const int face = int(h.prim % 12) / 2;
        si.Ng = m_normals[face];
        if (!fill.object_point && !fill.uv) return;
        // The ray met in object space in double, then put on its face exactly.
        const glm::dvec3 ro = to_render().inverse_point(glm::dvec3(h.o));
        const glm::dvec3 rd = glm::dmat3(to_render().inverse()) * glm::dvec3(h.d);
        const int axis = face / 2;
        const double wall = face % 2 ? m_max[axis] : m_min[axis];
        glm::dvec3 o = rd[axis] != 0 ? ro + rd * ((wall - ro[axis]) / rd[axis])
                                     : to_render().inverse_point(glm::dvec3(si.P));
        o[axis] = wall;
        si.P_object = o;
        if (!fill.uv) return;
        // POV-Ray's axes, scaled to the unit cube.
        const glm::dvec3 lo(m_min.x, m_min.y, -m_max.z), hi(m_max.x, m_max.y, -m_min.z);
        const glm::dvec3 p = (glm::dvec3(o.x, o.y, -o.z) - lo) / (hi - lo);
        // Faces: 0 -x, 1 +x, 2 -y, 3 +y, 4 Specula -z = POV-Ray +z, 5 Specula +z = POV-Ray -z.
        // u per unit of p along the face's own axes, for the tangents below.
        glm::dvec2 st;
        glm::dvec3 du(0.0), dv(0.0);  // d(p_pov)/du and d(p_pov)/dv
        switch (face) {
            case 0:
                st = {p.z / 4, 1.0 / 3 + p.y / 3}, du = {0, 0, 4}, dv = {0, 3, 0};
                break;
            case 4:
                st = {0.25 + p.x / 4, 1.0 / 3 + p.y / 3}, du = {4, 0, 0}, dv = {0, 3, 0};
                break;
            case 1:
                st = {0.75 - p.z / 4, 1.0 / 3 + p.y / 3}, du = {0, 0, -4}, dv = {0, 3, 0};
                break;
            case 5:
                st = {1 - p.x / 4, 1.0 / 3 + p.y / 3}, du = {-4, 0, 0}, dv = {0, 3, 0};
                break;
            case 3:
                st = {0.25 + p.x / 4, 1 - p.z / 3}, du = {4, 0, 0}, dv = {0, 0, -3};
                break;
            default:
                st = {0.25 + p.x / 4, p.z / 3}, du = {4, 0, 0}, dv = {0, 0, 3};
                break;
        }
        si.uv = glm::vec2(st);
        if (!fill.tangents) return;
        // Back from the unit cube in POV-Ray's axes to object space, then to render space.
        const glm::dvec3 size = hi - lo;
        const auto to_object = [&](glm::dvec3 d) {
            d *= size;
            return glm::dvec3(d.x, d.y, -d.z);
        };
        si.dpdu = glm::vec3(to_render().vector(to_object(du)));
        si.dpdv = glm::vec3(to_render().vector(to_object(dv)));
    }

    bool inside(const glm::dvec3& p) const override {
        const glm::dvec3 q = to_render().inverse_point(p);
        return q.x > m_min.x && q.y > m_min.y && q.z > m_min.z && q.x < m_max.x && q.y < m_max.y &&
               q.z < m_max.z;
    }

    bool convex() const override { return true; }

    // The largest ball of the box in object space, carried by the placement's least stretch.
    SolidBall solid_ball() const override {
        const glm::dvec3 half = 0.5 * (m_max - m_min);
        return {to_render().point(0.5 * (m_min + m_max)),
                std::min({half.x, half.y, half.z}) * to_render().least_stretch(), false};
    }

    Aabb bounds() const override {
        Aabb b{glm::dvec3(INFINITY), glm::dvec3(-INFINITY)};
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 q = to_render().point(corner(c));
            b.lo = glm::min(b.lo, q);
            b.hi = glm::max(b.hi, q);
        }
        return b;
    }

  private:
    glm::dvec3 m_min, m_max;
    glm::vec3 m_normals[6];
};

std::string check_box(const ParamSet& p) {
    const glm::dvec3 lo = p.vec("min"), hi = p.vec("max");
    for (int a = 0; a < 3; ++a)
        if (!(lo[a] < hi[a])) return "max: expected max > min on every axis";
    return "";
}

const PluginInfo& info() {
    static const PluginInfo i{.kind = PluginKind::Shape,
                              .name = "box",
                              .summary = "Box between two corners (axis-aligned in object space)",
                              .doc = "POV-Ray `box { min, max }`.",
                              .schema = {point("min", {-1, -1, -1}, "lowest corner, object space"),
                                         point("max", {1, 1, 1}, "highest corner, object space")},
                              .check = check_box};
    return i;
}

}  // namespace
SPECULA_PLUGIN(box, ShapePlugin, BoxShape, info)
}  // namespace specula
