// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/facets.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/params/format.h"

namespace specula {
namespace {

/// Planarity tolerance, relative to the polygon's size: far above double's rounding of the
/// frame, far below anything a renderer could resolve.
constexpr double kPlanarTolerance = 1e-6;

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The signed doubled area of the triangle (a, b, c): > 0 counter-clockwise.
double orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether q, collinear with segment ab, lies on it.
bool on_segment(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& q) {
    return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
           q.y <= std::max(a.y, b.y);
}

// Whether segments ab and cd cross or touch.
bool segments_meet(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                   const glm::dvec2& d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d);
    const double o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
           (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Newell's normal: twice the vector area of the polygon, robust for any planar polygon.
glm::dvec3 newell(const std::vector<glm::dvec3>& v) {
    glm::dvec3 s(0.0);
    for (std::size_t i = 1; i + 1 < v.size(); ++i)
        s += glm::cross(v[i] - v[0], v[i + 1] - v[0]);
    return s;
}

double size_of(const std::vector<glm::dvec3>& v) {
    glm::dvec3 lo = v[0], hi = v[0];
    for (const glm::dvec3& p : v) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return glm::length(hi - lo);
}

// The frame and plane coordinates, without checks.
FacetPolygon frame_of(const std::vector<glm::dvec3>& v) {
    FacetPolygon f;
    f.origin = v[0];
    f.n = glm::normalize(newell(v));
    const glm::dvec3 edge = v[1] - v[0];
    f.e1 = glm::normalize(edge - f.n * glm::dot(f.n, edge));
    f.e2 = glm::cross(f.n, f.e1);
    for (const glm::dvec3& p : v)
        f.points.emplace_back(glm::dot(p - f.origin, f.e1), glm::dot(p - f.origin, f.e2));
    return f;
}

}  // namespace

std::string facet_polygon_error(const std::vector<glm::dvec3>& v) {
    const std::size_t n = v.size();
    if (n < 3 || n > std::size_t(kMaxFacetVertices))
        return "expected 3 to " + std::to_string(kMaxFacetVertices) + " vertices, got " +
               std::to_string(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(v[i]) || glm::any(glm::greaterThan(glm::abs(v[i]), glm::dvec3(kMaxCoordinate))))
            return "vertex " + std::to_string(i) + ": expected coordinates within +-1e15";
        if (v[i] == v[(i + 1) % n])
            return "vertex " + std::to_string((i + 1) % n) + " repeats vertex " +
                   std::to_string(i) + "; expected distinct consecutive vertices";
    }
    const double size = size_of(v);
    const glm::dvec3 area2 = newell(v);
    // A sliver far below the polygon's size squared is a line, whatever rounding says.
    if (!(glm::length(area2) > 1e-12 * size * size))
        return "expected a polygon of non-zero area (its vertices are collinear)";
    const FacetPolygon f = frame_of(v);
    for (std::size_t i = 0; i < n; ++i) {
        const double off = std::abs(glm::dot(v[i] - f.origin, f.n));
        if (off > kPlanarTolerance * size)
            return "expected a planar polygon: vertex " + std::to_string(i) + " lies " +
                   format_number(off) + " off the plane of the others";
    }
    const std::vector<glm::dvec2>& p = f.points;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2 &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
        // Neighbours share a vertex; they may not fold back along each other.
        if (n > 3 && orient(a, b, c) == 0 && glm::dot(b - a, c - b) < 0)
            return "expected a simple polygon: edges " + std::to_string(i) + " and " +
                   std::to_string((i + 1) % n) + " fold back over each other";
        for (std::size_t j = i + 2; j < n; ++j) {
            if ((j + 1) % n == i) continue;  // the last edge neighbours the first
            if (segments_meet(a, b, p[j], p[(j + 1) % n]))
                return "expected a simple polygon: edges " + std::to_string(i) + " and " +
                       std::to_string(j) + " cross";
        }
    }
    return "";
}

FacetPolygon facet_polygon(const std::vector<glm::dvec3>& v, double depth) {
    FacetPolygon f = frame_of(v);
    const glm::dvec3 pad = depth * glm::abs(f.n);
    f.lo = f.hi = v[0];
    for (const glm::dvec3& p : v) {
        f.lo = glm::min(f.lo, p - pad);
        f.hi = glm::max(f.hi, p + pad);
    }
    return f;
}

bool facet_contains(const FacetPolygon& f, double depth, const glm::dvec3& p) {
    if (glm::any(glm::lessThan(p, f.lo)) || glm::any(glm::greaterThan(p, f.hi))) return false;
    const glm::dvec3 d = p - f.origin;
    if (!(std::abs(glm::dot(d, f.n)) <= depth)) return false;
    const glm::dvec2 q(glm::dot(d, f.e1), glm::dot(d, f.e2));
    // Even-odd crossings of the ray from q along +u (POV-Ray's prism tests the same way).
    bool in = false;
    const std::size_t n = f.points.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const glm::dvec2 &a = f.points[i], &b = f.points[j];
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

std::string facets_parent_error(const ObjectDesc& o, const Registry& reg, const std::string& ptr) {
    if (o.facets.empty()) return "";
    const PluginInfo* info = reg.find_info(PluginKind::Shape, o.shape.type);
    if (info && has(info->instance_needs(o.shape.params), Need::VertexShading))
        return ptr +
               "/facets: a Gouraud-shaded mesh interpolates its vertices' intensities, "
               "and a facet needs the model at the hit point; use \"shading\": \"phong\" "
               "or \"flat\"";
    return "";
}

FacetLookup::FacetLookup(const std::vector<FacetSet>& sets) {
    for (const FacetSet& s : sets)
        for (const std::vector<glm::dvec3>& v : s.polygons)
            m_polygons.push_back({facet_polygon(v, s.depth), s.depth, s.material});
}

int FacetLookup::material_at(const glm::dvec3& p, int parent) const {
    for (const Entry& e : m_polygons)
        if (facet_contains(e.polygon, e.depth, p)) return e.material;
    return parent;
}

}  // namespace specula
