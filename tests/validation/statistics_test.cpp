// SPDX-License-Identifier: Apache-2.0
// The per-channel statistics of two images (validation/metrics.h) on synthetic noise with
// known distributions, and a comparison judged on them (validation/thresholds.h): what a case
// of an unseeded random POV-Ray feature relies on.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "validation/metrics.h"
#include "validation/thresholds.h"

namespace specula {
namespace {

const ColorManager& cm() {
    static const ColorManager instance(SPECULA_DEFAULT_OCIO_CONFIG);
    return instance;
}

// Every channel value uniform in [mean - half_width, mean + half_width), independent. The
// uniform variate is built from mt19937's raw output, which the standard fixes, so the images
// are the same with every standard library.
Image noise(float mean, float half_width, std::uint32_t seed, int w = 160, int h = 120) {
    std::mt19937 rng(seed);
    Image img(w, h);
    for (float& v : img.rgb) {
        const double u = double(rng() >> 8) / double(1u << 24);
        v = float(mean + half_width * (2 * u - 1));
    }
    return img;
}

Image constant(float v, int w = 16, int h = 8) {
    Image img(w, h);
    for (float& x : img.rgb)
        x = v;
    return img;
}

// Limits a case would state for 160x120 noise of std ~0.06: the standard error of one mean
// is ~4e-4 and of one std ~2e-4 relative ~3e-3, so these sit near 10 sigma.
constexpr double kMaxMeanDifference = 0.005, kMaxStdRatioError = 0.05;

TEST(ImageStatistics, MeanAndPopulationStdPerChannel) {
    // Red 0, 1, 2, 3 over four pixels: mean 1.5, population std sqrt(1.25) (the sample std,
    // dividing by 3, would be sqrt(5 / 3)). Green constant, blue one value off.
    Image a(4, 1), b(4, 1);
    for (int x = 0; x < 4; ++x) {
        a.set(x, 0, {float(x), 0.5f, x == 0 ? 1.0f : 0.0f});
        b.set(x, 0, {float(3 - x), 0.5f, 0.0f});
    }
    const ImageStatistics s = image_statistics(a, b);
    EXPECT_DOUBLE_EQ(s.mean_a[0], 1.5);
    EXPECT_DOUBLE_EQ(s.std_a[0], std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(s.mean_b[0], 1.5);
    EXPECT_DOUBLE_EQ(s.std_b[0], std::sqrt(1.25));
    EXPECT_DOUBLE_EQ(s.mean_a[1], 0.5);
    EXPECT_DOUBLE_EQ(s.std_a[1], 0);
    EXPECT_DOUBLE_EQ(s.mean_a[2], 0.25);
    EXPECT_DOUBLE_EQ(s.std_a[2], std::sqrt(0.1875));
    // Blue: the means differ by 0.25; its std_b is 0 with std_a > 0, an infinite ratio error.
    EXPECT_DOUBLE_EQ(s.mean_difference, 0.25);
    EXPECT_TRUE(std::isinf(s.std_ratio_error));
}

TEST(ImageStatistics, IndependentNoiseOfOneDistributionAgrees) {
    const ImageStatistics s = image_statistics(noise(0.5f, 0.1f, 1), noise(0.5f, 0.1f, 2));
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s.mean_a[std::size_t(c)], 0.5, 0.002) << c;
        EXPECT_NEAR(s.std_a[std::size_t(c)], 0.1 / std::sqrt(3.0), 0.001) << c;
    }
    EXPECT_GT(s.mean_difference, 0);  // two draws, not one image twice
    EXPECT_LT(s.mean_difference, kMaxMeanDifference);
    EXPECT_GT(s.std_ratio_error, 0);
    EXPECT_LT(s.std_ratio_error, kMaxStdRatioError);
}

TEST(ImageStatistics, AShiftedMeanOrADoubledStdShows) {
    const Image base = noise(0.5f, 0.1f, 1);
    const ImageStatistics shifted = image_statistics(base, noise(0.52f, 0.1f, 2));
    EXPECT_NEAR(shifted.mean_difference, 0.02, 0.002);
    EXPECT_LT(shifted.std_ratio_error, kMaxStdRatioError);  // the spread is the same
    const ImageStatistics doubled = image_statistics(base, noise(0.5f, 0.2f, 2));
    EXPECT_LT(doubled.mean_difference, kMaxMeanDifference);
    EXPECT_NEAR(doubled.std_ratio_error, 0.5, 0.02);  // std / (2 std) - 1
    const ImageStatistics halved = image_statistics(noise(0.5f, 0.2f, 2), base);
    EXPECT_NEAR(halved.std_ratio_error, 1.0, 0.04);  // 2 std / std - 1
}

TEST(ImageStatistics, ConstantImagesGiveZero) {
    const ImageStatistics same = image_statistics(constant(0.25f), constant(0.25f));
    EXPECT_EQ(same.mean_difference, 0);
    EXPECT_EQ(same.std_ratio_error, 0);  // both std 0
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(same.std_a[std::size_t(c)], 0);
        EXPECT_EQ(same.std_b[std::size_t(c)], 0);
    }
    const ImageStatistics apart = image_statistics(constant(0.25f), constant(0.5f));
    EXPECT_DOUBLE_EQ(apart.mean_difference, 0.25);
    EXPECT_EQ(apart.std_ratio_error, 0);
    // Noise against a flat image: nothing to take a ratio to.
    EXPECT_TRUE(
        std::isinf(image_statistics(noise(0.5f, 0.1f, 1, 16, 8), constant(0.5f)).std_ratio_error));
    // Flat native against noise: the ratio is 0, so the error is exactly 1.
    EXPECT_DOUBLE_EQ(image_statistics(constant(0.5f), noise(0.5f, 0.1f, 1, 16, 8)).std_ratio_error,
                     1);
    const ImageStatistics empty = image_statistics(Image(0, 0), Image(0, 0));
    EXPECT_EQ(empty.mean_difference, 0);
    EXPECT_EQ(empty.std_ratio_error, 0);
}

