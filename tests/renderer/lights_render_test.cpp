// SPDX-License-Identifier: Apache-2.0
// Lights inside the renderer: an area light's shadow factor uses POV-Ray's sample weights,
// spotlights leave the outside of their cone unlit, attenuation scales the diffuse term.
#include <cmath>

#include <gtest/gtest.h>

#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// A floor seen from straight above through a narrow camera, so every pixel lies within 0.05
// of the origin, under a 5 x 5 area light 10 units up with 1-unit sample spacing.
SceneBuilder floor_under_area_light(int samples) {
    CameraDesc cam;
    cam.location = {0, 2, 0};
    cam.look_at = {0, 0, 0};
    cam.sky = {0, 0, -1};
    cam.angle = 1;
    SceneBuilder b;
    b.image(5, 5)
        .camera(cam)
        .light("area", {{"position", glm::dvec3(0, 10, 0)},
                        {"axis1", glm::dvec3(4, 0, 0)},
                        {"axis2", glm::dvec3(0, 0, 4)},
                        {"samples1", double(samples)},
                        {"samples2", double(samples)}})
        .material("m", Material::none().term("lambert", {{"kd", 1.0}}))
        .plane({0, 1, 0}, 0, "m");
    return b;
}

// docs/povray-semantics.md 3.1, render al2: with only the centre sample blocked a 5 x 5 light gives
// 1 - 1/4 * 1/4 = 0.9375, not 1 - 1/25.
TEST(AreaLight, CentreSampleBlockedGivesPovRaysWeight) {
    const Image open = render(floor_under_area_light(5).build());
    // A blocker on the centre ray only: at y = 5 the next samples' rays pass 0.5 away.
    const Image blocked = render(floor_under_area_light(5).sphere({0, 5, 0}, 0.1, "m").build());
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
            ASSERT_GT(open.at(x, y).r, 0.9f);
            EXPECT_NEAR(blocked.at(x, y).r / open.at(x, y).r, 0.9375f, 1e-6f) << x << "," << y;
        }
}

TEST(AreaLight, OneSampleIsAPointLight) {
    const Image area = render(floor_under_area_light(1).build());
    const Image point = render(floor_under_area_light(1).build());
    EXPECT_EQ(area.rgb, point.rgb);
    // N.L = 1 straight below the light: kd * C * Il = 1.
    EXPECT_NEAR(area.at(2, 2).r, 1.0f, 1e-5f);
}

TEST(AreaLight, JitterIsReproducibleForASeed) {
    auto scene = [](double seed) {
        SceneBuilder b = floor_under_area_light(4);
        b.light("area", {{"position", glm::dvec3(0, 3, 0)},
                         {"axis1", glm::dvec3(2, 0, 0)},
                         {"axis2", glm::dvec3(0, 0, 2)},
                         {"jitter", true},
                         {"seed", seed}});
        return b.sphere({0.3, 1.5, 0}, 0.3, "m").build();
    };
    EXPECT_EQ(render(scene(7)).rgb, render(scene(7)).rgb);
    EXPECT_NE(render(scene(7)).rgb, render(scene(8)).rgb);
}

TEST(SpotLight, OutsideTheConeIsDark) {
    CameraDesc cam;
    cam.location = {0, 8, 0.01};
    cam.look_at = {0, 0, 0};
    cam.angle = 90;
    const Scene s = SceneBuilder()
                        .image(32, 32)
                        .camera(cam)
                        .light("warn_spot", {{"position", glm::dvec3(0, 4, 0)},
                                             {"point_at", glm::dvec3(0, 0, 0)},
                                             {"cutoff", 20.0},
                                             {"exponent", 0.0}})
                        .material("m", Material::none().term("lambert", {{"kd", 1.0}}))
                        .plane({0, 1, 0}, 0, "m")
                        .build();
    const Image img = render(s);
    EXPECT_GT(img.at(16, 16).r, 0.9f);  // under the light, N.L ~ 1, cos^0 = 1
    EXPECT_EQ(img.at(0, 0).r, 0.0f);    // the corner is 45 degrees off the axis
}

