// SPDX-License-Identifier: Apache-2.0
// The packet hot path (issue 11): the exact shadow-ray skip changes no pixel and does fire,
// the off switch turns it off, and the visibility-only baseline traces the render's rays.
#include <cstring>

#include <gtest/gtest.h>

#include "materials/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// Spheres and a box on a floor, under point lights and a small area light, with a glass
// sphere (transparent shadows) when `glass`: tiles whose cone towards a light meets no shape,
// tiles where it does, and shadow edges between.
Scene scene(bool glass) {
    SceneBuilder b;
    b.image(96, 64)
        .camera(looking_at({0, 4, 9}, {0, 0.5, 0}, 55))
        .point_light({4, 7, 5}, {1, 1, 1})
        .point_light({-5, 5, 4}, {0.4, 0.4, 0.5})
        .light("area", {{"position", glm::dvec3(0, 6, -2)},
                        {"axis1", glm::dvec3(0.5, 0, 0)},
                        {"axis2", glm::dvec3(0, 0, 0.5)},
                        {"samples1", 2.0},
                        {"samples2", 2.0},
                        {"color", glm::dvec3(0.3, 0.3, 0.3)}})
        .material("m", Material::phong().color({0.8, 0.3, 0.2}).ks(0.5).ns(40))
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
        const Image a = draw(s, true, &on), b = draw(s, false, &off);
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        // To the bit: the skip answers only rays that Embree would not have found blocked.
        EXPECT_EQ(0, std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)))
            << "glass " << glass;
        EXPECT_EQ(on.shadow_rays, off.shadow_rays);
        EXPECT_GT(on.shadow_rays_skipped, 0u) << "glass " << glass;
        EXPECT_LT(on.shadow_rays_skipped, on.shadow_rays);
        EXPECT_EQ(off.shadow_rays_skipped, 0u);
    }
}

TEST(Packets, VisibilityBaselineTracesTheRendersRays) {
    const Scene s = scene(false);
    RenderStats r, single, packets;
    draw(s, true, &r);
    RenderOptions o;
    o.threads = 2;
    trace_visibility(s, o, false, single);
    trace_visibility(s, o, true, packets);
    EXPECT_EQ(single.camera_rays, r.camera_rays);
    EXPECT_EQ(packets.camera_rays, r.camera_rays);
    // Its shadow rays follow the geometric normal, the render's the shading normal: the same
    // here (no bump maps, no mesh normals).
    EXPECT_EQ(single.shadow_rays, r.shadow_rays);
    EXPECT_EQ(packets.shadow_rays, r.shadow_rays);
}

}  // namespace
}  // namespace specula
