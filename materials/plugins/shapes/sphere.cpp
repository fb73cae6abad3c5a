// SPDX-License-Identifier: Apache-2.0
/**
 * Plugin `sphere` (shape): a sphere, or an ellipsoid once its object is scaled unevenly.
 *
 * | parameter | type   | default   | range | doc                    |
 * |-----------|--------|-----------|-------|------------------------|
 * | center    | vector | [0, 0, 0] |       | centre, object space   |
 * | radius    | number | 1         | > 0   | radius, object units   |
 *
 * Placed by a rotation, a uniform scale and a translation it stays a sphere, handed to the
 * intersection structure as its native primitive. Under any other transformation it is
 * intersected as POV-Ray does: the ray goes into object space (not renormalised, so the ray
 * parameter is the same in both spaces), meets the sphere there, and the normal comes back by
 * the inverse transpose.
 *
 * (u, v) is POV-Ray's spherical map about the centre, in POV-Ray's left-handed axes
 * (docs/povray-semantics.md 9.1): u = 0 on +x turning towards POV-Ray's +z (Specula's -z), v = 0 at
 * the bottom pole and 1 at the top. POV-Ray: `sphere { center, radius }`.
 */
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "materials/model/builtin.h"

namespace specula {
namespace {

class SphereShape final : public Shape {
  public:
    SphereShape(const ParamSet& p, const Transform& t, const RenderFrame& f)
        : Shape(t, f), m_center(p.vec("center")), m_radius(p.number("radius")) {
        double s = 1;
        m_native = t.is_similarity(&s);
        m_render_center = t.point(m_center);
        m_render_center_f = glm::vec3(m_render_center);
        m_render_radius = m_radius * s;
    }

    void attach(GeometrySink& sink) const override {
        if (m_native)
            sink.spheres({glm::vec4(glm::vec3(m_render_center), float(m_render_radius))});
        else
            sink.user(1);
    }

    bool intersect(unsigned, const glm::vec3& o, const glm::vec3& d, float tmin, float tmax,
                   float& t, glm::vec3& Ng) const override {
        const glm::dvec3 oo = to_render().inverse_point(glm::dvec3(o)) - m_center;
        const glm::dvec3 dd = glm::dmat3(to_render().inverse()) * glm::dvec3(d);
        const double a = glm::dot(dd, dd), b = glm::dot(oo, dd);
        const double c = glm::dot(oo, oo) - m_radius * m_radius;
        const double disc = b * b - a * c;
        if (disc < 0) return false;
        const double root = std::sqrt(disc);
        for (const double cand : {(-b - root) / a, (-b + root) / a}) {
            if (cand > tmin && cand < tmax) {
                t = float(cand);
                Ng = glm::vec3(to_render().normal(oo + cand * dd));
                return true;
            }
        }
        return false;
    }

    void decode(const RayHit& h, SurfaceInteraction& si, const Fill& fill) const override {
        // From the hit point rather than the structure's normal: exact and unit length.
        if (m_native)
            si.Ng = glm::normalize(si.P - m_render_center_f);
        else
            si.Ng = glm::vec3(
                to_render().normal(to_render().inverse_point(glm::dvec3(si.P)) - m_center));
        if (!fill.object_point && !fill.uv) return;
        const glm::dvec3 local = precise_local(h);
        si.P_object = local + m_center;
        if (!fill.uv) return;
        // POV-Ray's axes: z mirrored (translator/conventions.h).
        const glm::dvec3 q = local / glm::length(local);
        const double x = q.x, y = q.y, zp = -q.z;
        const double rho = std::sqrt(x * x + zp * zp);
        // POV-Ray's pole rule: u = 0 where x^2 + z^2 <= 1e-10.
        double theta = rho * rho > 1e-10 ? std::acos(std::clamp(x / rho, -1.0, 1.0)) : 0.0;
        if (zp < 0) theta = 2 * M_PI - theta;
        const double lat = std::asin(std::clamp(y, -1.0, 1.0));
        si.uv = glm::vec2(float(theta / (2 * M_PI)), float(0.5 + lat / M_PI));
        if (!fill.tangents) return;
        const double r = m_radius, cl = std::cos(lat), sl = std::sin(lat);
        const double ct = std::cos(theta), st = std::sin(theta);
        // P(u, v) = c + r (cos lat cos theta, sin lat, -cos lat sin theta), theta = 2 pi u,
        // lat = pi (v - 1/2); the derivatives are carried to render space by the transform.
        const glm::dvec3 du = 2 * M_PI * r * glm::dvec3(-cl * st, 0, -cl * ct);
        const glm::dvec3 dv = M_PI * r * glm::dvec3(-sl * ct, cl, sl * st);
        si.dpdu = glm::vec3(to_render().vector(du));
        si.dpdv = glm::vec3(to_render().vector(dv));
    }