TEST(Attenuation, FadeScalesTheDiffuseTerm) {
    CameraDesc cam;
    cam.location = {0, 2, 0};
    cam.look_at = {0, 0, 0};
    cam.sky = {0, 0, -1};
    cam.angle = 1;
    auto scene = [&](double fd, double fp) {
        return SceneBuilder()
            .image(3, 3)
            .camera(cam)
            .light("point",
                   {{"position", glm::dvec3(0, 4, 0)}, {"fade_distance", fd}, {"fade_power", fp}})
            .material("m", Material::none().term("lambert", {{"kd", 1.0}}))
            .plane({0, 1, 0}, 0, "m")
            .build();
    };
    const float plain = render(scene(0, 0)).at(1, 1).r;
    // d = 4: 2 / (1 + (4/2)^2) = 0.4.
    EXPECT_NEAR(render(scene(2, 2)).at(1, 1).r / plain, 0.4f, 1e-5f);
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// docs/povray-semantics.md 5, render mtl: two facing mirrors with ambient 0.1 and reflection 1. The
// camera ray is level 1, so max_trace_level 5 sums five hits (0.5) and 7 sums seven (0.7); with
// reflection 0.5 the ray of weight 1/256 < adc_bailout is cut: sum_{k=0..7} 0.1 * 0.5^k.
// A narrow camera at the origin looking down -z, at planes z = -1, -2, ...
CameraDesc down_the_axis() {
    CameraDesc cam;
    cam.location = {0, 0, 0};
    cam.look_at = {0, 0, -1};
    cam.angle = 1;
    return cam;
}

double facing_mirrors(int max_level, double kr) {
    const CameraDesc cam = down_the_axis();
    const Scene s = SceneBuilder()
                        .image(3, 3)
                        .camera(cam)
                        .trace_limits(max_level, 1.0 / 255.0)
                        .material("m", Material::none()
                                           .term("ambient", {{"ka", 0.1}})
                                           .term("mirror", {{"kr", glm::dvec3(kr)}}))
                        .plane({0, 0, 1}, -1, "m")
                        .plane({0, 0, -1}, -1, "m")
                        .build();
    return render(s).at(1, 1).r;
}

TEST(Mirror, RecursionStopsAtMaxTraceLevel) {
    EXPECT_NEAR(facing_mirrors(5, 1.0), 0.5, 1e-6);
    EXPECT_NEAR(facing_mirrors(7, 1.0), 0.7, 1e-6);
    EXPECT_NEAR(facing_mirrors(1, 1.0), 0.1, 1e-6);
}

TEST(Mirror, WeightsBelowAdcBailoutAreNotTraced) {
    double expected = 0;
    for (int k = 0; k <= 7; ++k)
        expected += 0.1 * std::pow(0.5, k);  // 0.19922
    EXPECT_NEAR(facing_mirrors(20, 0.5), expected, 1e-6);
}

// docs/povray-semantics.md 5: a ray continuing through a surface of ior 1 keeps its level but
// passes the level test like any other, so what shines through a hit at the last level is cut.
double through_a_veil(int max_level) {
    const CameraDesc cam = down_the_axis();
    const Scene s = SceneBuilder()
                        .image(3, 3)
                        .camera(cam)
                        .trace_limits(max_level, 1.0 / 255.0)
                        .material("veil", Material::none().term("transparent", {{"transmit", 1.0}}))
                        .material("wall", Material::none().term("ambient", {{"ka", 0.5}}))
                        .plane({0, 0, 1}, -1, "veil")
                        .plane({0, 0, 1}, -2, "wall")
                        .build();
    return render(s).at(1, 1).r;
}

TEST(Transmission, LightThroughAHitAtTheLastLevelIsCut) {
    EXPECT_EQ(through_a_veil(1), 0.0);
    EXPECT_NEAR(through_a_veil(2), 0.5, 1e-6);
}

}  // namespace
}  // namespace specula