TEST(ImageStatistics, NonFiniteValuesMakeBothErrorsInfinite) {
    Image b = constant(0.5f);
    b.rgb[7] = std::numeric_limits<float>::quiet_NaN();
    const ImageStatistics s = image_statistics(constant(0.5f), b);
    EXPECT_TRUE(std::isinf(s.mean_difference));
    EXPECT_TRUE(std::isinf(s.std_ratio_error));
    const nlohmann::json j = to_json(s);
    EXPECT_TRUE(j["mean_difference"].is_null());
    EXPECT_TRUE(j["std_ratio_error"].is_null());
    EXPECT_TRUE(j["mean_b"][1].is_null());  // the NaN's channel
    EXPECT_DOUBLE_EQ(j["mean_b"][0].get<double>(), 0.5);
}

TEST(ImageStatistics, SizeMismatchAndJsonKeys) {
    EXPECT_THROW(image_statistics(Image(4, 3), Image(5, 3)), InputError);
    const nlohmann::json j = to_json(image_statistics(constant(0.25f), constant(0.5f)));
    for (const char* k : {"mean_a", "std_a", "mean_b", "std_b"}) {
        ASSERT_TRUE(j.contains(k)) << k;
        EXPECT_EQ(j[k].size(), 3u) << k;
    }
    EXPECT_DOUBLE_EQ(j["mean_difference"].get<double>(), 0.25);
    EXPECT_EQ(j["std_ratio_error"].get<double>(), 0);
    EXPECT_EQ(j.size(), 6u);
}

Thresholds statistical(bool with_pixelwise = false) {
    Thresholds t;
    t.pixelwise = with_pixelwise;
    t.statistical = true;
    t.max_mean_difference = kMaxMeanDifference;
    t.max_std_ratio_error = kMaxStdRatioError;
    t.reason = "noise";
    return t;
}

// The suite's own measure and judgement of one pair.
Comparison judged(const Image& native, const Image& other, const Thresholds& t,
                  std::string* message = nullptr) {
    Comparison cmp;
    cmp.present = true;
    cmp.thresholds = t;
    measure_comparison(cmp, native, other, cm());
    const std::string why = judge_comparison(cmp, "native vs POV-Ray");
    if (message) *message = why;
    EXPECT_EQ(why.empty(), cmp.pass);
    return cmp;
}

TEST(StatisticalThresholds, NoiseOfOneDistributionPassesWherePixelsCannot) {
    const Image native = noise(0.5f, 0.1f, 1), pov = noise(0.5f, 0.1f, 2);
    const Comparison cmp = judged(native, pov, statistical());
    EXPECT_TRUE(cmp.pass);
    EXPECT_LT(cmp.statistics.mean_difference, kMaxMeanDifference);
    // The same pair judged pixel by pixel fails: that is why the statistical pair exists.
    EXPECT_GT(cmp.metrics.mean_abs, 0.05);
    EXPECT_FALSE(judged(native, pov, Thresholds{}).pass);
    EXPECT_FALSE(judged(native, pov, statistical(true)).pass);  // both pairs must hold
    // Pixel-wise thresholds alone measure no statistics.
    EXPECT_EQ(judged(native, pov, Thresholds{}).statistics.std_a[0], 0);
}

TEST(StatisticalThresholds, AShiftedMeanOrADoubledStdFailsNamingTheValues) {
    const Image native = noise(0.5f, 0.1f, 1);
    std::string why;
    EXPECT_FALSE(judged(native, noise(0.52f, 0.1f, 2), statistical(), &why).pass);
    EXPECT_EQ(why.find("native vs POV-Ray: mean_difference 0.0"), 0u) << why;
    EXPECT_NE(why.find("(max 0.005), std_ratio_error "), std::string::npos) << why;
    EXPECT_EQ(why.find("mean_abs"), std::string::npos) << why;  // not judged, not named
    EXPECT_FALSE(judged(native, noise(0.5f, 0.2f, 2), statistical(), &why).pass);
    EXPECT_NE(why.find("(max 0.05)"), std::string::npos) << why;
}

TEST(StatisticalThresholds, ConstantImagesPassAndANonFinitePixelFails) {
    EXPECT_TRUE(judged(constant(0.5f), constant(0.5f), statistical(true)).pass);
    Image bad = constant(0.5f);
    bad.rgb[0] = std::numeric_limits<float>::infinity();
    std::string why;
    EXPECT_FALSE(judged(constant(0.5f), bad, statistical(), &why).pass);
    EXPECT_NE(why.find("1 non-finite pixels"), std::string::npos) << why;
}

TEST(StatisticalThresholds, PixelWiseJudgementIsAsBefore) {
    const Image a = constant(0.5f);
    Image b = a;
    b.rgb[0] += 0.03f;  // about 5 sRGB codes
    Thresholds t;
    t.max_mean_abs = 1e-3;
    t.max_frac_over_1_255 = 0.005;
    std::string why;
    EXPECT_FALSE(judged(a, b, t, &why).pass);  // one pixel of 128 over 1/255
    EXPECT_EQ(why.find("native vs POV-Ray: mean_abs "), 0u) << why;
    EXPECT_NE(why.find("frac_over_1_255 0.0078125 (max 0.005)"), std::string::npos) << why;
    EXPECT_EQ(why.find("mean_difference"), std::string::npos) << why;
    EXPECT_TRUE(judged(a, a, t).pass);
}

}  // namespace
}  // namespace specula
