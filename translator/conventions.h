// SPDX-License-Identifier: Apache-2.0
// Every convention conversion between Specula and POV-Ray 3.7, one named function each.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "materials/model/attenuation.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "materials/model/transform.h"

namespace specula {

/// Specula is right-handed (y up, camera along -z); POV-Ray is left-handed (y up, +z into the
/// screen). Mirroring z maps one onto the other for points and directions alike, and keeps
/// the picture unmirrored because the camera's right vector mirrors with the scene
/// (docs/povray-semantics.md 1.1; proved by the asymmetric-scene test).
glm::dvec3 to_pov(const glm::dvec3& v);

/// Specula's `rotate [a, b, c]` (x, then y, then z, right-hand rule in a right-handed frame)
/// as POV-Ray's `rotate <a', b', c'>`, which also turns x, then y, then z, with the same
/// textbook matrices in its left-handed frame (POV-Ray's Compute_Rotation_Transform). Mirroring
/// z conjugates each turn: about x and y the sense flips, about z it stays, so <-a, -b, c>.
glm::dvec3 pov_rotation(const glm::dvec3& degrees);

/// A Specula matrix step (POV-Ray's 12-number layout, rows acting on row vectors) as the
/// POV-Ray matrix of the same map in POV-Ray's frame: S M S with S = diag(1, 1, -1), i.e. the
/// entries that mix z with x or y change sign, and so does the z translation.
std::array<double, 12> pov_matrix(const std::array<double, 12>& m);

/// The other way, for import: a POV-Ray point or direction, `rotate` and `matrix` in Specula's
/// frame. Mirroring z is its own inverse, so each is the function above applied again.
glm::dvec3 from_pov(const glm::dvec3& v);
glm::dvec3 rotation_from_pov(const glm::dvec3& degrees);
std::array<double, 12> matrix_from_pov(const std::array<double, 12>& m);

/// `phong_size` -> Phong exponent, and `roughness` -> Blinn exponent (1/roughness), the
/// inverses of the two functions below.
double ns_from_phong_size(double phong_size);
double blinn_ns_from_roughness(double roughness);

/// The SDL of a placement, step by step in the order written (POV-Ray applies them in that
/// order): " scale <...> rotate <...> translate <...>"; "" for none.
std::string pov_transform(const std::vector<TransformStep>& steps);

/// Phong exponent -> `phong_size`: the same number. POV-Ray evaluates (R_view . L)^phong_size,
/// which equals (V . R_light)^ns (docs/povray-semantics.md 2.2).
double phong_size_from_ns(double ns);

/// Blinn exponent -> `roughness`: POV-Ray stores 1/roughness as the exponent of N.H
/// (docs/povray-semantics.md 2.2), so roughness = 1/ns.
double roughness_from_blinn_ns(double ns);

/// POV-Ray's light fade, plus a factor on the light colour, equal to an Attenuation.
struct PovFade {
    double distance = 0, power = 0;  // both 0: no fade keywords
    double color_scale = 1;
};

/// Expresses `a` with POV-Ray's 2/(1 + (d/fd)^fp): the fade form as is; the classic
/// 1/(a0 + ap d^p) with one power p in {1, 2} and a0 > 0 as fd = (a0/ap)^(1/p) and the colour
/// scaled by 1/(2 a0), since (1/(2 a0)) * 2/(1 + (d/fd)^p) = 1/(a0 + ap d^p); a constant
/// 1/a0 as a colour scale. Anything else (both a1 and a2, or a0 = 0 with a power term) has
/// no POV-Ray form, nor has a derived fade distance POV-Ray would ignore (<= kFadeEpsilon):
/// nullopt, and the translator refuses the scene.
std::optional<PovFade> pov_fade(const Attenuation& a);

/// A sphere that holds every finite object and the camera (planes are infinite and left out).
struct Bounds {
    glm::dvec3 center{0, 0, 0};
    double radius = 0;
};
Bounds finite_bounds(const Scene& scene, const Registry& reg = Registry::global());

/// Where a POV-Ray `parallel` light must sit: POV-Ray only looks for shadow blockers between
/// the lit point and the plane through `center` perpendicular to the light
/// (docs/povray-semantics.md 3), so `center` goes upstream of every finite object, by the bounds'
/// diameter plus a margin. Returned in Specula coordinates; `direction` is the direction the light
/// travels.
glm::dvec3 parallel_light_center(const Bounds& b, const glm::dvec3& direction);

/// Margin added beyond the scene bounds for parallel_light_center, in scene units.
inline constexpr double kParallelLightMargin = 1000.0;

}  // namespace specula
