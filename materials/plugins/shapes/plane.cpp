// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `plane` (shape): the points P with normal . P = offset.
 *
 * | parameter | type   | default   | range    | doc                                  |
 * |-----------|--------|-----------|----------|--------------------------------------|
 * | normal    | vector | [0, 1, 0] | non-zero | outward normal, object space         |
 * | offset    | number | 0         |          | normal . P = offset, normal as written |
 *
 * The normal is the one written: loading divides it and `offset` by its length (so does the
 * translator, as POV-Ray normalises the normal but keeps the distance), so `offset` is the
 * distance from the origin only for a unit normal. The inside is the half-space the normal
 * points away from, as POV-Ray's. Any affine placement keeps a plane a plane: it is
 * intersected analytically in render space (no bounding box can hold it). (u, v) are the
 * world x and y of the hit, whatever the placement: POV-Ray has no map of its own for planes
 * and falls back to that (ObjectBase::UVCoord), so a uv pattern on a tilted plane is sheared,
 * in both renderers. POV-Ray: `plane { normal, offset }`.
 */
#include <cmath>

#include <glm/geometric.hpp>

#include "materials/model/builtin.h"
#include "materials/model/scene.h"

namespace specula {
namespace {

class PlaneShape final : public Shape {
  public:
    PlaneShape(const ParamSet& p, const Transform& t, const RenderFrame& f) : Shape(t, f) {
        m_object_normal = glm::normalize(p.vec("normal"));
        m_object_offset = p.number("offset") / glm::length(p.vec("normal"));
        m_normal = t.normal(m_object_normal);
        m_normal_f = glm::vec3(m_normal);
        m_offset = glm::dot(m_normal, t.point(m_object_normal * m_object_offset));
    }

    void attach(GeometrySink& sink) const override {
        sink.plane(glm::vec3(m_normal), float(m_offset));
    }

    // A half-space: its solid lies below every tangent plane, which is itself.
    bool convex() const override { return true; }

    void decode(const RayHit& h, SurfaceInteraction& si, const Fill& fill) const override {
        si.Ng = m_normal_f;
        if (!fill.object_point && !fill.uv) return;
        // The ray met in object space in double, then put on the plane exactly.
        const glm::dvec3 o = to_render().inverse_point(glm::dvec3(h.o));
        const glm::dvec3 d = glm::dmat3(to_render().inverse()) * glm::dvec3(h.d);
        const double nd = glm::dot(m_object_normal, d);
        glm::dvec3 p = nd != 0 ? o + d * ((m_object_offset - glm::dot(m_object_normal, o)) / nd)
                               : to_render().inverse_point(glm::dvec3(si.P));
        p -= m_object_normal * (glm::dot(m_object_normal, p) - m_object_offset);
        si.P_object = p;
        if (!fill.uv) return;
        const glm::dvec3 q = to_render().point(p) + frame().origin;
        si.uv = glm::vec2(float(q.x), float(q.y));
        if (!fill.tangents) return;
        // P(u, v) stays on the plane: move along the plane so that world x (or y) grows by 1.
        si.dpdu = glm::vec3(along(glm::dvec3(1, 0, 0)));
        si.dpdv = glm::vec3(along(glm::dvec3(0, 1, 0)));
    }

    bool inside(const glm::dvec3& p) const override { return glm::dot(m_normal, p) < m_offset; }

    Aabb bounds() const override {
        Aabb b;
        b.infinite = true;
        return b;
    }

  private:
    // The in-plane direction along which world `axis` grows by 1: the axis projected onto
    // the plane, rescaled; zero when the plane is perpendicular to the axis.
    glm::dvec3 along(const glm::dvec3& axis) const {
        const glm::dvec3 t = axis - m_normal * glm::dot(m_normal, axis);
        const double a = glm::dot(t, axis);
        return std::abs(a) > 1e-12 ? t / a : glm::dvec3(0.0);
    }

    glm::dvec3 m_object_normal, m_normal;  // unit, in object and render space
    glm::vec3 m_normal_f;                  // the hot path's
    double m_object_offset = 0, m_offset = 0;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Shape,
        .name = "plane",
        .summary = "Infinite plane normal . P = offset",
        .doc = "POV-Ray `plane { normal, offset }`; inside is opposite the normal.",
        .schema = {vector("normal", {0, 1, 0}, "outward normal, object space", true),
                   number("offset", 0, -kMaxCoordinate, kMaxCoordinate,
                          "normal . P = offset, for the normal as written")}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(plane, ShapePlugin, PlaneShape, info)
}  // namespace specula
