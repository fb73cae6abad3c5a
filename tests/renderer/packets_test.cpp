// SPDX-License-Identifier: Apache-2.0
// The packet hot path: the exact shadow-ray skip changes no pixel and does fire,
// the off switch turns it off, the deferred secondary hits give the depth-first recursion's
// image to the bit, and the visibility-only baseline traces the render's rays, its ray tree
// included.
#include <string>

#include <gtest/gtest.h>

#include "materials/params/builder.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/lit_floor.h"
#include "support/same_bits.h"

namespace specula {
namespace {

using testing::same_bits;

// Spheres and a box on a floor, under point lights and a small area light, with a glass
// sphere (transparent shadows) when `glass`: tiles whose cone towards a light meets no shape,
// tiles where it does, and shadow edges between.
Scene scene(bool glass) {
    SceneBuilder b = testing::lit_floor(96, 64, 2.0);
    b.material("m", Material::phong().color({0.8, 0.3, 0.2}).ks(0.5).ns(40))
        .material("floor", Material::lambert().color({0.8, 0.8, 0.8}))
        .material("glass", Material::phong()
                               .color({0.9, 0.95, 1.0})
                               .term("transparent", {{"filter", 0.0}, {"transmit", 0.8}}))
        .plane({0, 1, 0}, 0, "floor")
        .box({1.5, 0, -3}, {2.5, 1, -2}, "m");
    for (int i = 0; i < 3; ++i)
        b.sphere({-2.5 + 2.0 * i, 0.6, -1.0 + 0.5 * i}, 0.6, glass && i == 1 ? "glass" : "m");
    return b.build();
}

Image draw(const Scene& s, bool specialize, RenderStats* stats) {
    RenderOptions o;
    o.threads = 2;
    o.specialize = specialize;
    return render(s, o, stats);
}

TEST(Packets, ShadowSkipIsExactAndFires) {
    for (bool glass : {false, true}) {
        const Scene s = scene(glass);
        RenderStats on, off;
        // To the bit: the skip answers only rays that Embree would not have found blocked.
        EXPECT_TRUE(same_bits(draw(s, true, &on), draw(s, false, &off))) << "glass " << glass;
        EXPECT_EQ(on.shadow_rays, off.shadow_rays);
        EXPECT_GT(on.shadow_rays_skipped, 0u) << "glass " << glass;
        EXPECT_LT(on.shadow_rays_skipped, on.shadow_rays);
        EXPECT_EQ(off.shadow_rays_skipped, 0u);
    }
}

// A large area light over a floor and one sphere, opaque, or glass under a jittered light
// (its rectangle grown by half a cell): the rays from a floor
// point whose cone towards the light holds no object's box ask the planes only, per hit,
// where a tile's rays together (spread over the whole light) seldom prove anything. To the
// bit, and most of the floor's rays.
TEST(Packets, AnAreaLightsRaysClearOfEveryShapeAskThePlanesOnly) {
    for (bool glass : {false, true}) {
        SceneBuilder b;
        b.image(64, 48)
            .camera(looking_at({0, 4, 9}, {0, 0.5, 0}, 55))
            .light("area", {{"position", glm::dvec3(0, 6, -2)},
                            {"axis1", glm::dvec3(2, 0, 0)},
                            {"axis2", glm::dvec3(0, 0, 2)},
                            {"samples1", 6.0},
                            {"samples2", 6.0},
                            {"jitter", glass}})
            .material("floor", Material::lambert().color({0.8, 0.8, 0.8}))
            .material("m",
                      Material::phong()
                          .color({0.9, 0.95, 1.0})
                          .term("transparent", {{"filter", 0.0}, {"transmit", glass ? 0.8 : 0.0}}))
            .plane({0, 1, 0}, 0, "floor")
            .sphere({0, 0.8, 0}, 0.8, "m");
        const Scene s = b.build();
        RenderStats on, off;
        EXPECT_TRUE(same_bits(draw(s, true, &on), draw(s, false, &off))) << "glass " << glass;
        EXPECT_EQ(on.shadow_rays, off.shadow_rays);
        EXPECT_GT(double(on.shadow_rays_skipped), 0.5 * double(on.shadow_rays))
            << on.shadow_rays_skipped << " of " << on.shadow_rays;
        EXPECT_LT(on.shadow_rays_skipped, on.shadow_rays);
    }
}

// An area light over a floor and an opaque sphere, an ellipsoid and a tilted box, with a glass
// sphere when `glass`: the floor points in their umbras trace none of their rays
// (Geometry::blocked_from), the glass sphere's umbra all of them. To the bit, under a fixed
// and a jittered light, at one and at four samples (the light's grid shared among them).
TEST(Packets, AnAreaLightsRaysFromAnOpaqueSolidsUmbraAreNotTraced) {
    for (bool glass : {false, true}) {
        for (int spp : {1, 4}) {
            SceneBuilder b;
            b.image(64, 48)
                .camera(looking_at({0, 5, 9}, {0, 0.5, 0}, 55))
                .light("area", {{"position", glm::dvec3(0.5, 7, -1)},
                                {"axis1", glm::dvec3(0.5, 0, 0)},
                                {"axis2", glm::dvec3(0, 0, 0.5)},
                                {"samples1", 4.0},
                                {"samples2", 4.0},
                                {"jitter", spp == 4}})
                .material("floor", Material::lambert().color({0.8, 0.8, 0.8}))
                .material("m", Material::phong().color({0.9, 0.4, 0.2}))
                .material("glass", Material::phong()
                                       .color({0.9, 0.95, 1.0})
                                       .term("transparent", {{"filter", 0.0}, {"transmit", 0.8}}))
                .plane({0, 1, 0}, 0, "floor")
                .sphere({-2.5, 1.0, 0}, 0.8, "m")
                .box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, "m")
                .place(Placement().rotate({0, 35, 0}).translate({2, 0.5, 0}))
                .sphere({0, 0, 0}, 1, "m")
                .place(
                    Placement().scale({1.5, 0.6, 1}).rotate({0, 30, 0}).translate({0.5, 0.6, -2.5}))
                .sphere({0, 1.2, 1.5}, 0.7, glass ? "glass" : "m");
            const Scene s = b.build();
            RenderStats on, off;
            RenderOptions o;
            o.threads = 2;
            o.spp = spp;
            Image fast = render(s, o, &on);
            o.specialize = false;
            EXPECT_TRUE(same_bits(fast, render(s, o, &off))) << "glass " << glass << " spp " << spp;
            EXPECT_EQ(on.shadow_rays, off.shadow_rays);
            EXPECT_GT(double(on.shadow_rays_blocked), 0.01 * double(on.shadow_rays))
                << on.shadow_rays_blocked << " of " << on.shadow_rays;
            EXPECT_EQ(off.shadow_rays_blocked, 0u);
        }
    }
}

// From the inside of a glass sphere's far side (where its refracted rays meet it), lit by an
// area light on the camera's side, every ray crosses the sphere's own surface once and
// nothing else: its weight times what the surface lets through, without a ray
// (Geometry::crosses_own_once). The same image to the bit as every ray traced, with and
// without jitter and shared grids; a glass ellipsoid and a checkered glass sphere, which the
// proof leaves to the rays, alike.
TEST(Packets, AnAreaLightsRaysThroughAGlassSpheresOwnSurfaceAreNotTraced) {
    for (int spp : {1, 4}) {
        SceneBuilder b;
        b.image(64, 48)
            .camera(looking_at({0, 4, 8}, {0, 0.8, 0}, 50))
            .light("area", {{"position", glm::dvec3(3, 6, 5)},
                            {"axis1", glm::dvec3(0.8, 0, 0)},
                            {"axis2", glm::dvec3(0, 0, 0.8)},
                            {"samples1", 4.0},
                            {"samples2", 4.0},
                            {"jitter", spp == 4}})
            .material("glass", Material::phong()
                                   .color({0.9, 0.95, 1.0})
                                   .ior(1.5)
                                   .term("transparent", {{"filter", 0.3}, {"transmit", 0.5}}))
            .material("checked",
                      Material::phong()
                          .color(bind("checker").colors({{0.9, 0.9, 1.0}, {0.5, 0.9, 0.5}}))
                          .term("transparent", {{"filter", 0.4}, {"transmit", 0.4}}))
            .sphere({-0.4, 1.0, 0.5}, 1.0, "glass")
            .sphere({0, 0, 0}, 0.6, "glass")
            .place(Placement().scale({1.4, 0.7, 1}).translate({2.2, 0.7, -0.5}))
            .sphere({-2.6, 0.7, -1.0}, 0.7, "checked");
        const Scene sc = b.build();
        RenderStats on, off;
        RenderOptions o;
        o.threads = 2;
        o.spp = spp;
        Image fast = render(sc, o, &on);
        o.specialize = false;
        EXPECT_TRUE(same_bits(fast, render(sc, o, &off))) << "spp " << spp;
        EXPECT_EQ(on.shadow_rays, off.shadow_rays);
        EXPECT_GT(double(on.shadow_rays_skipped), 0.6 * double(on.shadow_rays))
            << on.shadow_rays_skipped << " of " << on.shadow_rays;
    }
}

// Specialised, a tile's reflected and refracted hits are shaded a depth at a time and the
// colours folded afterwards; --no-specialize traces them depth first. Mirrors, refraction in
// and out of glass (total internal reflection inside it), a glass sphere inside another
// (relative ior), fog along every segment outside the solids, an area light, and a trace
// depth whose per-sample budget runs out (the cut rays must be the same ones).
std::string mirrors_and_glass(int max_level, double bailout) {
    return R"({"image": {"width": 64, "height": 48},
          "camera": {"location": [0, 1.5, 6], "look_at": [0, 0.7, 0], "angle": 50},
          "max_trace_level": )" +
           std::to_string(max_level) + R"(, "adc_bailout": )" + std::to_string(bailout) + R"(,
          "background": [0.3, 0.45, 0.7],
          "lights": [{"type": "point", "position": [3, 6, 5]},
                     {"type": "area", "position": [-2, 5, 3], "axis1": [1, 0, 0],
                      "axis2": [0, 0, 1], "samples1": 2, "samples2": 2,
                      "color": [0.4, 0.4, 0.4]}],
          "atmosphere": [{"type": "fog", "distance": 12, "color": [0.7, 0.7, 0.75]}],
          "materials": {
            "floor": {"color": [0.7, 0.7, 0.7], "lambert": {"kd": 0.7},
                      "mirror": {"kr": [0.2, 0.2, 0.2]}},
            "mir": {"color": [0.1, 0.1, 0.1], "lambert": {"kd": 0.1},
                    "mirror": {"kr": [0.8, 0.8, 0.8]}},
            "red": {"color": [0.9, 0.2, 0.1], "lambert": {"kd": 0.7},
                    "phong": {"ks": 0.4, "ns": 30}},
            "glass": {"color": [0.95, 0.97, 1.0], "ior": 1.5, "lambert": {"kd": 0.05},
                      "phong": {"ks": 0.9, "ns": 300}, "mirror": {"kr": [1, 1, 1], "fresnel": true},
                      "transparent": {"filter": 0.1, "transmit": 0.8}},
            "core": {"color": [1, 0.9, 0.8], "ior": 1.2,
                     "transparent": {"filter": 0.2, "transmit": 0.7}}},
          "objects": [
            {"type": "plane", "normal": [0, 1, 0], "offset": 0, "material": "floor"},
            {"type": "box", "min": [-3, 0, -3.2], "max": [3, 2.5, -3], "material": "mir"},
            {"type": "sphere", "center": [-1.8, 0.6, -1], "radius": 0.6, "material": "red"},
            {"type": "sphere", "center": [0.3, 1, 0], "radius": 1, "material": "glass"},
            {"type": "sphere", "center": [0.3, 1, 0], "radius": 0.4, "material": "core"}]})";
}

