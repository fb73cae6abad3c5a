// SPDX-License-Identifier: Apache-2.0
// Needs follow the parameters, not the plugin type: make_plan skips what no use asks for (a
// mirror with kr = 0, a transparent term letting nothing through, shadowless lights, the
// surface data of patterns a scene does not have), and `specialize = false` turns everything
// on. Then a checker on a plane renders its closed form, and the same scene moved far from
// the origin renders the same picture, because patterns stay on their object.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/model/camera.h"
#include "materials/params/builder.h"
#include "renderer/plan.h"
#include "renderer/render.h"

namespace specula {
namespace {

// One sphere of material "m" under the given light(s).
SceneBuilder one_material(const Material& m, bool shadows = true) {
    SceneBuilder b;
    b.image(8, 8)
        .camera(looking_at({0, 0, 5}, {0, 0, 0}))
        .point_light({3, 3, 3}, {1, 1, 1}, shadows)
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m");
    return b;
}

RenderPlan plan_of(const Scene& s, bool specialize = true) {
    return make_plan(s, Registry::global(), specialize);
}

TEST(PlanNeeds, MirrorWithZeroKrTracesNoReflections) {
    EXPECT_FALSE(
        plan_of(one_material(Material::lambert().term("mirror", {{"kr", glm::dvec3(0.0)}})).build())
            .reflection);
    // A map of zeros is zero too; one non-zero entry is not.
    EXPECT_FALSE(plan_of(one_material(Material::lambert().term("mirror").set(
                                          "kr", bind("checker").colors({{0, 0, 0}, {0, 0, 0}})))
                             .build())
                     .reflection);
    EXPECT_TRUE(plan_of(one_material(Material::lambert().term("mirror").set(
                                         "kr", bind("checker").colors({{0, 0, 0}, {0, 0.5, 0}})))
                            .build())
                    .reflection);
    EXPECT_TRUE(plan_of(one_material(Material::lambert().term("mirror")).build()).reflection);
}

TEST(PlanNeeds, OneMaterialsMirrorIsEnough) {
    const Scene s = one_material(Material::lambert())
                        .material("shiny", Material::lambert().term("mirror"))
                        .sphere({3, 0, 0}, 1, "shiny")
                        .build();
    EXPECT_TRUE(plan_of(s).reflection);
}

TEST(PlanNeeds, OpaqueTransparentTermTracesNoRefraction) {
    const RenderPlan p = plan_of(
        one_material(Material::lambert().term("transparent", {{"filter", 0.0}, {"transmit", 0.0}}))
            .build());
    EXPECT_FALSE(p.refraction);
    EXPECT_FALSE(p.transparent_shadows);
    const RenderPlan q = plan_of(
        one_material(Material::lambert().term("transparent", {{"filter", 0.25}, {"transmit", 0.0}}))
            .build());
    EXPECT_TRUE(q.refraction);
    EXPECT_TRUE(q.transparent_shadows);
    // A filter following a map of zeros lets nothing through either.
    const RenderPlan z =
        plan_of(one_material(Material::lambert()
                                 .term("transparent", {{"transmit", 0.0}})
                                 .set("filter", bind("checker").values({0.0, 0.0})))
                    .build());
    EXPECT_FALSE(z.refraction);
    EXPECT_TRUE(z.patterns);  // the binding is still evaluated
}

TEST(PlanNeeds, ShadowlessLightsOnlyTraceNoShadowRays) {
    const Scene none = one_material(Material::lambert(), false)
                           .directional_light({0, -1, 0}, {1, 1, 1}, false)
                           .build();
    const RenderPlan p = plan_of(none);
    EXPECT_TRUE(p.direct);
    EXPECT_FALSE(p.shadows);
    EXPECT_FALSE(p.transparent_shadows);
    // One light with shadows among shadowless ones is enough.
    const Scene one = one_material(Material::lambert(), false)
                          .directional_light({0, -1, 0}, {1, 1, 1}, true)
                          .build();
    EXPECT_TRUE(plan_of(one).shadows);
}

TEST(PlanNeeds, SolidPatternNeedsTheObjectPointOnly) {
    const RenderPlan p = plan_of(
        one_material(Material::lambert().color(bind("checker").colors({{1, 1, 1}, {0, 0, 0}})))
            .build());
    EXPECT_TRUE(p.patterns);
    EXPECT_TRUE(p.object_point);
    EXPECT_FALSE(p.uv);
    EXPECT_FALSE(p.tangents);
    // A pattern on a term input counts as much as one on the colour.
    const RenderPlan q =
        plan_of(one_material(Material::lambert().set(
                                 "kd", bind("gradient").value_map({{0.0, 0.2}, {1.0, 0.8}})))
                    .build());
    EXPECT_TRUE(q.patterns);
    EXPECT_TRUE(q.object_point);
    EXPECT_FALSE(q.uv);
}

TEST(PlanNeeds, UvMappedPatternNeedsUv) {
    const RenderPlan p =
        plan_of(one_material(Material::lambert().color(
                                 bind("checker").uv_mapping().colors({{1, 1, 1}, {0, 0, 0}})))
                    .build());
    EXPECT_TRUE(p.patterns);
    EXPECT_TRUE(p.uv);
    EXPECT_FALSE(p.object_point);
}

TEST(PlanNeeds, NoBindingsNoSurfaceData) {
    const RenderPlan p = plan_of(one_material(Material::phong().term("mirror")).build());
    EXPECT_FALSE(p.patterns);
    EXPECT_FALSE(p.object_point);
    EXPECT_FALSE(p.uv);
    EXPECT_FALSE(p.tangents);
    EXPECT_TRUE(p.specialized);
}

TEST(PlanNeeds, SpecialisationOffTurnsEverythingOn) {
    const Scene s = one_material(Material::none().term("ambient"), false).build();
    const RenderPlan on = plan_of(s);
    EXPECT_FALSE(on.direct);  // nothing uses the light
    const RenderPlan p = plan_of(s, false);
    EXPECT_FALSE(p.specialized);
    EXPECT_TRUE(p.ambient);
    EXPECT_TRUE(p.direct);
    EXPECT_TRUE(p.shadows);
    EXPECT_TRUE(p.reflection);
    EXPECT_TRUE(p.refraction);
    EXPECT_TRUE(p.transparent_shadows);
    EXPECT_TRUE(p.atmosphere);
    EXPECT_TRUE(p.patterns);
    EXPECT_TRUE(p.object_point);
    EXPECT_TRUE(p.uv);
    EXPECT_TRUE(p.tangents);
}

// A camera straight above the origin at height 4, seeing y = 0 through a 90-degree square
// frame: the image spans x and z in [-4, 4], +x to the right and -z at the top (sky -z), so
// the centre of pixel (i, j) of 8 x 8 looks at (i - 3.5, 0, j - 3.5).
constexpr int kSize = 8;
const glm::dvec3 kA(0.75, 0.25, 0.5), kB(0.125, 0.5, 1.0);  // exact in float
const glm::dvec3 kLight(1, 5, 2);
constexpr double kKa = 0.5, kKd = 0.5;

CameraDesc top_camera(const glm::dvec3& offset) {
    CameraDesc c;
    c.location = glm::dvec3(0, 4, 0) + offset;
    c.look_at = offset;
    c.sky = {0, 0, -1};
    c.angle = 90;
    return c;
}

Material checker(double cell, bool uv = false) {
    PatternRef p = bind("checker").scale({cell, cell, cell}).colors({kA, kB});
    if (uv) p.uv_mapping();
    return Material::none().color(p).term("ambient", {{"ka", kKa}}).term("lambert", {{"kd", kKd}});
}

// The floor y = 0 with checker cells of 2 units, lit from kLight; with `sphere`, also a ball
// with finer cells on it. Everything is moved by `offset`.
Scene checker_scene(const glm::dvec3& offset, bool sphere) {
    SceneBuilder b;
    b.image(kSize, kSize)
        .camera(top_camera(offset))
        .point_light(kLight + offset, {1, 1, 1})
        .material("floor", checker(2))
        .material("ball", checker(0.25))
        .plane({0, 1, 0}, 0, "floor")
        .place(Placement().translate(offset));
    if (sphere) b.sphere({0.5, 1, -0.5}, 1, "ball").place(Placement().translate(offset));
    return b.build();
}

// The entry POV-Ray's checker picks at object point p, written out independently of the
// plugin: cubes of side `cell`, counted in POV-Ray's axes (z mirrored).
glm::dvec3 checker_entry(const glm::dvec3& p, double cell) {
    const double n = std::floor(p.x / cell) + std::floor(p.y / cell) + std::floor(-p.z / cell);
    return std::fmod(std::abs(n), 2.0) == 1 ? kB : kA;
}

TEST(RenderPatterns, CheckeredFloorSeenFromAbove) {
    const Scene s = checker_scene(glm::dvec3(0.0), false);
    const Image img = render(s);
    const CameraFrame f = camera_frame(s.camera, kSize, kSize);
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
            const glm::dvec3 d = glm::normalize(camera_ray(f, i + 0.5, j + 0.5, kSize, kSize));
            const glm::dvec3 P = f.origin + (-f.origin.y / d.y) * d;
            ASSERT_NEAR(P.x, i - 3.5, 1e-12);
            ASSERT_NEAR(P.z, j - 3.5, 1e-12);
            // Cells of 2: the point is 0.5 from the nearest wall, far beyond float's error.
            const glm::dvec3 C = checker_entry({P.x, 0, P.z}, 2);
            const double NL = glm::normalize(kLight - P).y;
            const glm::dvec3 want = C * (kKa + kKd * NL);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(img.at(i, j)[c], want[c], 1e-6) << "pixel " << i << ", " << j;
        }
    // The corners as worked out by hand: (-3.5, -3.5) / 2 -> cell (-2, 0, 1 in POV-Ray's z),
    // an odd sum: entry B; two pixels on, the next cell in x: entry A.
    EXPECT_EQ(checker_entry({-3.5, 0, -3.5}, 2), kB);
    EXPECT_EQ(checker_entry({-1.5, 0, -3.5}, 2), kA);
    EXPECT_GT(img.at(0, 0).b, img.at(0, 0).r);  // kB is blue-heavy
    EXPECT_GT(img.at(2, 0).r, img.at(2, 0).b);  // kA is red-heavy
    EXPECT_GT(img.at(0, 2).r, img.at(0, 2).b);
    EXPECT_GT(img.at(2, 2).b, img.at(2, 2).r);
}

TEST(RenderPatterns, UvMappedCheckerOnTheFloorFollowsWorldX) {
    // A plane's (u, v) is the world (x, y) of the hit: on y = 0 that is (x, 0), so the cells
    // become stripes across x, 2 pixels wide. Were uv not filled in, every pixel would read
    // (0, 0) and show entry A.
    const Scene s = SceneBuilder()
                        .image(kSize, kSize)
                        .camera(top_camera(glm::dvec3(0.0)))
                        .point_light(kLight, {1, 1, 1})
                        .material("floor", checker(2, true))
                        .plane({0, 1, 0}, 0, "floor")
                        .build();
    ASSERT_TRUE(make_plan(s, Registry::global()).uv);
    const Image img = render(s);
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i) {
            const glm::dvec3 P(i - 3.5, 0, j - 3.5);
            const glm::dvec3 C = checker_entry({P.x, 0, 0}, 2);  // q = (u, v, 0) / 2
            const glm::dvec3 want = C * (kKa + kKd * glm::normalize(kLight - P).y);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(img.at(i, j)[c], want[c], 1e-6) << "pixel " << i << ", " << j;
        }
    EXPECT_EQ(checker_entry({-3.5, 0, 0}, 2), kA);
    EXPECT_EQ(checker_entry({-1.5, 0, 0}, 2), kB);
}

