// SPDX-License-Identifier: Apache-2.0
// Ray casting for the scene's shapes. Each object's shape describes itself through the
// GeometrySink (materials/shape.h); Embree holds the bounded ones, a short list the infinite
// planes. A decoder table indexed by Embree geometry ID leads from a hit back to its object,
// so no code here knows any particular shape. Queries are thread-safe after construction.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "materials/shape.h"

namespace specula {

/// A hit: what the shape's decode reads (the ray, t, primitive, barycentrics, the structure's
/// normal), filled in place so that nothing is copied per hit, and the object it belongs to.
struct Hit : RayHit {
    int object = -1;  // index into Scene::objects
};

/// The smallest hit distance of any camera, reflected or transmitted ray: POV-Ray's
/// MIN_ISECT_DEPTH (POVRAY.md 0).
inline constexpr float kMinHitDistance = 1e-4f;
/// Shadow blockers closer than this to either end of a shadow ray are ignored, as POV-Ray's
/// SHADOW_TOLERANCE (POVRAY.md 4): it keeps a surface from shadowing itself.
inline constexpr float kShadowTolerance = 1e-3f;

class Geometry {
  public:
    /// `shapes[i]` is object i's placed shape; they must outlive the Geometry.
    /// `source` names the scene file in the InputError of a shape the float kernels cannot
    /// intersect (triangles beyond 1e12 from the camera).
    explicit Geometry(const std::vector<const Shape*>& shapes, std::string source = "");
    ~Geometry();
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;

    /// Nearest hit in (tmin, tmax); false when none. Sets hit.o and hit.d to the ray.
    bool intersect(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax, Hit& hit) const;
    /// Any hit in (tmin, tmax).
    bool occluded(const glm::vec3& o, const glm::vec3& d, float tmin, float tmax) const;
    /// The shape of object `i`.
    const Shape& shape(int i) const { return *m_shapes[std::size_t(i)]; }

  private:
    friend class EmbreeSink;
    struct PlaneF {
        glm::vec3 n;
        float offset;
        int object;
    };
    RTCDevice m_device = nullptr;
    RTCScene m_scene = nullptr;
    std::vector<const Shape*> m_shapes;
    std::string m_source;
    std::vector<int> m_geom_object;  // Embree geometry ID -> object: the decoder table
    std::vector<PlaneF> m_planes;
};

}  // namespace specula