TEST(Packets, DeferredSecondaryHitsGiveTheRecursionsImage) {
    for (const auto& [max_level, bailout] : {std::pair{5, 1.0 / 255}, std::pair{64, 0.0}}) {
        const Scene s = load_scene_text(mirrors_and_glass(max_level, bailout), "t.json");
        RenderStats on, off;
        EXPECT_TRUE(same_bits(draw(s, true, &on), draw(s, false, &off)))
            << "max_trace_level " << max_level;
        EXPECT_GT(on.secondary_rays, on.camera_rays);
        EXPECT_EQ(on.secondary_rays, off.secondary_rays);
        EXPECT_EQ(on.cut_rays, off.cut_rays);
        EXPECT_EQ(on.shadow_rays, off.shadow_rays);
        if (max_level == 64) {
            EXPECT_GT(on.cut_rays, 0u);  // the budget ran out somewhere
        }
    }
}

// The render's ray counts, and the baseline's with single rays and with packets.
struct Counted {
    RenderStats r, single, packets;
};
Counted counted(const Scene& s) {
    Counted c;
    draw(s, true, &c.r);
    RenderOptions o;
    o.threads = 2;
    trace_visibility(s, o, false, c.single);
    trace_visibility(s, o, true, c.packets);
    return c;
}

TEST(Packets, VisibilityBaselineTracesTheRendersRays) {
    const auto [r, single, packets] = counted(scene(false));
    EXPECT_EQ(single.camera_rays, r.camera_rays);
    EXPECT_EQ(packets.camera_rays, r.camera_rays);
    // Its shadow rays follow the geometric normal, the render's the shading normal: the same
    // here (no bump maps, no mesh normals).
    EXPECT_EQ(single.shadow_rays, r.shadow_rays);
    EXPECT_EQ(packets.shadow_rays, r.shadow_rays);
}

