// SPDX-License-Identifier: Apache-2.0
// The environment maps' direction <-> coordinate functions (materials/mapping/environment_mapping.h)
// against POV-Ray's conventions (docs/povray-semantics.md 8, 9.1, warp cubic and the cubic
// pattern): each layout's inverse, the sphere's poles and seam, the cylinder's axis and the
// extremes of its height, the cube's faces, edges, corners and tie-breaking, and the cross
// layout's cells.
#include "materials/mapping/environment_mapping.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace specula {
namespace {

constexpr EnvironmentLayout kSphere = EnvironmentLayout::sphere;
constexpr EnvironmentLayout kCylinder = EnvironmentLayout::cylinder;
constexpr EnvironmentLayout kCube = EnvironmentLayout::cube;

glm::dvec3 random_direction(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

// Every layout: direction -> (s, t) -> direction is the identity, on 2000 random directions.
TEST(EnvironmentMapping, EachLayoutsInverseReturnsTheDirection) {
    std::mt19937 rng(7);
    for (EnvironmentLayout l : {kSphere, kCylinder, kCube})
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 d = random_direction(rng);
            const EnvironmentCoordinates c = environment_coordinates(l, d);
            ASSERT_TRUE(c.ok);
            const glm::dvec3 back = environment_direction(l, c.s, c.t);
            EXPECT_NEAR(glm::length(back - d), 0.0, 1e-12) << int(l) << " " << i;
        }
}

// And (s, t) -> direction -> (s, t) inside the images (the cube's six used cells).
TEST(EnvironmentMapping, CoordinatesSurviveTheRoundTrip) {
    for (EnvironmentLayout l : {kSphere, kCylinder})
        for (double s = 0.03; s < 1.0; s += 0.07)
            for (double t = 0.04; t < 1.0; t += 0.09) {
                const EnvironmentCoordinates c =
                    environment_coordinates(l, environment_direction(l, s, t));
                EXPECT_NEAR(c.s, s, 1e-12);
                EXPECT_NEAR(c.t, t, 1e-12);
            }
    for (int f = 0; f < 6; ++f)
        for (double fs = 0.05; fs < 1.0; fs += 0.1)
            for (double ft = 0.05; ft < 1.0; ft += 0.1) {
                const glm::dvec3 d = cube_face_direction(CubeFace(f), fs, ft);
                const EnvironmentCoordinates c = environment_coordinates(kCube, d);
                EXPECT_EQ(int(c.face), f);
                EXPECT_NEAR(c.fs, fs, 1e-12);
                EXPECT_NEAR(c.ft, ft, 1e-12);
            }
}

// docs/povray-semantics.md 8: +x is s = 0, POV-Ray's +z (Specula's -z) a quarter, -x a half;
// straight up is t = 1, the top row of the image.
TEST(EnvironmentMapping, SphereFollowsPovRaysSkySphere) {
    EXPECT_DOUBLE_EQ(environment_coordinates(kSphere, {1, 0, 0}).s, 0.0);
    EXPECT_DOUBLE_EQ(environment_coordinates(kSphere, {0, 0, -1}).s, 0.25);
    EXPECT_DOUBLE_EQ(environment_coordinates(kSphere, {-1, 0, 0}).s, 0.5);
    EXPECT_DOUBLE_EQ(environment_coordinates(kSphere, {0, 0, 1}).s, 0.75);
    EXPECT_DOUBLE_EQ(environment_coordinates(kSphere, {1, 0, 0}).t, 0.5);
}

// The poles: t = 1 (north) and 0 (south) with s = 0 whatever the approach; the row next to
// them is reached from every longitude.
TEST(EnvironmentMapping, SpherePoles) {
    const EnvironmentCoordinates n = environment_coordinates(kSphere, {0, 1, 0});
    const EnvironmentCoordinates s = environment_coordinates(kSphere, {0, -1, 0});
    ASSERT_TRUE(n.ok && s.ok);
    EXPECT_EQ(n.s, 0.0);
    EXPECT_EQ(n.t, 1.0);
    EXPECT_EQ(s.s, 0.0);
    EXPECT_EQ(s.t, 0.0);
    for (double a = 0; a < 6.28; a += 0.5) {
        const EnvironmentCoordinates c =
            environment_coordinates(kSphere, {1e-9 * std::cos(a), 1, 1e-9 * std::sin(a)});
        EXPECT_NEAR(c.t, 1.0, 1e-9);
    }
    EXPECT_FALSE(environment_coordinates(kSphere, {0, 0, 0}).ok);
}

// The cylinder: the longitude is the sphere's; the height is t = (1 + y) / 2 of the unit
// direction, so the horizon is the image's middle and t is linear in y (equal area). Along
// the axis there is no longitude: the lookup has no answer (the renderer shows the background
// there, as POV-Ray's cylindrical image_map returns no colour); just off it, t is 0 or 1.
TEST(EnvironmentMapping, CylinderHeightAndCaps) {
    const EnvironmentCoordinates h = environment_coordinates(kCylinder, {0, 0, -1});
    EXPECT_DOUBLE_EQ(h.s, 0.25);
    EXPECT_DOUBLE_EQ(h.t, 0.5);
    const EnvironmentCoordinates up = environment_coordinates(kCylinder, {1, 1, 0});
    EXPECT_NEAR(up.t, (1.0 + std::sqrt(0.5)) / 2.0, 1e-15);
    EXPECT_FALSE(environment_coordinates(kCylinder, {0, 1, 0}).ok);
    EXPECT_FALSE(environment_coordinates(kCylinder, {0, -3, 0}).ok);
    EXPECT_NEAR(environment_coordinates(kCylinder, {1e-9, 1, 0}).t, 1.0, 1e-15);
    EXPECT_NEAR(environment_coordinates(kCylinder, {0, -1, 1e-9}).t, 0.0, 1e-15);
    EXPECT_FALSE(environment_coordinates(kCylinder, {0, 0, 0}).ok);
}

// Each face's centre lands in the middle of its cell of the cross, and the cells are
// POV-Ray's warp cubic layout: -x, +z', +x, -z' in the middle row, +y above +z', -y below.
TEST(EnvironmentMapping, CubeFacesAndCrossCells) {
    struct Want {
        glm::dvec3 d;
        CubeFace face;
        double s, t;
    };
    const Want want[] = {
        {{1, 0, 0}, CubeFace::px, 0.625, 0.5},        {{0, 1, 0}, CubeFace::py, 0.375, 5.0 / 6.0},
        {{0, 0, -1}, CubeFace::pz_pov, 0.375, 0.5},   {{-1, 0, 0}, CubeFace::nx, 0.125, 0.5},
        {{0, -1, 0}, CubeFace::ny, 0.375, 1.0 / 6.0}, {{0, 0, 1}, CubeFace::nz_pov, 0.875, 0.5}};
    for (const Want& w : want) {
        const EnvironmentCoordinates c = environment_coordinates(kCube, w.d);
        EXPECT_EQ(c.face, w.face);
        EXPECT_NEAR(c.s, w.s, 1e-15);
        EXPECT_NEAR(c.t, w.t, 1e-15);
        EXPECT_NEAR(c.fs, 0.5, 1e-15);
        EXPECT_NEAR(c.ft, 0.5, 1e-15);
    }
    // Seen from inside, the front face (-z) is not mirrored: +x is to the right (fs grows),
    // +y up (ft grows); the +x face has -z on its left.
    EXPECT_GT(environment_coordinates(kCube, {0.3, 0, -1}).fs, 0.5);
    EXPECT_GT(environment_coordinates(kCube, {0, 0.3, -1}).ft, 0.5);
    EXPECT_LT(environment_coordinates(kCube, {1, 0, -0.3}).fs, 0.5);
    EXPECT_FALSE(environment_coordinates(kCube, {0, 0, 0}).ok);
    // The cross's six unused cells map to no direction.
    EXPECT_EQ(environment_direction(kCube, 0.1, 0.1), glm::dvec3(0.0));
    EXPECT_EQ(environment_direction(kCube, 0.9, 0.9), glm::dvec3(0.0));
}

// Edges and corners: a tie goes to the earlier face of +x, +y, +z', -x, -y, -z' (POV-Ray's
// chain of >= tests), and both faces meeting at an edge give the same direction for their
// shared border, so the map is continuous across every seam.
TEST(EnvironmentMapping, CubeSeamsAndTies) {
    EXPECT_EQ(environment_coordinates(kCube, {1, 1, 0}).face, CubeFace::px);
    EXPECT_EQ(environment_coordinates(kCube, {0, 1, -1}).face, CubeFace::py);
    EXPECT_EQ(environment_coordinates(kCube, {-1, 0, -1}).face, CubeFace::pz_pov);
    EXPECT_EQ(environment_coordinates(kCube, {-1, -1, 0}).face, CubeFace::nx);
    EXPECT_EQ(environment_coordinates(kCube, {0, -1, 1}).face, CubeFace::ny);
    EXPECT_EQ(environment_coordinates(kCube, {1, 1, -1}).face, CubeFace::px);
    EXPECT_EQ(environment_coordinates(kCube, {-1, -1, 1}).face, CubeFace::nx);
    // On an edge the tied direction sits on the border of its face (fs or ft 0 or 1).
    const EnvironmentCoordinates e = environment_coordinates(kCube, {1, 0, -1});
    EXPECT_EQ(e.face, CubeFace::px);
    EXPECT_DOUBLE_EQ(e.fs, 0.0);
    // Just either side of each of the twelve edges: the two faces' borders meet.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    for (int a = 0; a < 3; ++a)
        for (int sa : {-1, 1})
            for (int b = 0; b < 3; ++b)
                for (int sb : {-1, 1}) {
                    if (a == b) continue;
                    const int c = 3 - a - b;
                    glm::dvec3 d(0.0);
                    d[a] = sa;
                    d[b] = sb;
                    d[c] = u(rng);
                    glm::dvec3 in_a = d, in_b = d;
                    in_a[b] *= 1 - 1e-9;
                    in_b[a] *= 1 - 1e-9;
                    const EnvironmentCoordinates ca = environment_coordinates(kCube, in_a);
                    const EnvironmentCoordinates cb = environment_coordinates(kCube, in_b);
                    ASSERT_NE(ca.face, cb.face);
                    const glm::dvec3 da = cube_face_direction(ca.face, ca.fs, ca.ft);
                    const glm::dvec3 db = cube_face_direction(cb.face, cb.fs, cb.ft);
                    EXPECT_NEAR(glm::length(da - db), 0.0, 1e-8);
                }
}

}  // namespace
}  // namespace specula
