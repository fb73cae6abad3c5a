// SPDX-License-Identifier: Apache-2.0
// MipPyramid: closed forms of the box-filtered levels (constants, checkers, odd-size weights,
// the mean kept), level counts, the lod of known footprints, and trilinear against bilinear.
#include "imaging/mip_pyramid.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace specula {
namespace {

// A fixed-seed LCG (Knuth's MMIX constants): reproducible values without <random>'s
// implementation-defined distributions.
struct Lcg {
    std::uint64_t state;
    double next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return double(state >> 11) * 0x1p-53;
    }
};

std::vector<float> random_image(int w, int h, int c, std::uint64_t seed) {
    Lcg lcg{seed};
    std::vector<float> v(std::size_t(w) * h * c);
    for (float& x : v)
        x = float(lcg.next());
    return v;
}

double level_mean(const MipLevel& l, int c) {
    double sum = 0.0;
    for (int y = 0; y < l.height; ++y)
        for (int x = 0; x < l.width; ++x)
            sum += l.texel(x, y)[c];
    return sum / (double(l.width) * l.height);
}

TEST(MipPyramid, ConstantImageStaysConstantAtEveryLevel) {
    const int w = 37, h = 23, nc = 4;  // odd sizes: the three-tap weights must sum to 1 too
    const float value[nc] = {0.3f, 0.7f, 0.11f, 1.0f};
    std::vector<float> img(std::size_t(w) * h * nc);
    for (std::size_t i = 0; i < img.size(); ++i)
        img[i] = value[i % nc];
    const MipPyramid mips(img.data(), w, h, nc);
    for (int k = 0; k < mips.levels(); ++k) {
        const MipLevel l = mips.level(k);
        for (int y = 0; y < l.height; ++y)
            for (int x = 0; x < l.width; ++x)
                for (int c = 0; c < nc; ++c)
                    ASSERT_FLOAT_EQ(l.texel(x, y)[c], value[c]) << k << " " << x << " " << y;
    }
}

TEST(MipPyramid, CheckerAveragesToHalf) {
    std::vector<float> img(16);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            img[y * 4 + x] = float((x + y) % 2);
    const MipPyramid mips(img.data(), 4, 4, 1);
    ASSERT_EQ(mips.levels(), 3);
    for (int i = 0; i < 4; ++i)
        EXPECT_EQ(mips.level(1).texels[i], 0.5f);  // every 2x2 block holds two of each
    EXPECT_EQ(mips.level(2).width, 1);
    EXPECT_EQ(mips.level(2).texels[0], 0.5f);
}

TEST(MipPyramid, LevelCounts) {
    const std::vector<float> img(256 * 256, 1.0f);
    EXPECT_EQ(MipPyramid(img.data(), 1, 1, 1).levels(), 1);
    const MipPyramid odd(img.data(), 5, 3, 1);  // 5x3, 2x1, 1x1
    ASSERT_EQ(odd.levels(), 3);
    EXPECT_EQ(odd.level(1).width, 2);
    EXPECT_EQ(odd.level(1).height, 1);
    EXPECT_EQ(odd.level(2).width, 1);
    EXPECT_EQ(odd.level(2).height, 1);
    EXPECT_EQ(MipPyramid(img.data(), 256, 256, 1).levels(), 9);
    EXPECT_EQ(MipPyramid(img.data(), 256, 1, 1).levels(), 9);
}

TEST(MipPyramid, OddAxisWeighsTexelsByOverlap) {
    // Output texel 0 covers source [0, 2.5): 1, 2 and half of 3, over 2.5.
    const float img[] = {1, 2, 3, 4, 5};
    const MipPyramid mips(img, 5, 1, 1);
    EXPECT_FLOAT_EQ(mips.level(1).texels[0], 0.4f * 1 + 0.4f * 2 + 0.2f * 3);
    EXPECT_FLOAT_EQ(mips.level(1).texels[1], 0.2f * 3 + 0.4f * 4 + 0.4f * 5);
    EXPECT_FLOAT_EQ(mips.level(2).texels[0], 3.0f);
}

TEST(MipPyramid, EveryLevelKeepsTheMean) {
    const int w = 45, h = 19, nc = 3;
    const std::vector<float> img = random_image(w, h, nc, 7);
    const MipPyramid mips(img.data(), w, h, nc);
    for (int c = 0; c < nc; ++c) {
        const double mean = level_mean(mips.level(0), c);
        for (int k = 1; k < mips.levels(); ++k)
            EXPECT_NEAR(level_mean(mips.level(k), c), mean, 1e-6) << "level " << k;
    }
}

TEST(MipPyramid, BytesCountOnlyTheOwnedLevels) {
    const std::vector<float> img(4 * 4 * 3, 0.5f);
    EXPECT_EQ(MipPyramid(img.data(), 4, 4, 3).bytes(), (4 + 1) * 3 * sizeof(float));
    EXPECT_EQ(MipPyramid(img.data(), 1, 1, 3).bytes(), 0u);
}

