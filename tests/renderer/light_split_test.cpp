// SPDX-License-Identifier: Apache-2.0
// A pixel's samples sharing an area light's shadow rays (renderer/light_split.h): every split
// traces each ray of the grid exactly once over a block of samples, its blocks weigh alike,
// the shared render traces a B-th of the rays, is the full render at 1 spp and where no
// shadow edge is, converges to it, and the visibility baseline traces what it traces.
#include "renderer/light_split.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "materials/model/area_weights.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "support/same_bits.h"

namespace specula {
namespace {

using testing::same_bits;

// POV-Ray's weights of an n1 x n2 area light, ray k at column k % n1, row k / n1.
std::vector<double> grid_weights(int n1, int n2) {
    const std::vector<double> w1 = area_light_weights(n1), w2 = area_light_weights(n2);
    std::vector<double> w;
    for (int k = 0; k < n1 * n2; ++k)
        w.push_back(w1[std::size_t(k % n1)] * w2[std::size_t(k / n1)]);
    return w;
}

TEST(LightSplit, EveryRayOnceInBlocksThatWeighAlike) {
    for (int n1 = 1; n1 <= 9; ++n1)
        for (int n2 = 1; n2 <= 9; ++n2)
            for (int base : {1, 2, 3, 4, 8, 16, 64, 256}) {
                SCOPED_TRACE(std::to_string(n1) + " x " + std::to_string(n2) + ", base " +
                             std::to_string(base));
                const std::vector<double> w = grid_weights(n1, n2);
                const LightSplit s = split_light(w, n1, base);
                ASSERT_EQ(s.rays.size(), std::size_t(s.blocks));
                EXPECT_EQ(base % s.blocks, 0);
                std::multiset<int> seen;
                for (const std::vector<int>& block : s.rays) {
                    ASSERT_FALSE(block.empty());
                    double sum = 0;
                    for (int k : block) {
                        seen.insert(k);
                        sum += w[std::size_t(k)];
                    }
                    EXPECT_NEAR(sum, 1.0 / s.blocks, 1e-12);
                }
                ASSERT_EQ(seen.size(), w.size());
                for (int k = 0; k < n1 * n2; ++k)
                    EXPECT_EQ(seen.count(k), 1u) << k;
            }
}

TEST(LightSplit, BlocksAreSubLatticesSpanningTheLight) {
    // 8 x 8 rays at 16 samples: every 4th column of every 4th row.
    const LightSplit s = split_light(grid_weights(8, 8), 8, 16);
    ASSERT_EQ(s.blocks, 16);
    EXPECT_EQ(s.rays[0], (std::vector<int>{0, 4, 32, 36}));
    EXPECT_EQ(s.rays[5], (std::vector<int>{9, 13, 41, 45}));
    // POV-Ray's 5 x 5 weights (1/8, 1/4, 1/4, 1/4, 1/8 per axis) balance every other column
    // and row: 4 blocks at 4 samples.
    EXPECT_EQ(split_light(grid_weights(5, 5), 5, 4).blocks, 4);
    // Three rays of 1/4, 1/2, 1/4 cannot be cut in three alike; in two they can.
    EXPECT_EQ(split_light(grid_weights(3, 1), 3, 3).blocks, 1);
    EXPECT_EQ(split_light(grid_weights(3, 1), 3, 2).blocks, 2);
    // More samples than rays: as many blocks as rays, one ray each.
    EXPECT_EQ(split_light(grid_weights(2, 2), 2, 16).blocks, 4);
}

// A floor under a ball, lit by one area light of n x n rays alone; without the ball, a ball
// above the light, which casts no shadow but keeps the shadow rays traced.
Scene area_scene(int n, bool ball) {
    SceneBuilder b;
    b.image(32, 24)
        .camera(looking_at({0, 4, 7}, {0, 0.3, 0}, 50))
        .light("area", {{"position", glm::dvec3(0, 5, 0)},
                        {"axis1", glm::dvec3(2, 0, 0)},
                        {"axis2", glm::dvec3(0, 0, 2)},
                        {"samples1", double(n)},
                        {"samples2", double(n)}})
        .material("m", Material::lambert().color({0.8, 0.8, 0.8}))
        .plane({0, 1, 0}, 0, "m");
    b.sphere(ball ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 8, 0), 0.8, "m");
    return b.build();
}

Image draw(const Scene& s, int spp, AreaLightRays rays, RenderStats* st = nullptr,
           double target = 0) {
    RenderOptions o;
    o.spp = spp;
    o.threads = 2;
    o.area_light_rays = rays;
    o.error_target = target;
    return render(s, o, st);
}

double rmse(const Image& a, const Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec3 d = a.at(x, y) - b.at(x, y);
            sum += double(d.x * d.x + d.y * d.y + d.z * d.z) / 3;
        }
    return std::sqrt(sum / (double(a.width) * a.height));
}

