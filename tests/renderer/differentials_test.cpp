// SPDX-License-Identifier: Apache-2.0
// Ray differentials against finite differences of the exact rays: the camera's, transfer to a
// plane (where the footprint is exactly linear), and reflection and refraction at a sphere,
// whose normal changes across the footprint. Each derivative is compared with a central
// difference of rays traced in double a small fraction of a pixel apart.
#include "renderer/differentials.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/model/camera.h"
#include "materials/model/registry.h"
#include "materials/model/scene.h"
#include "renderer/optics.h"

namespace specula {
namespace {

constexpr int kW = 64, kH = 48;

CameraFrame frame() {
    return camera_frame(looking_at({0.3, 1.2, 6}, {0, 0.2, 0}, 50), kW, kH);
}

glm::dvec3 dir(double px, double py) {
    return glm::normalize(camera_ray(frame(), px, py, kW, kH));
}

void expect_close(const glm::vec3& got, const glm::dvec3& want, double rel) {
    const double scale = std::max(glm::length(want), 1e-6);
    EXPECT_LT(glm::length(glm::dvec3(got) - want) / scale, rel)
        << "got (" << got.x << ", " << got.y << ", " << got.z << ") want (" << want.x << ", "
        << want.y << ", " << want.z << ")";
}

TEST(RayDifferentials, CameraMatchesFiniteDifferences) {
    const CameraFrame f = frame();
    const double px = 40.3, py = 11.7, h = 1e-3;
    const glm::dvec3 d = camera_ray(f, px, py, kW, kH);
    const RayDifferential rd =
        camera_differential(glm::vec3(d), glm::vec3(f.right), glm::vec3(f.up), kW, kH);
    expect_close(rd.dDdx, (dir(px + h, py) - dir(px - h, py)) / (2 * h), 1e-4);
    expect_close(rd.dDdy, (dir(px, py + h) - dir(px, py - h)) / (2 * h), 1e-4);
    EXPECT_EQ(rd.dOdx, glm::vec3(0.0f));
}

// y = 0 seen by the camera: P(px) = O + (O_y / -D_y) D; with `right` horizontal, the x step
// moves P linearly, so the differential equals a whole pixel's difference.
TEST(RayDifferentials, TransferToAPlaneIsTheFootprint) {
    const CameraFrame f = frame();
    const auto floor_hit = [&](double px, double py) {
        const glm::dvec3 D = dir(px, py);
        return f.origin + (-f.origin.y / D.y) * D;
    };
    const double px = 20.5, py = 40.5;
    const glm::dvec3 D = dir(px, py);
    const double t = -f.origin.y / D.y;
    const RayDifferential rd = camera_differential(glm::vec3(camera_ray(f, px, py, kW, kH)),
                                                   glm::vec3(f.right), glm::vec3(f.up), kW, kH);
    const glm::vec3 N(0, 1, 0);
    expect_close(transfer(rd.dOdx, rd.dDdx, glm::vec3(D), float(t), N),
                 (floor_hit(px + 1e-3, py) - floor_hit(px - 1e-3, py)) / 2e-3, 1e-4);
    expect_close(transfer(rd.dOdy, rd.dDdy, glm::vec3(D), float(t), N),
                 (floor_hit(px, py + 1e-3) - floor_hit(px, py - 1e-3)) / 2e-3, 1e-4);
}

// The exact reflected or refracted ray of pixel (px, py) at a sphere, in double.
struct Bent {
    glm::dvec3 P, R;
};
constexpr glm::dvec3 kCentre(0.2, 0.3, 0);
constexpr double kRadius = 1.1;

Bent at_sphere(double px, double py, bool refract, double eta) {
    const CameraFrame f = frame();
    const glm::dvec3 D = dir(px, py);
    const glm::dvec3 oc = f.origin - kCentre;
    const double b = glm::dot(oc, D), c = glm::dot(oc, oc) - kRadius * kRadius;
    const double t = -b - std::sqrt(b * b - c);
    const glm::dvec3 P = f.origin + t * D;
    const glm::dvec3 N = (P - kCentre) / kRadius;
    if (!refract) return {P, D - 2 * glm::dot(D, N) * N};
    const double n = -glm::dot(D, N), k = 1 + eta * eta * (n * n - 1);
    return {P, eta * D + (eta * n - std::sqrt(k)) * N};
}

void check_bent(bool refract) {
    const double eta = 1 / 1.5, px = 33.2, py = 20.6, h = 1e-4;
    const CameraFrame f = frame();
    const glm::dvec3 D = dir(px, py);
    const Bent here = at_sphere(px, py, refract, eta);
    const RayDifferential rd = camera_differential(glm::vec3(camera_ray(f, px, py, kW, kH)),
                                                   glm::vec3(f.right), glm::vec3(f.up), kW, kH);
    const glm::vec3 N(glm::normalize(here.P - kCentre));
    const float t = float(glm::length(here.P - f.origin));
    const glm::vec3 dPdx = transfer(rd.dOdx, rd.dDdx, glm::vec3(D), t, N);
    // The sphere's normal (P - C) / r changes by dP / r: what SphereShape::normal_derivative gives.
    const glm::vec3 dR =
        refract ? refract_differential(glm::vec3(D), N, float(eta), rd.dDdx, dPdx / float(kRadius))
                : reflect_differential(glm::vec3(D), N, rd.dDdx, dPdx / float(kRadius));
    const Bent plus = at_sphere(px + h, py, refract, eta),
               minus = at_sphere(px - h, py, refract, eta);
    expect_close(dPdx, (plus.P - minus.P) / (2 * h), 1e-3);
    expect_close(dR, (plus.R - minus.R) / (2 * h), 1e-3);
}

TEST(RayDifferentials, ReflectionOffACurvedMirror) {
    check_bent(false);
}

TEST(RayDifferentials, RefractionIntoAGlassSphere) {
    check_bent(true);
}

// An ellipsoid's normal derivative, from the shape itself, against its normals at two nearby
// surface points.
TEST(RayDifferentials, EllipsoidNormalDerivativeMatchesNearbyNormals) {
    const ShapePlugin* p = Registry::global().find<ShapePlugin>("sphere");
    ASSERT_NE(p, nullptr);
    const Transform place(Placement().scale({1.5, 0.7, 1}).rotate({10, 30, 0}).steps());
    const auto s = p->create(validate_params(p->info().schema, {}, "test: "), place, RenderFrame{});
    // Surface points as the placed images of unit-sphere points.
    const auto surface = [&](double a, double b) {
        return place.point({std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)});
    };
    const auto normal = [&](const glm::dvec3& P) {
        SurfaceInteraction si{};
        si.P = glm::vec3(P);
        const glm::vec3 o = si.P + glm::vec3(place.normal(place.inverse_point(P)));
        s->decode({o, glm::normalize(si.P - o), 1.0f, 0, {}, {}}, si, Fill{});
        return glm::dvec3(si.Ng);
    };
    const double a = 0.4, b = 0.3, h = 1e-4;
    const glm::dvec3 P = surface(a, b), dP = (surface(a + h, b) - surface(a - h, b)) / (2 * h);
    SurfaceInteraction si{};
    si.P = glm::vec3(P);
    const glm::vec3 dN = s->normal_derivative(si, glm::vec3(dP));
    expect_close(dN, (normal(surface(a + h, b)) - normal(surface(a - h, b))) / (2 * h), 2e-2);
}

}  // namespace
}  // namespace specula