TEST(MipPyramid, LodForKnownFootprints) {
    const std::vector<float> img(256 * 256, 1.0f);
    const MipPyramid mips(img.data(), 256, 256, 1);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(mips.lod_for_footprint(1, 1), 0.0);
    EXPECT_EQ(mips.lod_for_footprint(4, 1), 2.0);
    EXPECT_EQ(mips.lod_for_footprint(1, -4), 2.0);  // the sign of a derivative is irrelevant
    EXPECT_NEAR(mips.lod_for_footprint(0, 3), std::log2(3.0), 1e-15);
    EXPECT_EQ(mips.lod_for_footprint(0, 0), 0.0);
    EXPECT_EQ(mips.lod_for_footprint(0.25, 0.1), 0.0);  // magnification
    EXPECT_EQ(mips.lod_for_footprint(inf, 1), 8.0);
    EXPECT_EQ(mips.lod_for_footprint(1, -inf), 8.0);
    EXPECT_EQ(mips.lod_for_footprint(nan, 1), 8.0);
    EXPECT_EQ(mips.lod_for_footprint(1e9, 0), 8.0);
}

TEST(MipPyramid, BilinearReadsTexelCentresAndWraps) {
    const float img[] = {1, 2, 3, 4};  // 4x1
    const MipPyramid mips(img, 4, 1, 1);
    float out = 0;
    mips.sample_bilinear(0, 2.5 / 4, 0.5, Wrap::clamp, &out);
    EXPECT_FLOAT_EQ(out, 3.0f);
    mips.sample_bilinear(0, 2.0 / 4, 0.5, Wrap::clamp, &out);
    EXPECT_FLOAT_EQ(out, 2.5f);
    mips.sample_bilinear(0, 0.0, 0.5, Wrap::repeat, &out);  // halfway between texels 3 and 0
    EXPECT_FLOAT_EQ(out, 2.5f);
    mips.sample_bilinear(0, 0.0, 0.5, Wrap::clamp, &out);
    EXPECT_FLOAT_EQ(out, 1.0f);
    mips.sample_bilinear(0, 1.25 + 2.5 / 4, 0.5, Wrap::repeat, &out);  // 1.25 periods on
    EXPECT_FLOAT_EQ(out, 4.0f);
    mips.sample_bilinear(0, -3.0, 7.0, Wrap::clamp, &out);
    EXPECT_FLOAT_EQ(out, 1.0f);
    mips.sample_bilinear(0, std::numeric_limits<double>::quiet_NaN(), 0.5, Wrap::clamp, &out);
    EXPECT_TRUE(std::isfinite(out));
}

TEST(MipPyramid, TrilinearAtIntegerLodEqualsBilinear) {
    const int w = 16, h = 8, nc = 3;
    const std::vector<float> img = random_image(w, h, nc, 11);
    const MipPyramid mips(img.data(), w, h, nc);
    Lcg lcg{3};
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp})
        for (int k = 0; k < mips.levels(); ++k)
            for (int i = 0; i < 50; ++i) {
                const double u = 3 * lcg.next() - 1, v = 3 * lcg.next() - 1;
                float tri[nc], bi[nc];
                mips.sample_trilinear(u, v, k, wrap, tri);
                mips.sample_bilinear(k, u, v, wrap, bi);
                for (int c = 0; c < nc; ++c)
                    ASSERT_EQ(tri[c], bi[c]) << "level " << k << " u " << u << " v " << v;
            }
}

TEST(MipPyramid, TrilinearBlendsTheTwoLevelsLinearly) {
    const int w = 16, h = 16;
    const std::vector<float> img = random_image(w, h, 1, 5);
    const MipPyramid mips(img.data(), w, h, 1);
    float a = 0, b = 0, t = 0;
    mips.sample_bilinear(1, 0.3, 0.6, Wrap::repeat, &a);
    mips.sample_bilinear(2, 0.3, 0.6, Wrap::repeat, &b);
    mips.sample_trilinear(0.3, 0.6, 1.25, Wrap::repeat, &t);
    EXPECT_NEAR(t, 0.75 * a + 0.25 * b, 1e-6);
    mips.sample_trilinear(0.3, 0.6, 99.0, Wrap::repeat, &t);  // clamped to the 1x1 level
    EXPECT_FLOAT_EQ(t, mips.level(mips.levels() - 1).texels[0]);
    mips.sample_trilinear(0.3, 0.6, std::numeric_limits<double>::quiet_NaN(), Wrap::repeat, &t);
    EXPECT_FLOAT_EQ(t, mips.level(mips.levels() - 1).texels[0]);
}

TEST(MipPyramid, RejectsBadInput) {
    const float one = 1.0f;
    EXPECT_THROW(MipPyramid(nullptr, 1, 1, 1), std::invalid_argument);
    EXPECT_THROW(MipPyramid(&one, 0, 1, 1), std::invalid_argument);
    EXPECT_THROW(MipPyramid(&one, 1, 1, 1).level(1), std::out_of_range);
}

}  // namespace
}  // namespace specula
