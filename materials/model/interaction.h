// SPDX-License-Identifier: Apache-2.0
// The surface interaction: everything known about one ray-surface hit, filled by the shape
// that was hit as far as the render plan needs (RenderPlan: object_point, uv, tangents).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace specula {

/// The native renderer works in "render space": world space translated so that the camera
/// sits at the origin, which keeps float precise wherever the scene is (renderer/rebase.h).
/// `origin` is where render space's origin lies in world space.
struct RenderFrame {
    glm::dvec3 origin{0.0};
    glm::dvec3 world(const glm::vec3& p_render) const { return glm::dvec3(p_render) + origin; }
};

struct SurfaceInteraction {
    /// Hit point in render space (world minus RenderFrame::origin), float, the hot path's.
    glm::vec3 P{0.0f};
    /// Unit geometric normal, pointing out of the solid (as the shape defines it).
    glm::vec3 Ng{0.0f};
    /// How far P may lie from the true surface in float (renderer/offsets.h): the distance by
    /// which rays leaving P step off it where their own surface could otherwise meet them.
    float P_error = 0.0f;
    /// An interpolated normal (a Phong-shaded mesh's), not turned, or zero when the shape has
    /// none: the renderer then turns it to the viewer as POV-Ray turns a smooth triangle's.
    glm::vec3 Ns{0.0f};
    /// Unit shading normal, turned to face the viewer (docs/povray-semantics.md 2.1).
    glm::vec3 N{0.0f};
    /// Unit vector towards the viewer (minus the ray direction).
    glm::vec3 V{0.0f};
    /// The hit point in the object's own space, before its transformation, in double: solid
    /// patterns are evaluated here so that they move with the object (plan.object_point).
    glm::dvec3 P_object{0.0};
    /// Surface parameters and their derivatives in render space (plan.uv, plan.tangents).
    glm::vec2 uv{0.0f};
    glm::vec3 dpdu{0.0f}, dpdv{0.0f};
    /// The pixel's footprint: how the hit point moves per pixel step in x and y, from the
    /// ray differentials carried through every reflection and refraction (plan.derivatives).
    glm::vec3 dpdx{0.0f}, dpdy{0.0f};
    int object = -1;       // index into Scene::objects
    unsigned prim = 0;     // primitive within the object (a box's triangle, a mesh's face)
    glm::vec2 bary{0.0f};  // Embree's barycentrics of `prim`, for meshes
};

}  // namespace specula