// The baseline follows the render's ray tree: mirrors, nested glass, total internal
// reflection and the bailout ray for ray at POV-Ray's depth (the coefficients that gate it are
// constants, about normals that are the geometric ones); at depth 64 with no bailout, where
// chains of a hundred bounces inside the glass amplify the last bit of a hit point (packets
// and single rays differ there too), and the per-sample budget cuts them, within 1 %.
TEST(Packets, VisibilityBaselineFollowsTheRaysTree) {
    for (const auto& [max_level, bailout] : {std::pair{5, 1.0 / 255}, std::pair{64, 0.0}}) {
        SCOPED_TRACE("max_trace_level " + std::to_string(max_level));
        const auto [r, single, packets] =
            counted(load_scene_text(mirrors_and_glass(max_level, bailout), "t.json"));
        EXPECT_GT(r.secondary_rays, r.camera_rays);
        const double slack = max_level == 5 ? 0.0 : 0.01;
        for (const RenderStats* b : {&single, &packets}) {
            EXPECT_NEAR(double(b->secondary_rays), double(r.secondary_rays),
                        slack * double(r.secondary_rays));
            EXPECT_NEAR(double(b->shadow_rays), double(r.shadow_rays),
                        slack * double(r.shadow_rays));
        }
    }
}

// The floor leaves out the shadow rays and nothing else; the camera rays alone leave out the
// secondary rays too.
TEST(Packets, VisibilityFloorTracesTheCameraAndSecondaryRaysAlone) {
    const Scene s = load_scene_text(mirrors_and_glass(5, 1.0 / 255), "t.json");
    RenderOptions o;
    o.threads = 2;
    RenderStats all, floor, camera;
    trace_visibility(s, o, true, all);
    trace_visibility(s, o, true, floor, Registry::global(), VisibilityRays::Unshadowed);
    trace_visibility(s, o, true, camera, Registry::global(), VisibilityRays::Camera);
    ASSERT_GT(all.shadow_rays, 0u);
    ASSERT_GT(all.secondary_rays, 0u);
    EXPECT_EQ(floor.camera_rays, all.camera_rays);
    EXPECT_EQ(floor.secondary_rays, all.secondary_rays);
    EXPECT_EQ(floor.shadow_rays, 0u);
    EXPECT_EQ(camera.camera_rays, all.camera_rays);
    EXPECT_EQ(camera.secondary_rays, 0u);
    EXPECT_EQ(camera.shadow_rays, 0u);
}

}  // namespace
}  // namespace specula
