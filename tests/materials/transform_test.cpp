// SPDX-License-Identifier: Apache-2.0
// Placements: steps compose in the order written, rotations turn x then y then z by the
// right-hand rule, POV-Ray's matrix layout, normals by the inverse transpose, and the
// conversions to POV-Ray's frame (checked as maps of points, not as text).
#include "materials/model/transform.h"

#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "translator/conventions.h"

namespace specula {
namespace {

void expect_near(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(got[i], want[i], tol) << "component " << i;
}

Transform of(const Placement& p) {
    return Transform(p.steps());
}

TEST(Transform, StepsActInTheOrderWritten) {
    // Scale then rotate: (1, 0, 0) -> (2, 0, 0) -> (0, 2, 0). Rotate then scale: (0, 1, 0).
    const Transform sr = of(Placement().scale({2, 1, 1}).rotate({0, 0, 90}));
    const Transform rs = of(Placement().rotate({0, 0, 90}).scale({2, 1, 1}));
    expect_near(sr.point({1, 0, 0}), {0, 2, 0});
    expect_near(rs.point({1, 0, 0}), {0, 1, 0});
    // Translate last moves the result; first, it is rotated with the point.
    expect_near(of(Placement().rotate({0, 0, 90}).translate({1, 0, 0})).point({1, 0, 0}),
                {1, 1, 0});
    expect_near(of(Placement().translate({1, 0, 0}).rotate({0, 0, 90})).point({1, 0, 0}),
                {0, 2, 0});
}

TEST(Transform, RotationsAreRightHandedXThenYThenZ) {
    expect_near(of(Placement().rotate({90, 0, 0})).point({0, 1, 0}), {0, 0, 1});
    expect_near(of(Placement().rotate({0, 90, 0})).point({0, 0, 1}), {1, 0, 0});
    expect_near(of(Placement().rotate({0, 0, 90})).point({1, 0, 0}), {0, 1, 0});
    // x first: y -> z, then about y: z -> x.
    expect_near(of(Placement().rotate({90, 90, 0})).point({0, 1, 0}), {1, 0, 0});
}

TEST(Transform, MatrixUsesPovRaysRowLayout) {
    // Rows are the images of x, y, z, then the translation.
    const Transform m = of(Placement().matrix({1, 0, 0, 0.5, 1, 0, 0, 0, 1, 1, 2, 3}));
    expect_near(m.point({0, 1, 0}), {1.5, 3, 3});
    expect_near(m.point({1, 0, 0}), {2, 2, 3});
    expect_near(m.inverse_point(m.point({0.3, -0.7, 2})), {0.3, -0.7, 2});
}

TEST(Transform, NormalsFollowTheInverseTranspose) {
    // The plane x = y scaled by 2 along x is x = 2y, whose normal is (1, -2, 0) / sqrt 5.
    const Transform s = of(Placement().scale({2, 1, 1}));
    expect_near(s.normal(glm::normalize(glm::dvec3(1, -1, 0))),
                glm::normalize(glm::dvec3(1, -2, 0)));
}

TEST(Transform, SingularPlacementsAreRefused) {
    EXPECT_THROW(of(Placement().scale({1, 0, 1})), std::invalid_argument);
    EXPECT_THROW(of(Placement().matrix({1, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0})),
                 std::invalid_argument);
}

TEST(Transform, SimilaritiesKeepSpheresSpheres) {
    double s = 0;
    EXPECT_TRUE(
        of(Placement().rotate({10, 20, 30}).scale(3).translate({1, 2, 3})).is_similarity(&s));
    EXPECT_NEAR(s, 3, 1e-12);
    EXPECT_FALSE(of(Placement().scale({1, 2, 1})).is_similarity());
    EXPECT_FALSE(of(Placement().matrix({1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0})).is_similarity());
}

// The exported placement must map POV-Ray's mirrored points exactly as Specula maps its own:
// to_pov(M p) == M_pov(to_pov(p)), with M_pov read in POV-Ray's conventions (which, for
// rotate and matrix, are the same textbook formulas: docs/povray-mapping.md, `rotate`).
TEST(PovTransform, RotationAndMatrixConjugateByTheZMirror) {
    const glm::dvec3 p(0.3, -1.2, 2.5);
    for (const glm::dvec3 r : {glm::dvec3(30, 0, 0), glm::dvec3(0, 40, 0), glm::dvec3(0, 0, 50),
                               glm::dvec3(20, -35, 70)}) {
        TransformStep ours{TransformStep::Kind::Rotate, r};
        TransformStep pov{TransformStep::Kind::Rotate, pov_rotation(r)};
        expect_near(to_pov(glm::dvec3(step_matrix(ours) * glm::dvec4(p, 1))),
                    glm::dvec3(step_matrix(pov) * glm::dvec4(to_pov(p), 1)));
    }
    TransformStep m;
    m.kind = TransformStep::Kind::Matrix;
    m.m = {1, 0.2, -0.4, 0.6, 1, 0.2, 0.1, 0.3, 1, 2.3, 1.0, 0.5};
    TransformStep mp = m;
    mp.m = pov_matrix(m.m);
    expect_near(to_pov(glm::dvec3(step_matrix(m) * glm::dvec4(p, 1))),
                glm::dvec3(step_matrix(mp) * glm::dvec4(to_pov(p), 1)));
}

TEST(PovTransform, WritesEachStepInOrder) {
    EXPECT_EQ(pov_transform(
                  Placement().scale({2, 1, 1}).rotate({10, 20, 30}).translate({1, 2, 3}).steps()),
              " scale <2, 1, 1> rotate <-10, -20, 30> translate <1, 2, -3>");
    EXPECT_EQ(pov_transform({}), "");
}

}  // namespace
}  // namespace specula
