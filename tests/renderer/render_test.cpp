// SPDX-License-Identifier: Apache-2.0
// The renderer: determinism, hard shadows, box normals, the back-light rule, and the plan that
// skips stages (with its off switch giving the same pictures).
#include "renderer/render.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "imaging/error.h"
#include "materials/model/camera.h"
#include "materials/params/builder.h"
#include "renderer/plan.h"
#include "support/same_bits.h"

namespace specula {
namespace {

using testing::same_bits;

// A sphere resting above a floor under a point light straight above it.
SceneBuilder shadow_builder(bool shadows = true) {
    SceneBuilder b;
    // High enough that a pixel's footprint on the floor is small next to the umbra.
    b.image(64, 48)
        .camera(looking_at({0, 6, 10}, {0, 0, 0}))
        .ambient_light({1, 1, 1})
        .point_light({0, 10, 0}, {1, 1, 1}, shadows)
        .material("floor", Material::none()
                               .color({0.5, 0.5, 0.5})
                               .term("ambient", {{"ka", 0.2}})
                               .term("lambert", {{"kd", 0.6}}))
        .sphere({0, 2, 0}, 1, "floor")
        .plane({0, 1, 0}, 0, "floor");
    return b;
}

// Every stage in use: ambient, diffuse, both highlights, two lights of both kinds.
Scene busy_scene() {
    return SceneBuilder()
        .image(40, 30)
        .camera(looking_at({1, 2, 6}, {0, 0.5, 0}, 50))
        .background({0.05, 0.1, 0.2})
        .point_light({4, 6, 4}, {1, 0.9, 0.8})
        .directional_light({-1, -2, -0.5}, {0.3, 0.3, 0.4})
        .material("shiny", Material::phong().color({0.8, 0.2, 0.1}).ns(25))
        .material("satin", Material::blinn_phong().color({0.2, 0.4, 0.8}).ns(60))
        .sphere({0, 1, 0}, 1, "shiny")
        .box({1.2, 0, -1}, {2.2, 1, 0}, "satin")
        .plane({0, 1, 0}, 0, "satin")
        .build();
}

// The pixel whose square contains the image of world point P.
glm::ivec2 pixel_of(const CameraFrame& f, const glm::dvec3& P, int w, int h) {
    const glm::dvec3 v = P - f.origin;
    const double s = glm::dot(v, f.direction) / glm::dot(f.direction, f.direction);
    const double x0 = glm::dot(v, f.right) / (s * glm::dot(f.right, f.right));
    const double y0 = glm::dot(v, f.up) / (s * glm::dot(f.up, f.up));
    return {int(std::floor((x0 + 0.5) * w)), int(std::floor((0.5 - y0) * h))};
}

// Where the centre ray of pixel p meets the plane y = 0.
glm::dvec3 floor_hit(const CameraFrame& f, glm::ivec2 p, int w, int h) {
    const glm::dvec3 d = glm::normalize(camera_ray(f, p.x + 0.5, p.y + 0.5, w, h));
    return f.origin + (-f.origin.y / d.y) * d;
}

TEST(Render, IsDeterministic) {
    const Scene s = busy_scene();
    RenderOptions opts;
    opts.spp = 4;
    const Image a = render(s, opts), b = render(s, opts);
    EXPECT_TRUE(same_bits(a, b));
    opts.threads = 1;
    const Image one = render(s, opts);
    opts.threads = 2;
    const Image two = render(s, opts);
    EXPECT_TRUE(same_bits(one, two));
    EXPECT_TRUE(same_bits(a, one));
}

TEST(Render, SamplesAreSpreadInsideThePixel) {
    // One sample is the centre (POV-Ray's single ray); several never leave [0,1)^2.
    EXPECT_EQ(sample_position(0, 1, 123), glm::vec2(0.5f, 0.5f));
    for (int k = 0; k < 16; ++k) {
        const glm::vec2 p = sample_position(k, 16, 77);
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LT(p.x, 1.0f);
        EXPECT_GE(p.y, 0.0f);
        EXPECT_LT(p.y, 1.0f);
    }
}

// A seed picks another set of per-pixel offsets: seed 0 is the default's, another gives other
// samples (every one of them: no offset shared), and at 1 spp the pixel centre whatever the
// seed, so 1-spp images do not depend on it.
TEST(Render, SeedPicksIndependentSamplesAboveOneSpp) {
    for (std::uint32_t pixel : {0u, 77u, 2073599u}) {
        EXPECT_EQ(sample_position(0, 1, pixel, 9), glm::vec2(0.5f, 0.5f));
        for (int k = 0; k < 16; ++k) {
            EXPECT_EQ(sample_position(k, 16, pixel, 0), sample_position(k, 16, pixel));
            EXPECT_NE(sample_position(k, 16, pixel, 1), sample_position(k, 16, pixel));
            EXPECT_NE(sample_position(k, 16, pixel, 2), sample_position(k, 16, pixel, 1));
        }
    }
    const Scene s = busy_scene();
    RenderOptions opts;
    const Image centre = render(s, opts);
    opts.seed = 5;
    EXPECT_TRUE(same_bits(render(s, opts), centre));
    opts.spp = 4;
    const Image seeded = render(s, opts);
    opts.seed = 0;
    EXPECT_FALSE(same_bits(render(s, opts), seeded));
}

TEST(Render, HardShadowUnderTheSphere) {
    const Scene s = shadow_builder().build();
    const Image img = render(s);
    const CameraFrame f = camera_frame(s.camera, s.width, s.height);

    // Directly below the sphere: the light is blocked and only ambient is left,
    // 0.2 * 1 * 0.5 = 0.1. Unblocked it would be 0.1 + 0.6 * 0.5 * N.L, about 0.4.
    const glm::ivec2 below = pixel_of(f, {0, 0, 0}, s.width, s.height);
    const glm::dvec3 Pb = floor_hit(f, below, s.width, s.height);
    ASSERT_LT(glm::length(Pb), 0.5) << "the pixel must see the floor well inside the umbra";
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.at(below.x, below.y)[c], 0.1, 1e-7);

