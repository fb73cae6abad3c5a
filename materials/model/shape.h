// SPDX-License-Identifier: Apache-2.0
// The native side of a shape plugin: how it enters the ray-intersection structure, how a hit
// on it is decoded into a SurfaceInteraction, its inside test and its bounds. Shapes know
// nothing of Embree: they describe themselves to a GeometrySink, which the renderer
// implements, so a new shape (a mesh) is one new file.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "materials/model/interaction.h"
#include "materials/model/transform.h"

namespace specula {

struct MeshData;         // materials/meshes/mesh.h
enum class MeshShading;  // materials/meshes/mesh.h

/// A shape that is a triangle mesh: its triangles (object space) and how they are shaded.
class MeshSurface {
  public:
    virtual ~MeshSurface() = default;
    virtual const MeshData& mesh() const = 0;
    virtual MeshShading shading() const = 0;
};

/// An axis-aligned box in render space; `infinite` for unbounded shapes (planes).
struct Aabb {
    glm::dvec3 lo{0.0}, hi{0.0};
    bool infinite = false;
};

/// A ball inside a shape's solid (Shape::solid_ball); `whole` when it is the solid itself.
struct SolidBall {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
    bool whole = false;
};

/// What the intersection structure takes. A shape calls exactly one of these in attach().
class GeometrySink {
  public:
    virtual ~GeometrySink() = default;
    /// Spheres as the structure's native primitive: centre (xyz) and radius (w).
    virtual void spheres(const std::vector<glm::vec4>& center_radius) = 0;
    /// A triangle mesh; Ng of a hit is then the triangle's (p1 - p0) x (p2 - p0).
    virtual void triangles(const std::vector<glm::vec3>& vertices,
                           const std::vector<glm::uvec3>& indices) = 0;
    /// `count` primitives that the shape intersects itself (Shape::intersect, Shape::bounds_of).
    virtual void user(unsigned count) = 0;
    /// An infinite plane n.P = d (no bounding box can hold it).
    virtual void plane(const glm::vec3& n, float d) = 0;
};

/// A hit as the intersection structure reports it, for Shape::decode.
struct RayHit {
    glm::vec3 o{0.0f}, d{0.0f};  // the ray, render space (d unit length)
    float t = 0.0f;
    unsigned prim = 0;
    glm::vec2 bary{0.0f};  // the structure's (u, v) on `prim`
    glm::vec3 Ng{0.0f};    // the structure's geometric normal, not normalised
};

/// What a decode fills beyond the geometric normal, as the render plan asks.
struct Fill {
    bool object_point = false;  // SurfaceInteraction::P_object
    bool uv = false;            // SurfaceInteraction::uv
    bool tangents = false;      // SurfaceInteraction::dpdu, dpdv (implies uv)
};

/// One placed shape. `to_render` maps object space to render space; it is applied to the
/// shape's own parameters (a sphere's centre and radius), as POV-Ray's object transforms.
class Shape {
  public:
    Shape(const Transform& to_render, const RenderFrame& frame)
        : m_to_render(to_render), m_frame(frame) {}
    virtual ~Shape() = default;

    virtual void attach(GeometrySink& sink) const = 0;
    /// Fills si.Ng (unit, outward) always, and what `fill` asks (and si.bary if it needs
    /// them); the caller has set si.P, si.object and si.prim. The object-space point (and the uv made from it) is computed in
    /// double from the ray, on the surface to double precision: patterns have faces (a
    /// checker's cell walls, POV-Ray's 1e-10 nudges) that the float hit point would straddle.
    virtual void decode(const RayHit& h, SurfaceInteraction& si, const Fill& fill) const = 0;
    /// How the unit outward normal si.Ng changes when the hit point moves by dP along the
    /// surface, for ray differentials through curved mirrors and lenses. 0 for flat faces.
    virtual glm::vec3 normal_derivative(const SurfaceInteraction& si, const glm::vec3& dP) const {
        return glm::vec3(0.0f);
    }
    /// Whether the render-space point p lies inside the solid (POV-Ray's Inside).
    virtual bool inside(const glm::dvec3& p) const = 0;
    /// Render-space bounds of the whole shape.
    virtual Aabb bounds() const = 0;
    /// A render-space ball inside the solid: a segment from outside the solid into the ball
    /// meets the shape's surface on the way, where its intersector finds it. What proves a
    /// shadow ray blocked without tracing it (Geometry::blocked_from); radius 0 when the
    /// shape has none (a mesh, an open surface).
    virtual SolidBall solid_ball() const { return {}; }
    /// Whether the solid is convex, so that a ray leaving its surface above the tangent plane
    /// never meets it again (Geometry::may_block_from).
    virtual bool convex() const { return false; }

    /// For shapes that attached user primitives: the nearest hit in (tmin, tmax) of primitive
    /// `prim`, setting t and the (unnormalised) Ng.
    virtual bool intersect(unsigned prim, const glm::vec3& o, const glm::vec3& d, float tmin,
                           float tmax, float& t, glm::vec3& Ng) const {
        return false;
    }
    virtual Aabb bounds_of(unsigned prim) const { return bounds(); }

    /// What the shape can do beyond being traced, asked once per render: a triangle mesh's
    /// triangles, for Gouraud's vertex shading and the scanline rasterizer; null for every
    /// other shape.
    virtual const MeshSurface* as_mesh() const { return nullptr; }

    const Transform& to_render() const { return m_to_render; }
    const RenderFrame& frame() const { return m_frame; }

  private:
    Transform m_to_render;
    RenderFrame m_frame;
};

}  // namespace specula
