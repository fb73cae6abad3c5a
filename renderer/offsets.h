// SPDX-License-Identifier: Apache-2.0
// Where a ray leaving a surface starts and which of its hits it ignores, at every scale
// (docs/precision.md, "Geometric robustness"). Two bounds meet here:
// - POV-Ray's fixed tolerances, with which the suite is compared: camera, reflected and
//   refracted rays ignore hits nearer than 1e-4, shadow rays blockers within 1e-3 of either
//   end (docs/povray-semantics.md 0, 4). They presume a scene of about unit size, so a scene whose extent
//   from the camera S is below 1 gets them times S, as if it were scaled up to unit size;
//   every scene with S >= 1 keeps them exactly.
// - float's error: a hit point lies within P_error = kHitError (|o| + t + s) of its surface
//   (o and t the ray's origin and distance, s the object's Geometry::error_scale). A ray that
//   leaves P at cosine c to the surface can meet that surface again up to P_error / c away.
//   Where that passes the tolerance, the ray ignores hits that near, while that stays within a
//   few tolerances (the ray itself is POV-Ray's, so a scene renders as POV-Ray's wherever
//   nothing lies that close); beyond, it starts P_error off the surface on the side it goes
//   to, where no surface through P is in its way at any angle. The far end of a shadow ray
//   keeps its own error away likewise.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "renderer/geometry.h"

namespace specula {

/// A hit point's float error along its normal per unit of |o| + t + error scale: 16 float
/// epsilons, 3.6 times the worst measured on spheres, planes and boxes at every scale
/// (tests/precision/geometry_test.cpp, Geometry.HitErrorIsWithinItsBound).
inline constexpr float kHitError = 1e-6f;

/// The bound on how far o + t d (d unit, t >= 0) on an object of error scale `s` lies from
/// that object's surface.
inline float hit_error(const glm::vec3& o, float t, float s) {
    const float om = std::max(std::abs(o.x), std::max(std::abs(o.y), std::abs(o.z)));
    return kHitError * (om + t + s);
}

/// How far beyond its tolerance a ray may skip hits rather than leave the surface
/// (RayTolerances::leave).
inline constexpr float kSkipReach = 16.0f;

/// Where a ray starts and the nearest hit it takes.
struct Departure {
    glm::vec3 o;
    float tmin;
};

/// The tolerances of one render, computed once from the scene (PreparedScene,
/// renderer/prepared_scene.h) and used by every ray that leaves the camera or a surface.
struct RayTolerances {
    float hit = kMinHitDistance;      // camera, reflected and refracted rays: tmin
    float shadow = kShadowTolerance;  // shadow rays: ignored at both ends

    /// POV-Ray's, times min(1, S) for a scene of extent S (scene_extent); S is floored at
    /// 1e-15, the loader's smallest length.
    static RayTolerances for_extent(double S) {
        const float f = float(std::clamp(S, 1e-15, 1.0));
        return {kMinHitDistance * f, kShadowTolerance * f};
    }

    /// How a ray from surface point P (unit outward geometric normal Ng, error bound err)
    /// along `dir` leaves, when POV-Ray's ray would ignore hits nearer than `tol`. Its own
    /// surface can meet it again up to s = err / |Ng.dir| away, so:
    /// - s < tol: POV-Ray's ray;
    /// - out of the solid, s < kSkipReach tol: the same ray, ignoring hits nearer than s;
    /// - a scene within POV-Ray's scale (err < tol / kSkipReach): the same ray, ignoring hits
    ///   nearer than kSkipReach tol out of the solid (only a ray within 1/kSkipReach^2 rad of
    ///   its surface can meet it again beyond that), and nearer than tol into it, where the
    ///   nearest hit beyond may be the solid's real far side (the short chord of a grazing
    ///   ray, which POV-Ray finds and a longer skip would lose);
    /// - else it starts err off the surface, on the side `dir` goes to, where no surface
    ///   through P can be in its way at any angle.
    /// All but the last leave the ray exactly as POV-Ray casts it, so that a scene renders as
    /// POV-Ray's wherever nothing real lies that near; the last changes the ray where float's
    /// error comes too close to the tolerance for anything else to hold (docs/precision.md).
    static Departure leave(const glm::vec3& P, const glm::vec3& Ng, float err, const glm::vec3& dir,
                           float tol) {
        const float c = glm::dot(Ng, dir), ac = std::abs(c);
        if (err < ac * tol) return {P, tol};
        const bool within_scale = kSkipReach * err < tol;
        if (c > 0.0f) {
            if (err < ac * (kSkipReach * tol)) return {P, err / ac};
            if (within_scale) return {P, kSkipReach * tol};
        } else if (within_scale) {
            return {P, tol};
        }
        return {P + std::copysign(err, c) * Ng, tol};
    }

    /// The far end (tmax) of a shadow ray of length `distance` (+inf for a directional
    /// light) from an origin of error bound `err`: `shadow` short of the light, or, where the
    /// end's own float error is larger, that error.
    float shadow_end(float distance, float err) const {
        // The smaller is the first exactly when err + kHitError distance <= shadow.
        return std::min(distance - shadow, distance * (1.0f - kHitError) - err);
    }
};

/// The scene's extent from the camera, in render space (`local`, the camera at the origin):
/// the farthest of its lights' points and its shapes' reach (Geometry::extent).
double scene_extent(const Scene& local, const Geometry& geo, const Registry& reg);

}  // namespace specula
