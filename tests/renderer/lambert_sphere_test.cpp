// SPDX-License-Identifier: Apache-2.0
// The renderer's accuracy on a lit sphere against the closed form ka Ia C + kd C Il max(N.L, 0)
// evaluated in double for every pixel that lies wholly on the sphere.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/model/camera.h"
#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

constexpr int kW = 64, kH = 48;
const glm::dvec3 kCentre(0, 0, 0);
constexpr double kRadius = 1;
constexpr double kKa = 0.1, kKd = 0.7;
const glm::dvec3 kColour(0.9, 0.6, 0.3);
const glm::dvec3 kAmbient(1, 1, 1);
const glm::dvec3 kLightDir(-1, -1, -1);
const glm::dvec3 kLightColour(1, 1, 1);
// Not black, so that "equals the background" cannot pass by a shading bug that returns 0.
const glm::dvec3 kBackground(0.25, 0.5, 0.125);

Scene sphere_scene() {
    CameraDesc cam;
    cam.location = {0, 0, 4};
    cam.look_at = {0, 0, 0};
    cam.angle = 40;
    return SceneBuilder()
        .image(kW, kH)
        .camera(cam)
        .ambient_light(kAmbient)
        .background(kBackground)
        .directional_light(kLightDir, kLightColour, true)
        .material("m", Material::none()
                           .color(kColour)
                           .term("ambient", {{"ka", kKa}})
                           .term("lambert", {{"kd", kKd}}))
        .sphere(kCentre, kRadius, "m")
        .build();
}

// Distance along the ray o + t d (d unit) to the first sphere hit, or -1 for a miss.
double hit_sphere(const glm::dvec3& o, const glm::dvec3& d) {
    const glm::dvec3 oc = o - kCentre;
    const double b = glm::dot(oc, d);
    const double c = glm::dot(oc, oc) - kRadius * kRadius;
    const double disc = b * b - c;
    if (disc < 0) return -1;
    return -b - std::sqrt(disc);
}

struct Footprint {
    bool all_hit = true;   // all four corners and the centre hit the sphere
    bool all_miss = true;  // no ray through the pixel square can reach the sphere
};

Footprint footprint(const CameraFrame& f, int x, int y) {
    Footprint fp;
    const glm::dvec3 centre = glm::normalize(camera_ray(f, x + 0.5, y + 0.5, kW, kH));
    // The rays that hit a sphere form a circular cone, which is convex: if the four corners
    // hit, the whole pixel does.
    double corner_angle = 0;
    for (int c = 0; c < 4; ++c) {
        const glm::dvec3 d = glm::normalize(camera_ray(f, x + (c & 1), y + (c >> 1), kW, kH));
        fp.all_hit = fp.all_hit && hit_sphere(f.origin, d) > 0;
        corner_angle = std::max(corner_angle, std::acos(std::min(1.0, glm::dot(d, centre))));
    }
    fp.all_hit = fp.all_hit && hit_sphere(f.origin, centre) > 0;
    // A miss is certain when the angle between the centre ray and the direction to the sphere
    // exceeds the sphere's angular radius plus the farthest corner's angle (the angle to a
    // fixed direction is quasi-convex over the pixel square, so corners bound it).
    const glm::dvec3 to_centre = kCentre - f.origin;
    const double angular_radius = std::asin(kRadius / glm::length(to_centre));
    const double off_axis = std::acos(std::min(1.0, glm::dot(centre, glm::normalize(to_centre))));
    fp.all_miss = off_axis > angular_radius + corner_angle;
    return fp;
}

TEST(LambertSphere, MatchesTheClosedFormOnEveryPixelWhollyOnTheSphere) {
    const Scene scene = sphere_scene();
    RenderOptions opts;
    opts.spp = 1;
    const Image img = render(scene, opts);
    ASSERT_EQ(img.width, kW);
    ASSERT_EQ(img.height, kH);

    const CameraFrame f = camera_frame(scene.camera, kW, kH);
    const glm::dvec3 L = -glm::normalize(kLightDir);
    int on = 0, off = 0, lit = 0;
    double max_err = 0;
    int worst_x = -1, worst_y = -1;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Footprint fp = footprint(f, x, y);
            const glm::vec3 got = img.at(x, y);
            if (fp.all_miss) {
                ++off;
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(got[c], float(kBackground[c])) << "pixel " << x << "," << y;
            }
            if (!fp.all_hit) continue;
            ++on;
            const glm::dvec3 d = glm::normalize(camera_ray(f, x + 0.5, y + 0.5, kW, kH));
            const glm::dvec3 P = f.origin + hit_sphere(f.origin, d) * d;
            const glm::dvec3 N = (P - kCentre) / kRadius;
            const double nl = std::max(glm::dot(N, L), 0.0);
            if (nl > 0) ++lit;
            const glm::dvec3 want = kKa * kAmbient * kColour + kKd * kColour * kLightColour * nl;
            for (int c = 0; c < 3; ++c) {
                const double err = std::abs(double(got[c]) - want[c]);
                if (err > max_err) {
                    max_err = err;
                    worst_x = x;
                    worst_y = y;
                }
            }
        }
    // The sphere is about 45 pixels across: some 1500 pixels lie wholly on it, most of them
    // lit, and a crescent beyond the terminator.
    EXPECT_GE(on, 1000);
    EXPECT_GE(lit, 300);
    EXPECT_GE(on - lit, 100);
    EXPECT_GE(off, 1000);
    // Float shading lands about 2e-7 from the double closed form; an error in any factor
    // (kd off by 1e-4, a normal tilted by 1e-4) already exceeds 1e-5.
    EXPECT_LE(max_err, 1e-5) << "worst pixel " << worst_x << "," << worst_y;
}

}  // namespace
}  // namespace specula