    // Far to the side the floor is lit: 0.1 + 0.6 * 0.5 * N.L with L towards (0, 10, 0).
    const glm::ivec2 far = pixel_of(f, {4, 0, 0}, s.width, s.height);
    const glm::dvec3 Pf = floor_hit(f, far, s.width, s.height);
    const glm::dvec3 L = glm::normalize(glm::dvec3(0, 10, 0) - Pf);
    // The segment from Pf to the light passes the sphere's centre farther than its radius.
    const glm::dvec3 to_c = glm::dvec3(0, 2, 0) - Pf;
    ASSERT_GT(glm::length(to_c - glm::dot(to_c, L) * L), 1.5);
    const double want = 0.1 + 0.6 * 0.5 * L.y;
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.at(far.x, far.y)[c], want, 1e-5);
}

TEST(Render, ShadowlessLightLightsTheFloorUnderTheSphere) {
    const Scene s = shadow_builder(false).build();
    const Image img = render(s);
    const CameraFrame f = camera_frame(s.camera, s.width, s.height);
    const glm::ivec2 below = pixel_of(f, {0, 0, 0}, s.width, s.height);
    const glm::dvec3 P = floor_hit(f, below, s.width, s.height);
    const double want = 0.1 + 0.6 * 0.5 * glm::normalize(glm::dvec3(0, 10, 0) - P).y;
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.at(below.x, below.y)[c], want, 1e-5);
}

TEST(Render, LightBehindTheSurfaceGivesNoHighlight) {
    // A light below the floor, seen from above: N.L < 0 skips the light entirely. Without
    // that rule the Phong term would see V.R = 0.7 here and add 0.5 * 0.7 (ns = 1).
    const Scene s = SceneBuilder()
                        .image(32, 24)
                        .camera(looking_at({0, 3, 6}, {0, 0, 0}))
                        .point_light({0, -1, -3}, {1, 1, 1}, false)
                        .material("m", Material::none()
                                           .color({0.5, 0.5, 0.5})
                                           .term("ambient", {{"ka", 0.2}})
                                           .term("phong", {{"ks", 0.5}, {"ns", 1.0}}))
                        .plane({0, 1, 0}, 0, "m")
                        .build();
    const Image img = render(s);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec3 v = img.at(x, y);
            if (v == glm::vec3(0.0f)) continue;  // the sky above the horizon
            ASSERT_NEAR(v.r, 0.1, 1e-7) << "pixel " << x << "," << y;
        }
    EXPECT_NEAR(img.at(16, 20).r, 0.1, 1e-7);  // the floor is in the picture
}

