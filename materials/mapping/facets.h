// SPDX-License-Identifier: Apache-2.0
// Surface-detail polygons ("facets"), as the classic model describes them: small polygons laid
// on a parent surface (the squares of a checkerboard, a label on a box) that take no part in
// visibility. The parent is intersected alone; where its hit point lies on a facet, the
// facet's material shades the point instead of the parent's. The facets are planar polygons
// in the parent's object space, each claiming the parent's surface points that lie within
// `depth` of its plane and project inside it: exactly POV-Ray's `object` pattern over a thin
// prism, the form the export uses (translator/povray_writer.cpp), so both renderers choose
// the same material at every hit.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace specula {

struct FacetSet;  // materials/model/scene.h: one material and its polygons, as the scene holds them
struct ObjectDesc;  // materials/model/scene.h
class Registry;     // materials/model/registry.h

/// The most vertices one facet polygon may have (the simplicity check is quadratic in them).
inline constexpr int kMaxFacetVertices = 256;

/// One facet polygon in its own plane: the frame (origin, in-plane axes e1, e2, unit normal
/// n = e1 x e2, all in the parent's object space) and the vertices' (e1, e2) coordinates.
struct FacetPolygon {
    glm::dvec3 origin{0.0}, e1{1, 0, 0}, e2{0, 0, 1}, n{0, 1, 0};
    std::vector<glm::dvec2> points;  // in order, not closed (the last joins the first)
    glm::dvec3 lo{0.0}, hi{0.0};     // object-space bounds of the slab it claims
};

/// Why `vertices` cannot be a facet ("expected ..."), or "" when they can: at least 3 and at
/// most kMaxFacetVertices finite points, no two consecutive ones equal, of non-zero area,
/// planar (every vertex within 1e-6 of the polygon's size of its plane) and simple (no two
/// edges cross or touch but neighbours at their shared vertex).
std::string facet_polygon_error(const std::vector<glm::dvec3>& vertices);

/// The polygon's frame and plane coordinates; `vertices` must pass facet_polygon_error.
/// The normal follows the vertices' order by the right-hand rule (Newell's normal), the
/// origin is the first vertex and e1 the direction of the first edge.
FacetPolygon facet_polygon(const std::vector<glm::dvec3>& vertices, double depth);

/// Whether the object-space point p lies on the polygon's slab: within `depth` of its plane
/// and inside it by the even-odd rule (POV-Ray's prism, whose inside test is the same).
bool facet_contains(const FacetPolygon& f, double depth, const glm::dvec3& p);

/// Why an object cannot carry facets, or "": a Gouraud-shaded mesh interpolates vertex
/// intensities, where a facet needs the model at the hit point. `ptr` is the object's
/// JSON pointer, which the message starts with.
std::string facets_parent_error(const ObjectDesc& o, const Registry& reg, const std::string& ptr);

/// An object's facets ready for lookups: the first set in order whose polygons hold a point
/// gives its material (POV-Ray's nested object patterns test them in the same order).
class FacetLookup {
  public:
    FacetLookup() = default;
    explicit FacetLookup(const std::vector<FacetSet>& sets);

    bool empty() const { return m_polygons.empty(); }
    /// The material index at object-space point p, or `parent` when no facet holds it.
    int material_at(const glm::dvec3& p, int parent) const;

  private:
    struct Entry {
        FacetPolygon polygon;
        double depth;
        int material;
    };
    std::vector<Entry> m_polygons;  // every set's polygons, in the sets' order
};

}  // namespace specula