float max_abs_diff(const Image& a, const Image& b) {
    float m = 0;
    for (std::size_t k = 0; k < a.rgb.size(); ++k)
        m = std::max(m, std::abs(a.rgb[k] - b.rgb[k]));
    return m;
}

TEST(RenderPatterns, PatternsStayOnTheirObjectFarFromTheOrigin) {
    const Image near = render(checker_scene(glm::dvec3(0.0), true));
    // Both renderings must show both colours, or agreeing would prove nothing.
    int blue = 0, red = 0;
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i)
            (near.at(i, j).b > near.at(i, j).r ? blue : red)++;
    EXPECT_GT(blue, 8);
    EXPECT_GT(red, 8);

    // The off switch computes every surface datum and gives the same picture.
    RenderOptions all;
    all.specialize = false;
    EXPECT_LE(max_abs_diff(near, render(checker_scene(glm::dvec3(0.0), true), all)), 1e-7);

    const Image far = render(checker_scene({1e4, 0, -1e4}, true));
    ASSERT_EQ(far.rgb.size(), near.rgb.size());
    EXPECT_LE(max_abs_diff(near, far), 1e-5);
    // A move by no whole number of cells: a pattern read in world space would shift.
    const Image odd = render(checker_scene({1e4 + 0.5, 0, -1e4 - 0.75}, true));
    EXPECT_LE(max_abs_diff(near, odd), 1e-5);
}

}  // namespace
}  // namespace specula