TEST(Render, BoxFaceNormals) {
    // A box lit along -x: its +x face is fully lit (N.L = 1), the others get ambient only.
    auto box_seen_from = [](const glm::dvec3& eye) {
        return SceneBuilder()
            .image(64, 48)
            .camera(looking_at(eye, {0, 0, 0}))
            .directional_light({-1, 0, 0}, {1, 1, 1})
            .material("m", Material::none()
                               .color({0.8, 0.6, 0.4})
                               .term("ambient", {{"ka", 0.1}})
                               .term("lambert", {{"kd", 0.7}}))
            .box({-1, -1, -1}, {1, 1, 1}, "m")
            .build();
    };
    const glm::dvec3 C(0.8, 0.6, 0.4);
    const Scene front = box_seen_from({4, 3, 5});  // sees the +x, +y and +z faces
    const Image img = render(front);
    const CameraFrame f = camera_frame(front.camera, 64, 48);
    auto value_at = [&](const Image& im, const CameraFrame& fr, const glm::dvec3& P) {
        const glm::ivec2 p = pixel_of(fr, P, 64, 48);
        return im.at(p.x, p.y);
    };
    const glm::vec3 px = value_at(img, f, {1, 0, 0});
    const glm::vec3 py = value_at(img, f, {0, 1, 0});
    const glm::vec3 pz = value_at(img, f, {0, 0, 1});
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(px[c], (0.1 + 0.7) * C[c], 1e-6) << "+x face";
        EXPECT_NEAR(py[c], 0.1 * C[c], 1e-6) << "+y face";
        EXPECT_NEAR(pz[c], 0.1 * C[c], 1e-6) << "+z face";
    }
    // From the other side the -x face faces away from the light.
    const Scene back = box_seen_from({-4, 3, 5});
    const glm::vec3 nx = value_at(render(back), camera_frame(back.camera, 64, 48), {-1, 0, 0});
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(nx[c], 0.1 * C[c], 1e-6) << "-x face";
}

TEST(RenderPlan, ShadowlessLightsNeedNoShadowRays) {
    const Scene s = shadow_builder(false).build();
    const RenderPlan plan = make_plan(s, Registry::global());
    EXPECT_TRUE(plan.ambient);
    EXPECT_TRUE(plan.direct);
    EXPECT_FALSE(plan.shadows);
    EXPECT_FALSE(has(plan.needs, Need::ShadowRays));
    RenderStats stats;
    const Image img = render(s, {}, &stats);
    EXPECT_FALSE(stats.plan.shadows);
    EXPECT_EQ(stats.shadow_rays, 0u);
    EXPECT_EQ(stats.camera_rays, 64u * 48u);
}

TEST(RenderPlan, ShadowCastingLightsNeedShadowRays) {
    const Scene s = shadow_builder(true).build();
    RenderStats stats;
    render(s, {}, &stats);
    EXPECT_TRUE(stats.plan.shadows);
    EXPECT_TRUE(has(stats.plan.needs, Need::ShadowRays));
    EXPECT_GT(stats.shadow_rays, 0u);
}

TEST(RenderPlan, AmbientOnlyMaterialsSkipTheLightLoopUnlessSpecialisationIsOff) {
    // The light casts shadows, but no term uses direct light: nothing to trace.
    const Scene s = SceneBuilder()
                        .image(32, 24)
                        .camera(looking_at({0, 1, 10}, {0, 0, 0}))
                        .point_light({0, 10, 0}, {1, 1, 1}, true)
                        .material("flat", Material::none().term("ambient", {{"ka", 0.5}}))
                        .sphere({0, 2, 0}, 1, "flat")
                        .plane({0, 1, 0}, 0, "flat")
                        .build();
    RenderStats on, off;
    const Image a = render(s, {}, &on);
    EXPECT_TRUE(on.plan.specialized);
    EXPECT_FALSE(on.plan.direct);
    EXPECT_FALSE(on.plan.shadows);
    EXPECT_EQ(on.shadow_rays, 0u);

    RenderOptions all;
    all.specialize = false;
    const Image b = render(s, all, &off);
    EXPECT_FALSE(off.plan.specialized);
    EXPECT_TRUE(off.plan.direct);
    EXPECT_TRUE(off.plan.shadows);
    EXPECT_GT(off.shadow_rays, 0u);  // the off switch really runs the stage
    EXPECT_TRUE(same_bits(a, b));    // and skipping it changed nothing
}

