// SPDX-License-Identifier: Apache-2.0
// Ray casting for the scene's shapes: Embree for spheres and boxes, an analytic test for planes
// (Embree cannot bound an infinite primitive). Queries are thread-safe after construction.
#pragma once

#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "materials/scene.h"

namespace specula {

struct Hit {
    float t = 0;
    int object = -1;     // index into Scene::objects
    glm::vec3 Ng{0.0f};  // unit geometric normal (outward)
};

/// The smallest hit distance of any camera, reflected or transmitted ray: POV-Ray's
/// MIN_ISECT_DEPTH (POVRAY.md 0).
inline constexpr float kMinHitDistance = 1e-4f;
/// Shadow blockers closer than this to either end of a shadow ray are ignored, as POV-Ray's
/// SHADOW_TOLERANCE (POVRAY.md 4): it keeps a surface from shadowing itself.
inline constexpr float kShadowTolerance = 1e-3f;

class Geometry {
  public:
    explicit Geometry(const Scene& scene);
    ~Geometry();
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;

    /// Nearest hit in (tmin, tmax); false when none.
    bool intersect(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax, Hit& hit) const;
    /// Any hit in (tmin, tmax).
    bool occluded(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const;

  private:
    struct PlaneF {
        glm::vec3 n;
        float offset;
        int object;
    };
    struct PrimRef {
        int object;
    };
    RTCDevice m_device = nullptr;
    RTCScene m_scene = nullptr;
    unsigned m_sphere_geom = RTC_INVALID_GEOMETRY_ID, m_box_geom = RTC_INVALID_GEOMETRY_ID;
    std::vector<int> m_sphere_objects, m_box_objects;  // primID -> object (boxes: primID / 12)
    std::vector<glm::vec3> m_sphere_centers;
    std::vector<float> m_sphere_radii;
    std::vector<PlaneF> m_planes;
};

}  // namespace specula