TEST(LightSplit, SharedTracesABlockPerSampleAndConvergesToFull) {
    const Scene s = area_scene(8, true);
    RenderStats full, shared;
    const Image f1 = draw(s, 1, AreaLightRays::Full), s1 = draw(s, 1, AreaLightRays::Shared);
    EXPECT_TRUE(same_bits(f1, s1)) << "one sample traces the whole grid";
    const Image f16 = draw(s, 16, AreaLightRays::Full, &full);
    const Image s16 = draw(s, 16, AreaLightRays::Shared, &shared);
    EXPECT_EQ(full.camera_rays, shared.camera_rays);
    EXPECT_EQ(full.shadow_rays, 16 * shared.shadow_rays);
    // Both estimate one image; at 16 samples they are close, at 256 closer still.
    const Image f256 = draw(s, 256, AreaLightRays::Full),
                s256 = draw(s, 256, AreaLightRays::Shared);
    const double at16 = rmse(s16, f256), at256 = rmse(s256, f256), full16 = rmse(f16, f256);
    // Measured: 0.0030 at 16 samples, 0.0014 at 256 (16 that trace it all: 0.0015).
    EXPECT_LT(at16, 0.005);
    EXPECT_LT(at256, 0.6 * at16);
    EXPECT_GT(at16, full16) << "16 samples share the light: noisier than 16 that trace it all";
}

// Where the whole light reaches a point, every block sees all of it: no noise where there is
// no shadow edge, even with POV-Ray's uneven 5 x 5 weights.
TEST(LightSplit, NoShadowEdgeNoNoise) {
    for (int n : {4, 5, 8}) {
        const Scene s = area_scene(n, false);
        RenderStats st;
        const Image f = draw(s, 16, AreaLightRays::Full),
                    sh = draw(s, 16, AreaLightRays::Shared, &st);
        EXPECT_GT(st.shadow_rays, 0u);
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(sh.at(x, y)[c], f.at(x, y)[c], 2e-6f * (1 + f.at(x, y)[c]))
                        << n << " x " << n << " at " << x << ", " << y;
    }
}

// Adaptive sampling shares the light over its first pass, and its rounds (doublings) keep
// every block equally traced: its image converges to the full one's.
TEST(LightSplit, AdaptiveSharesOverItsFirstPass) {
    const Scene s = area_scene(8, true);
    RenderStats full, shared;
    draw(s, 4, AreaLightRays::Full, &full, 0.002);
    const Image a = draw(s, 4, AreaLightRays::Shared, &shared, 0.002);
    EXPECT_LT(double(shared.shadow_rays) / double(shared.samples),
              double(full.shadow_rays) / double(full.samples) / 3.9);
    EXPECT_LT(rmse(a, draw(s, 256, AreaLightRays::Full)), 0.01);
}

TEST(LightSplit, TheVisibilityBaselineTracesTheSharedRays) {
    const Scene s = area_scene(8, true);
    for (AreaLightRays rays : {AreaLightRays::Shared, AreaLightRays::Full}) {
        RenderOptions o;
        o.spp = 4;
        o.threads = 2;
        o.area_light_rays = rays;
        RenderStats r, b;
        render(s, o, &r);
        trace_visibility(s, o, true, b);
        EXPECT_EQ(b.camera_rays, r.camera_rays);
        EXPECT_EQ(b.shadow_rays, r.shadow_rays);
    }
}

}  // namespace
}  // namespace specula
