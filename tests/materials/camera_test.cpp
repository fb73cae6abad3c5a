// SPDX-License-Identifier: Apache-2.0
// camera_frame and camera_ray against POV-Ray 3.7's camera rules
// (docs/povray-semantics.md 1.1-1.2).
#include "materials/model/camera.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace specula {
namespace {

const double kPi = std::acos(-1.0);

void expect_vec(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol) << "x";
    EXPECT_NEAR(got.y, want.y, tol) << "y";
    EXPECT_NEAR(got.z, want.z, tol) << "z";
}

TEST(CameraFrame, DefaultsLookDownMinusZWithRightOfLengthWOverH) {
    const CameraDesc cam;  // at the origin, looking at (0,0,-1), sky +y, angle 60
    const CameraFrame f = camera_frame(cam, 64, 48);
    expect_vec(f.origin, {0, 0, 0});
    // right = W/H along x = 4/3; up = unit y.
    expect_vec(f.right, {4.0 / 3.0, 0, 0});
    expect_vec(f.up, {0, 1, 0});
    // |direction| = |right| / (2 tan(30 deg)) = (4/3) / (2 * 0.57735) = 1.154701
    expect_vec(f.direction, {0, 0, -(4.0 / 3.0) / (2 * std::tan(kPi / 6))});
    EXPECT_NEAR(glm::length(f.direction), 1.1547005383792515, 1e-12);
}

TEST(CameraFrame, DirectionLengthFollowsTheAngleAndRight) {
    CameraDesc cam;
    cam.angle = 90;  // tan(45 deg) = 1: |direction| = |right| / 2
    cam.right = glm::dvec3(3, 0, 0);
    const CameraFrame f = camera_frame(cam, 10, 10);
    EXPECT_NEAR(glm::length(f.direction), 1.5, 1e-12);
    EXPECT_NEAR(glm::length(f.right), 3.0, 1e-12);

    cam.angle = 40;
    cam.right.reset();
    const CameraFrame g = camera_frame(cam, 64, 48);
    // (4/3) / (2 tan 20 deg) = 1.3333 / 0.727940 = 1.831654
    EXPECT_NEAR(glm::length(g.direction), (4.0 / 3.0) / (2 * std::tan(20 * kPi / 180)), 1e-12);
}

TEST(CameraFrame, HorizontalFieldOfViewIsTheAngle) {
    CameraDesc cam;
    cam.angle = 50;
    const CameraFrame f = camera_frame(cam, 100, 50);
    // The left and right image edges (x0 = -0.5, 0.5) are angle/2 from the view axis.
    const glm::dvec3 edge = glm::normalize(camera_ray(f, 100, 25, 100, 50));
    EXPECT_NEAR(std::acos(glm::dot(edge, glm::dvec3(0, 0, -1))), 25 * kPi / 180, 1e-12);
}

TEST(CameraFrame, LookAtReorientsAndKeepsLengths) {
    CameraDesc cam;
    cam.location = {3, 0, 0};
    cam.look_at = {0, 0, 0};
    cam.up = glm::dvec3(0, 2, 0);
    const CameraFrame f = camera_frame(cam, 40, 20);
    const double dl = 2.0 / (2 * std::tan(kPi / 6));
    // Looking down -x with y up in a right-handed frame, +x of the image is -z of the world.
    expect_vec(f.direction, {-dl, 0, 0});
    expect_vec(f.right, {0, 0, -2});
    expect_vec(f.up, {0, 2, 0});
    EXPECT_NEAR(glm::dot(f.direction, f.right), 0, 1e-12);
    EXPECT_NEAR(glm::dot(f.direction, f.up), 0, 1e-12);
    EXPECT_NEAR(glm::dot(f.right, f.up), 0, 1e-12);
}