    // N = n / |n| with n = A (M^-1 P - c), A the inverse transpose of M's linear part (for a
    // sphere kept native, n is P - C, A the identity up to the scale): dn = A M^-1 dP and dN is
    // its part across N, over |n|.
    glm::vec3 normal_derivative(const SurfaceInteraction& si, const glm::vec3& dP) const override {
        if (m_native) return dP / float(m_render_radius);
        const glm::dmat3 inv(to_render().inverse());
        const glm::dmat3 A = glm::transpose(inv);
        const glm::dvec3 n = A * (to_render().inverse_point(glm::dvec3(si.P)) - m_center);
        const glm::dvec3 dn = A * (inv * glm::dvec3(dP));
        const double len = glm::length(n);
        const glm::dvec3 N = n / len;
        return glm::vec3((dn - N * glm::dot(N, dn)) / len);
    }

    // The hit relative to the centre, in object space: the root of the ray's quadratic in
    // double nearest the structure's t, as POV-Ray intersects in
    // double (docs/povray-semantics.md 0).
    glm::dvec3 precise_local(const RayHit& h) const {
        const glm::dvec3 oo = to_render().inverse_point(glm::dvec3(h.o)) - m_center;
        const glm::dvec3 dd = glm::dmat3(to_render().inverse()) * glm::dvec3(h.d);
        const double a = glm::dot(dd, dd), b = glm::dot(oo, dd);
        const double disc = b * b - a * (glm::dot(oo, oo) - m_radius * m_radius);
        if (disc < 0) return to_render().inverse_point(glm::dvec3(h.o + h.t * h.d)) - m_center;
        const double root = std::sqrt(disc);
        const double t0 = (-b - root) / a, t1 = (-b + root) / a;
        const double t = std::abs(t0 - h.t) <= std::abs(t1 - h.t) ? t0 : t1;
        return oo + t * dd;
    }

    bool inside(const glm::dvec3& p) const override {
        return glm::length(to_render().inverse_point(p) - m_center) < m_radius;
    }

    // The sphere itself when it stays one; an ellipsoid holds the ball of its least stretch.
    bool convex() const override { return true; }

    SolidBall solid_ball() const override {
        if (m_native) return {m_render_center, m_render_radius, true};
        return {m_render_center, m_radius * to_render().least_stretch(), false};
    }

    Aabb bounds() const override {
        // Each render axis spans r |row of the linear part| about the centre.
        const glm::dmat3 A(to_render().matrix());
        glm::dvec3 ext;
        for (int i = 0; i < 3; ++i)
            ext[i] = m_radius * glm::length(glm::dvec3(A[0][i], A[1][i], A[2][i]));
        return {m_render_center - ext, m_render_center + ext};
    }

  private:
    glm::dvec3 m_center;
    double m_radius;
    bool m_native = true;
    glm::dvec3 m_render_center;
    glm::vec3 m_render_center_f;  // the hot path's, in float like the hit point
    double m_render_radius = 1;
};

const PluginInfo& info() {
    static const PluginInfo i{
        .kind = PluginKind::Shape,
        .name = "sphere",
        .summary = "Sphere (an ellipsoid under non-uniform scale)",
        .doc = "POV-Ray `sphere { center, radius }`; uv is POV-Ray's spherical map.",
        .schema = {point("center", {0, 0, 0}, "centre, object space"),
                   positive("radius", 1, "radius, object units")}};
    return i;
}

}  // namespace
SPECULA_PLUGIN(sphere, ShapePlugin, SphereShape, info)
}  // namespace specula
