// SPDX-License-Identifier: Apache-2.0
// The Specula -> POV-Ray convention conversions, each against its defining property.
#include "translator/conventions.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/params/builder.h"

namespace specula {
namespace {

TEST(ToPov, MirrorsZOnly) {
    EXPECT_EQ(to_pov({1, 2, 3}), glm::dvec3(1, 2, -3));
    EXPECT_EQ(to_pov({-1, -2, -3}), glm::dvec3(-1, -2, 3));
    // An involution: applying it twice is the identity.
    EXPECT_EQ(to_pov(to_pov({0.1, -7, 4.5})), glm::dvec3(0.1, -7, 4.5));
}

TEST(ToPov, FlipsHandedness) {
    // Mirroring one axis maps a right-handed basis onto a left-handed one (determinant -1),
    // which is what turns Specula's frame into POV-Ray's.
    const glm::dvec3 x = to_pov({1, 0, 0}), y = to_pov({0, 1, 0}), z = to_pov({0, 0, 1});
    EXPECT_LT(glm::dot(glm::cross(x, y), z), 0);
}

TEST(Conventions, RoughnessIsTheReciprocalOfTheBlinnExponent) {
    EXPECT_EQ(roughness_from_blinn_ns(40), 0.025);
    EXPECT_EQ(roughness_from_blinn_ns(20), 0.05);  // POV-Ray's default roughness
    EXPECT_EQ(roughness_from_blinn_ns(1), 1);
}

TEST(Conventions, PhongSizeIsThePhongExponent) {
    for (const double ns : {0.0, 1.0, 10.0, 40.0, 1000.0, 0.3})
        EXPECT_EQ(phong_size_from_ns(ns), ns);
}

Scene finite_scene() {
    CameraDesc cam;
    cam.location = {0, 2, 12};
    cam.look_at = {0, 0, 0};
    return SceneBuilder()
        .camera(cam)
        .material("m", Material::lambert())
        .sphere({3, 1, -2}, 1.5, "m")
        .sphere({-20, 0, 5}, 0.5, "m")
        .box({-1, -1, -1}, {2, 8, 0.5}, "m")
        .plane({0, 1, 0}, -1, "m")  // infinite: must not widen the bounds
        .build();
}

TEST(FiniteBounds, HoldsEveryFiniteObjectAndTheCamera) {
    const Scene s = finite_scene();
    const Bounds b = finite_bounds(s);
    const auto inside = [&](const glm::dvec3& p, double r) {
        return glm::length(p - b.center) + r <= b.radius * (1 + 1e-12);
    };
    EXPECT_TRUE(inside(s.camera.location, 0));
    EXPECT_TRUE(inside({3, 1, -2}, 1.5));
    EXPECT_TRUE(inside({-20, 0, 5}, 0.5));
    for (int c = 0; c < 8; ++c)
        EXPECT_TRUE(inside({c & 1 ? 2 : -1, c & 2 ? 8 : -1, c & 4 ? 0.5 : -1}, 0)) << c;
    // The plane is infinite and left out: the bounds stay finite and small.
    EXPECT_TRUE(std::isfinite(b.radius));
    EXPECT_LT(b.radius, 30);
}

TEST(ParallelLightCenter, LiesUpstreamOfEveryFiniteObject) {
    const Scene s = finite_scene();
    const Bounds b = finite_bounds(s);
    for (const glm::dvec3 dir : {glm::dvec3(-1, -1, -1), glm::dvec3(0, -3, 0), glm::dvec3(1, 0, 0),
                                 glm::dvec3(0.2, -1, 4)}) {
        SCOPED_TRACE(dir.x);
        const glm::dvec3 d = glm::normalize(dir);
        const glm::dvec3 c = parallel_light_center(b, dir);
        // Upstream of the whole bounding sphere, not merely of its centre.
        EXPECT_LT(glm::dot(c - b.center, d), -b.radius);
        // POV-Ray finds blockers only downstream of the plane through the centre, so every
        // point of every finite object must be strictly downstream of it
        // (docs/povray-semantics.md 3).
        const auto downstream = [&](const glm::dvec3& p) { return glm::dot(p - c, d); };
        EXPECT_GT(downstream({3, 1, -2}) - 1.5, 0);
        EXPECT_GT(downstream({-20, 0, 5}) - 0.5, 0);
        for (int k = 0; k < 8; ++k)
            EXPECT_GT(downstream({k & 1 ? 2 : -1, k & 2 ? 8 : -1, k & 4 ? 0.5 : -1}), 0);
        EXPECT_GT(downstream(s.camera.location), 0);
        // The margin is there, whatever the length of the given direction.
        EXPECT_NEAR(glm::dot(b.center - c, d), 2 * b.radius + kParallelLightMargin, 1e-9);
    }
}

}  // namespace
}  // namespace specula