TEST(CameraFrame, ObliqueLookAtGivesAnOrthogonalFrame) {
    CameraDesc cam;
    cam.location = {1, 2, 5};
    cam.look_at = {-0.5, 0.25, 0};
    const CameraFrame f = camera_frame(cam, 64, 48);
    const glm::dvec3 D = glm::normalize(cam.look_at - cam.location);
    expect_vec(glm::normalize(f.direction), D);
    EXPECT_NEAR(glm::dot(f.right, f.up), 0, 1e-12);
    EXPECT_NEAR(glm::dot(f.right, f.direction), 0, 1e-12);
    EXPECT_NEAR(f.right.y, 0, 1e-12);  // sky = +y: the horizon stays level
    EXPECT_GT(f.up.y, 0);
    // Right-handed: right x up points back at the viewer, against the view direction.
    EXPECT_LT(glm::dot(glm::cross(f.right, f.up), D), 0);
}

TEST(CameraFrame, SkyIsTheUpOfThePicture) {
    CameraDesc cam;
    cam.sky = {1, 0, 0};  // camera rolled: world +x is up in the image
    const CameraFrame f = camera_frame(cam, 2, 1);
    // R = norm(D x sky) = (0,0,-1) x (1,0,0) = (0,-1,0); U = R x D = (1,0,0).
    expect_vec(f.up, {1, 0, 0});
    expect_vec(f.right, {0, -2, 0});
}

TEST(CameraRay, CentreOfAnOddImageLooksAtLookAt) {
    CameraDesc cam;
    cam.location = {1, 2, 5};
    cam.look_at = {-0.5, 0.25, 0};
    const CameraFrame f = camera_frame(cam, 65, 49);
    // Pixel (32, 24) is the middle one; its centre is at (32.5, 24.5).
    const glm::dvec3 d = glm::normalize(camera_ray(f, 32.5, 24.5, 65, 49));
    expect_vec(d, glm::normalize(cam.look_at - cam.location));
}

TEST(CameraRay, CentreOfAnEvenImageLooksAtLookAt) {
    CameraDesc cam;
    cam.location = {0, 0, 4};
    cam.look_at = {0, 0, 0};
    const CameraFrame f = camera_frame(cam, 64, 48);
    // The image centre is the corner shared by pixels (31,23) and (32,24).
    expect_vec(glm::normalize(camera_ray(f, 32, 24, 64, 48)), {0, 0, -1});
}

TEST(CameraRay, TopLeftPixelIsLeftAndUp) {
    const CameraFrame f = camera_frame(CameraDesc{}, 64, 48);
    const glm::dvec3 d = camera_ray(f, 0.5, 0.5, 64, 48);
    // x0 = 0.5/64 - 0.5 < 0, y0 = 0.5 - 0.5/48 > 0: the ray goes left (-x) and up (+y).
    const double x0 = 0.5 / 64 - 0.5, y0 = 0.5 - 0.5 / 48;
    expect_vec(d, f.direction + x0 * f.right + y0 * f.up);
    EXPECT_LT(d.x, 0);
    EXPECT_GT(d.y, 0);
    // The bottom-right pixel mirrors it.
    const glm::dvec3 e = camera_ray(f, 63.5, 47.5, 64, 48);
    EXPECT_NEAR(e.x, -d.x, 1e-12);
    EXPECT_NEAR(e.y, -d.y, 1e-12);
}

TEST(CameraFrame, NegativeRightFlipsTheImageAndSurvivesLookAt) {
    CameraDesc cam;
    cam.location = {0, 0, 4};
    cam.look_at = {0, 0, 0};
    cam.right = glm::dvec3(-4.0 / 3.0, 0, 0);
    const CameraFrame f = camera_frame(cam, 64, 48);
    // The handedness sign of the given right is kept after re-orientation
    // (docs/povray-semantics.md 1.1).
    expect_vec(f.right, {-4.0 / 3.0, 0, 0});
    const glm::dvec3 d = camera_ray(f, 0.5, 0.5, 64, 48);
    EXPECT_GT(d.x, 0);  // the left column now looks towards +x
    EXPECT_GT(d.y, 0);  // up is unchanged

    // The same holds when look_at turns the camera: right is the mirror of the default one.
    cam.location = {3, 0, 0};
    const CameraFrame g = camera_frame(cam, 64, 48);
    expect_vec(g.right, {0, 0, 4.0 / 3.0});
}

}  // namespace
}  // namespace specula