TEST(RenderPlan, SpecialisationNeverChangesThePicture) {
    // Habit 6: every skip has an off switch, and both ways must agree bit for bit.
    for (const Scene& s : {busy_scene(), shadow_builder(false).build(), shadow_builder().build()}) {
        RenderOptions all;
        all.specialize = false;
        EXPECT_TRUE(same_bits(render(s), render(s, all)));
    }
}

TEST(RenderPlan, NoLightsSkipsTheLightLoop) {
    const Scene s = SceneBuilder()
                        .image(32, 24)
                        .camera(looking_at({0, 1, 10}, {0, 0, 0}))
                        .material("m", Material::phong().color({0.5, 0.5, 0.5}))
                        .plane({0, 1, 0}, 0, "m")
                        .build();
    const RenderPlan plan = make_plan(s, Registry::global());
    EXPECT_TRUE(plan.ambient);
    EXPECT_FALSE(plan.direct);
    EXPECT_FALSE(plan.shadows);
    bool logged = false;
    for (const std::string& l : plan.log)
        logged = logged || l == "light loop: skipped";
    EXPECT_TRUE(logged);
    RenderStats stats;
    const Image img = render(s, {}, &stats);
    EXPECT_EQ(stats.shadow_rays, 0u);
    // Ambient only: 0.1 * 1 * 0.5 on the floor (the bottom row sees it).
    EXPECT_NEAR(img.at(16, 23).r, 0.05, 1e-7);
}

TEST(RenderPlan, NoLightsWithoutSpecialisationIsTheAllStagesPlan) {
    const Scene s = SceneBuilder().material("m", Material::lambert()).build();
    const RenderPlan plan = make_plan(s, Registry::global(), false);
    EXPECT_FALSE(plan.specialized);
    EXPECT_TRUE(plan.ambient);
    EXPECT_TRUE(plan.direct);
    EXPECT_TRUE(plan.shadows);
}

TEST(RenderOptionsCheck, BadValuesAreInputErrors) {
    const Scene s = SceneBuilder().image(8, 8).build();
    for (const int spp : {0, -1, 65537}) {
        RenderOptions o;
        o.spp = spp;
        EXPECT_THROW(render(s, o), InputError) << spp;
    }
    RenderOptions o;
    o.threads = -1;
    EXPECT_THROW(render(s, o), InputError);
    o.threads = 1025;
    EXPECT_THROW(render(s, o), InputError);
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// Moving the whole scene (camera, shapes, lights) must not change the picture: the renderer
// works camera-relative, so float precision does not depend on the distance to the origin.
TEST(Render, TranslationInvariantFarFromTheOrigin) {
    auto scene = [](const glm::dvec3& o) {
        CameraDesc cam;
        cam.location = glm::dvec3(0, 3, 7) + o;
        cam.look_at = glm::dvec3(0, 0.5, 0) + o;
        cam.angle = 50;
        return SceneBuilder()
            .image(48, 36)
            .camera(cam)
            .point_light(glm::dvec3(2, 6, 3) + o, {1, 1, 1})
            .material("m", Material::phong().color({0.8, 0.3, 0.2}).ns(30))
            .sphere(glm::dvec3(-0.9, 0.8, 0.5) + o, 0.8, "m")
            .box(glm::dvec3(0.5, 0, -1) + o, glm::dvec3(1.5, 1.5, 0) + o, "m")
            .plane({0, 1, 0}, o.y, "m")
            .build();
    };
    const Image near = render(scene({0, 0, 0}));
    const Image far = render(scene({1e4, 0, -1e4}));
    double worst = 0;
    for (std::size_t i = 0; i < near.rgb.size(); ++i)
        worst = std::max(worst, double(std::abs(near.rgb[i] - far.rgb[i])));
    EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace specula
