// SPDX-License-Identifier: Apache-2.0
// The pixel samples (renderer/sampler.h): every power-of-two prefix of a pixel's samples is a
// (0,m,2)-net, the seed changes the pattern and nothing at one sample, and renders with them
// (fixed or adaptive) are the same to the bit on any thread count.
#include "renderer/sampler.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "renderer/render.h"
#include "support/busy_scene.h"
#include "support/same_bits.h"

namespace specula {
namespace {

using testing::busy_scene;
using testing::same_bits;

TEST(Sampler, SobolDimensionsByTheirDefinition) {
    // Dimension 0 is the radical inverse; dimension 1 the xor of v1 = 1/2, v2 = 3/4,
    // v3 = 5/8, v4 = 15/16 (Pascal's triangle mod 2) over the index's bits.
    EXPECT_EQ(sobol_dim0(1), 0x80000000U);
    EXPECT_EQ(sobol_dim0(6), 0x60000000U);
    const double v[] = {0.5, 0.75, 0.625, 0.9375};
    for (std::uint32_t i = 0; i < 16; ++i) {
        std::uint32_t x = 0;
        for (int b = 0; b < 4; ++b)
            if (i >> b & 1) x ^= std::uint32_t(v[b] * 4294967296.0);
        EXPECT_EQ(sobol_dim1(i), x) << i;
    }
}

// Whether the n = 2^m points are a (0,m,2)-net: one point in every 2^a x 2^(m-a) cell.
bool is_net(const std::vector<glm::vec2>& p, int m) {
    for (int a = 0; a <= m; ++a) {
        const int nx = 1 << a, ny = 1 << (m - a);
        std::vector<int> count(std::size_t(nx * ny), 0);
        for (const glm::vec2& s : p)
            ++count[std::size_t(int(s.y * float(ny)) * nx + int(s.x * float(nx)))];
        for (const int c : count)
            if (c != 1) return false;
    }
    return true;
}

TEST(Sampler, EveryPowerOfTwoPrefixIsANet) {
    for (std::uint32_t pixel : {0U, 1U, 77U, 123456U})
        for (std::uint32_t seed : {0U, 9U})
            for (int m = 1; m <= 8; ++m) {
                std::vector<glm::vec2> p;
                for (int k = 0; k < 1 << m; ++k)
                    p.push_back(sample_position(k, 256, pixel, render_seed_mix(seed)));
                for (const glm::vec2& s : p) {
                    ASSERT_GE(s.x, 0.0f);
                    ASSERT_LT(s.x, 1.0f);
                    ASSERT_GE(s.y, 0.0f);
                    ASSERT_LT(s.y, 1.0f);
                }
                EXPECT_TRUE(is_net(p, m)) << "pixel " << pixel << " seed " << seed << " 2^" << m;
            }
}

TEST(Sampler, PixelsAndSeedsGetDifferentPatterns) {
    // The scramble decorrelates neighbours: the first samples of adjacent pixels differ.
    const std::uint32_t s0 = render_seed_mix(0), s1 = render_seed_mix(1);
    EXPECT_NE(sample_position(0, 4, 10, s0), sample_position(0, 4, 11, s0));
    EXPECT_NE(sample_position(0, 4, 10, s0), sample_position(0, 4, 10, s1));
    // One sample is the centre whatever the seed: POV-Ray's single ray.
    EXPECT_EQ(sample_position(0, 1, 10, s1), glm::vec2(0.5f));
}

TEST(Sampler, RendersAreTheSameOnAnyThreadCount) {
    const Scene s = busy_scene();
    for (const double target : {0.0, 0.01}) {
        RenderOptions o;
        o.spp = 16;
        o.error_target = target;
        o.max_spp = 64;
        o.threads = 1;
        const Image one = render(s, o);
        o.threads = 2;
        const Image two = render(s, o);
        EXPECT_TRUE(same_bits(one, two)) << "error target " << target;
    }
}

TEST(Sampler, TheSeedChangesMultiSampleImagesOnly) {
    const Scene s = busy_scene();
    RenderOptions o;
    const Image centre = render(s, o);
    o.seed = 3;
    EXPECT_TRUE(same_bits(centre, render(s, o)));
    o.spp = 4;
    const Image three = render(s, o);
    o.seed = 4;
    EXPECT_FALSE(same_bits(three, render(s, o)));
}

TEST(Adaptive, AnUnreachableTargetIsTheFixedCountWhereverSamplesVary) {
    // With a target no image meets and a first net of 16 (--spp 16), every pixel with any
    // variation near it doubles up to max_spp: the fixed render at that count, sample for
    // sample (the sums in the same order). A pixel whose first samples and its neighbours'
    // all agree stops at the first pass; its value is the fixed render's unless a detail
    // smaller than the first pass's spacing lies in it, which only the fixed count meets.
    const Scene s = busy_scene();
    RenderOptions fixed;
    fixed.spp = 32;
    RenderOptions adaptive;
    adaptive.spp = 16;
    adaptive.error_target = 1e-30;
    adaptive.max_spp = 32;
    RenderStats st;
    const Image a = render(s, fixed), b = render(s, adaptive, &st);
    int differ = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3)
        for (std::size_t c = 0; c < 3; ++c)
            if (std::abs(a.rgb[i + c] - b.rgb[i + c]) > 1e-6f * std::max(1.0f, a.rgb[i + c])) {
                ++differ;
                break;
            }
    EXPECT_LE(differ, 40 * 30 / 100) << "pixels that differ from the fixed render";
    EXPECT_LT(st.samples, std::uint64_t(32) * 40 * 30);  // the uniform pixels stopped at 16
    EXPECT_GE(st.samples, std::uint64_t(16) * 40 * 30);
}

TEST(Adaptive, TheCentrePassIsTheOneSampleRender) {
    // Without a first net (spp 1), every pixel first takes its centre with every area-light
    // ray: with max_spp 1 that is all, the one-sample render to the bit.
    Scene s = busy_scene();
    RenderOptions one;
    RenderOptions adaptive;
    adaptive.error_target = 0.001;
    adaptive.max_spp = 1;
    RenderStats st;
    EXPECT_TRUE(same_bits(render(s, one), render(s, adaptive, &st)));
    EXPECT_EQ(st.samples, std::uint64_t(40 * 30));
}

TEST(Adaptive, APixelWhoseCentreIsOnItsNeighboursPlaneTakesOneSample) {
    // A plane under a distant light only, seen straight on: across the image each pixel's
    // centre is the mean of its neighbours' (its colour is linear in the pixel), so every
    // estimate is 0 and no pixel takes a second sample, whatever the target. The same scene
    // with a sphere in front, to a target the centres alone miss, refines the pixels of its
    // silhouette and of its curved shading, not the plane's.
    const auto scene = [](bool sphere) {
        SceneBuilder b;
        b.image(40, 30)
            .camera(looking_at({0, 0, 5}, {0, 0, 0}, 40))
            .directional_light({0, 0, -1}, {0.7, 0.7, 0.7})
            .material("flat", Material::lambert().color({0.5, 0.6, 0.7}))
            .plane({0, 0, 1}, 0, "flat");
        if (sphere) b.sphere({0, 0, 1}, 0.6, "flat");
        return b.build();
    };
    RenderOptions o;
    o.error_target = 1e-6;
    RenderStats st;
    render(scene(false), o, &st);
    EXPECT_EQ(st.samples, std::uint64_t(40 * 30));
    o.error_target = 0.005;
    const Image centres = render(scene(true), RenderOptions{});
    const Image img = render(scene(true), o, &st);
    EXPECT_GT(st.samples, std::uint64_t(40 * 30));
    EXPECT_LT(st.samples, std::uint64_t(40 * 30 * 4));
    // The plane's corner pixels, far from the sphere, keep their centres.
    EXPECT_EQ(img.at(0, 0), centres.at(0, 0));
    EXPECT_EQ(img.at(39, 29), centres.at(39, 29));
}

TEST(Adaptive, RefusesBadOptions) {
    const Scene s = busy_scene();
    RenderOptions o;
    o.error_target = -1;
    EXPECT_THROW(render(s, o), InputError);
    o.error_target = NAN;
    EXPECT_THROW(render(s, o), InputError);
    o.error_target = 0.01;
    o.max_spp = 0;
    EXPECT_THROW(render(s, o), InputError);
}

}  // namespace
}  // namespace specula
