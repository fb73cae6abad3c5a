// SPDX-License-Identifier: Apache-2.0
// Metrics on constructed image pairs with known answers, the 8-bit display rule, non-finite
// pixels, the heat map, and that default thresholds reject a perturbed render.
#include "validation/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "imaging/image_io.h"
#include "report/report.h"
#include "validation/ciede2000.h"

namespace specula {
namespace {

const ColorManager& cm() {
    static const ColorManager instance(SPECULA_DEFAULT_OCIO_CONFIG);
    return instance;
}

Image uniform(int w, int h, float v) {
    Image img(w, h);
    std::fill(img.rgb.begin(), img.rgb.end(), v);
    return img;
}

// A smooth scene-like image with values up to ~1.2.
Image gradient(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y,
                    {float(x) / w * 1.2f, float(y) / h, 0.05f + 0.5f * float(x * y) / (w * h)});
    return img;
}

// Linear value whose sRGB display code is exactly `code`.
float linear_for_code(int code) {
    Image img = uniform(1, 1, code / 255.0f);
    cm().to_scene_linear(img, "srgb_tx");
    return img.rgb[0];
}

TEST(Metrics, IdenticalImagesAreZeroWithInfinitePsnr) {
    const Image a = gradient(8, 6);
    const Metrics m = compare_images(a, a, cm());
    EXPECT_EQ(m.mean_abs, 0);
    EXPECT_EQ(m.max_abs, 0);
    EXPECT_EQ(m.rmse, 0);
    EXPECT_TRUE(std::isinf(m.psnr) && m.psnr > 0);
    EXPECT_EQ(m.frac_over_1_255, 0);
    EXPECT_EQ(m.nonfinite, 0u);
    EXPECT_EQ(m.de2000_mean, 0);
    EXPECT_EQ(m.de2000_p95, 0);
    EXPECT_EQ(m.de2000_max, 0);
    const nlohmann::json j = to_json(m);
    EXPECT_TRUE(j["psnr"].is_null());
    EXPECT_EQ(j["rmse"].get<double>(), 0.0);
    EXPECT_EQ(j["de2000_mean"].get<double>(), 0.0);
}

TEST(Metrics, Ciede2000SmallPerturbationIsSmallAndPositive) {
    const Image a = gradient(16, 12);
    Image b = a;
    for (std::size_t i = 1; i < b.rgb.size(); i += 3)
        b.rgb[i] *= 1.01f;  // 1 % more green everywhere
    const Metrics m = compare_images(a, b, cm());
    EXPECT_GT(m.de2000_mean, 0);
    EXPECT_LT(m.de2000_mean, 1.0);  // below a just-noticeable difference
    EXPECT_LE(m.de2000_mean, m.de2000_max);
    EXPECT_LE(m.de2000_p95, m.de2000_max);
    EXPECT_GT(m.de2000_p95, 0);
}

TEST(Metrics, Ciede2000IsOfTheDisplayedClampedColours) {
    // Both sides above 1 display as the same white; negative values as black.
    Image a(2, 1), b(2, 1);
    a.set(0, 0, {2.0f, 1.5f, 1.0f});
    b.set(0, 0, {5.0f, 3.0f, 1.2f});
    a.set(1, 0, {-0.5f, 0.0f, -1.0f});
    b.set(1, 0, {0.0f, -2.0f, 0.0f});
    const Metrics m = compare_images(a, b, cm());
    EXPECT_GT(m.mean_abs, 0);
    EXPECT_EQ(m.de2000_max, 0);
}

// Lab as compare_images takes it: OCIO to CIE XYZ, then the CIE formula.
glm::dvec3 lab_of(glm::dvec3 rgb) {
    auto xyz = [](glm::dvec3 c) {
        Image img(1, 1);
        img.set(0, 0, glm::vec3(c));
        cm().convert(img, "scene_linear", "cie_xyz_d65_interchange");
        return glm::dvec3(img.at(0, 0));
    };
    return xyz_to_lab(xyz(rgb), xyz({1, 1, 1}));
}

TEST(Metrics, Ciede2000PercentileIsNearestRankOverFinitePixels) {
    // 21 pixels, one non-finite: the 20 finite ones have distinct differences, and the nearest
    // rank 95th percentile of 20 values is the 19th smallest.
    Image a(21, 1), b(21, 1);
    std::vector<double> want;
    for (int x = 0; x < 20; ++x) {
        const float v = 0.3f, d = 0.002f * float(x + 1);
        a.set(x, 0, {v, v, v});
        b.set(x, 0, {v + d, v, v - d});
        want.push_back(ciede2000(lab_of({v, v, v}), lab_of({v + d, v, v - d})));
    }
    b.rgb[b.index(20, 0)] = std::numeric_limits<float>::quiet_NaN();
    const Metrics m = compare_images(a, b, cm());
    EXPECT_EQ(m.nonfinite, 1u);
    std::sort(want.begin(), want.end());
    double sum = 0;
    for (double w : want)
        sum += w;
    EXPECT_NEAR(m.de2000_mean, sum / 20, 1e-12);
    EXPECT_EQ(m.de2000_p95, want[18]);
    EXPECT_EQ(m.de2000_max, want[19]);
    EXPECT_TRUE(std::isfinite(m.de2000_mean));
}

TEST(Metrics, KnownErrorsAndPsnr) {
    const Image a = uniform(4, 4, 0.5f);
    Image b = a;
    for (float& v : b.rgb)
        v = 0.5f + 0.01f;
    const Metrics m = compare_images(a, b, cm());
    EXPECT_NEAR(m.mean_abs, 0.01, 1e-7);
    EXPECT_NEAR(m.max_abs, 0.01, 1e-7);
    EXPECT_NEAR(m.rmse, 0.01, 1e-7);
    EXPECT_NEAR(m.psnr, 40.0, 1e-4);  // 20 log10(1 / 0.01), peak 1

    // One value of 4 raises the peak to 4: PSNR over a 0.5 difference in 1 of 12 values.
    Image c = uniform(2, 2, 0.0f), d = c;
    c.rgb[5] = 4.0f;
    d.rgb[5] = 3.5f;
    const Metrics hdr = compare_images(c, d, cm());
    const double rmse = std::sqrt(0.25 / 12);
    EXPECT_NEAR(hdr.rmse, rmse, 1e-12);
    EXPECT_NEAR(hdr.mean_abs, 0.5 / 12, 1e-12);
    EXPECT_NEAR(hdr.psnr, 20 * std::log10(4.0 / rmse), 1e-9);
    EXPECT_EQ(hdr.max_x, 1);  // value 5 is pixel 1, channel 2
    EXPECT_EQ(hdr.max_y, 0);
}

TEST(Metrics, MaxLocation) {
    const Image a = gradient(7, 5);
    Image b = a;
    b.rgb[b.index(2, 3) + 1] += 0.25f;
    b.rgb[b.index(5, 1)] += 0.1f;
    const Metrics m = compare_images(a, b, cm());
    EXPECT_NEAR(m.max_abs, 0.25, 1e-6);
    EXPECT_EQ(m.max_x, 2);
    EXPECT_EQ(m.max_y, 3);
}

TEST(Metrics, EightBitRuleOneCodeIsNotOverTwoCodesIs) {
    Image a(4, 1), b(4, 1);
    const float c100 = linear_for_code(100), c101 = linear_for_code(101),
                c102 = linear_for_code(102);
    a.set(0, 0, {c100, c100, c100});
    b.set(0, 0, {c101, c100, c100});  // one code: not over
    a.set(1, 0, {c100, c100, c100});
    b.set(1, 0, {c100, c102, c100});  // two codes in one channel: over
    a.set(2, 0, {2.0f, 0, 0});
    b.set(2, 0, {5.0f, 0, 0});  // both clamp to 255: not over, though far apart linearly
    a.set(3, 0, {0.3f, 0.3f, 0.3f});
    b.set(3, 0, {0.3f, 0.3f, 0.3f});
    const Metrics m = compare_images(a, b, cm());
    EXPECT_DOUBLE_EQ(m.frac_over_1_255, 0.25);
    EXPECT_NEAR(m.max_abs, 3.0, 1e-9);
}

TEST(Metrics, NonFinitePixelsAreCountedAndPoisonTheMeans) {
    const Image a = gradient(4, 3);
    Image b = a;
    b.rgb[b.index(1, 2)] = std::numeric_limits<float>::quiet_NaN();
    Image a2 = a;
    a2.rgb[a2.index(3, 0) + 2] = std::numeric_limits<float>::infinity();
    const Metrics m = compare_images(a2, b, cm());
    EXPECT_EQ(m.nonfinite, 2u);
    EXPECT_TRUE(std::isinf(m.mean_abs));
    EXPECT_TRUE(std::isinf(m.max_abs));
    EXPECT_TRUE(std::isinf(m.rmse));
    EXPECT_FALSE(m.psnr > 0);
    EXPECT_DOUBLE_EQ(m.frac_over_1_255, 2.0 / 12);
    EXPECT_EQ(m.max_x, 3);  // first non-finite pixel in scan order
    EXPECT_EQ(m.max_y, 0);
    // A threshold check written the obvious way cannot pass.
    EXPECT_FALSE(m.mean_abs <= 1e-3);
    const nlohmann::json j = to_json(m);
    for (const char* k : {"mean_abs", "max_abs", "rmse", "psnr"})
        EXPECT_TRUE(j[k].is_null()) << k;
    EXPECT_EQ(j["nonfinite"].get<int>(), 2);
}

TEST(Metrics, DefaultThresholdsRejectPerturbationButNotHalfRounding) {
    const Thresholds t;
    const Image native = gradient(32, 32);
    // POV-Ray's EXR is half: rounding alone must pass.
    const Metrics rounding = compare_images(native, round_to_half(native), cm());
    EXPECT_LE(rounding.mean_abs, t.max_mean_abs);
    EXPECT_LE(rounding.frac_over_1_255, t.max_frac_over_1_255);
    // A 5 % brighter 16x16 patch (a wrong coefficient in one object) must fail both gates.
    Image perturbed = round_to_half(native);
    for (int y = 8; y < 24; ++y)
        for (int x = 8; x < 24; ++x)
            perturbed.set(x, y, perturbed.at(x, y) * 1.05f);
    const Metrics bad = compare_images(native, perturbed, cm());
    EXPECT_GT(bad.mean_abs, t.max_mean_abs);
    EXPECT_GT(bad.frac_over_1_255, t.max_frac_over_1_255);
}

TEST(Metrics, SizeMismatchNamesBothSizes) {
    try {
        compare_images(Image(4, 3), Image(5, 3), cm());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("4x3"), std::string::npos) << msg;
        EXPECT_NE(msg.find("5x3"), std::string::npos) << msg;
    }
    EXPECT_THROW(heatmap(Image(2, 2), Image(2, 1), 0.01), InputError);
}

TEST(Metrics, JsonHasAllKeys) {
    const nlohmann::json j = to_json(compare_images(gradient(3, 3), uniform(3, 3, 0.5f), cm()));
    for (const char* k : {"mean_abs", "max_abs", "rmse", "psnr", "frac_over_1_255", "nonfinite",
                          "max_x", "max_y", "de2000_mean", "de2000_p95", "de2000_max"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j.size(), 11u);
    EXPECT_TRUE(j["psnr"].is_number());
}

TEST(Heatmap, ZeroBlackSaturatedWhiteNonFiniteMagenta) {
    Image a = uniform(5, 1, 0.5f), b = a;
    const double full = 4.0 / 255;
    b.rgb[3] += 0.02f * float(full);                     // pixel 1: tiny
    b.rgb[7] += 0.5f * float(full);                      // pixel 2: mid
    b.rgb[9] += 10.0f * float(full);                     // pixel 3: far beyond full scale
    b.rgb[12] = std::numeric_limits<float>::infinity();  // pixel 4
    const Image h = heatmap(a, b, full);
    ASSERT_EQ(h.width, 5);
    EXPECT_EQ(h.at(0, 0), glm::vec3(0, 0, 0));
    const glm::vec3 tiny = h.at(1, 0);
    EXPECT_GT(tiny.b, 0.2f);  // visible, and blue
    EXPECT_LT(tiny.r, 0.01f);
    const glm::vec3 mid = h.at(2, 0);
    EXPECT_GT(mid.g, mid.b);  // past blue, towards green/yellow
    EXPECT_EQ(h.at(3, 0), glm::vec3(1, 1, 1));
    EXPECT_EQ(h.at(4, 0), glm::vec3(1, 0, 1));
    for (float v : h.rgb) {
        EXPECT_GE(v, 0.0f);
        EXPECT_LE(v, 1.0f);
    }
    EXPECT_THROW(heatmap(a, b, 0), InputError);
}

TEST(Heatmap, RampPassesBlueGreenYellowRed) {
    // Error levels as fractions of full scale, and the hue that must dominate there.
    const double full = 0.01;
    const float levels[] = {0.2f, 0.45f, 0.65f, 0.85f};
    Image a = uniform(4, 1, 0.0f), b = a;
    for (int x = 0; x < 4; ++x)
        b.rgb[3 * x + 1] = levels[x] * float(full);
    const Image h = heatmap(a, b, full);
    const glm::vec3 blue = h.at(0, 0), green = h.at(1, 0), yellow = h.at(2, 0), red = h.at(3, 0);
    EXPECT_GT(blue.b, blue.g + blue.r);
    EXPECT_GT(green.g, green.r + green.b);
    EXPECT_GT(yellow.r, 0.9f);
    EXPECT_GT(yellow.g, 0.9f);
    EXPECT_LT(yellow.b, 0.1f);
    EXPECT_GT(red.r, 0.9f);
    EXPECT_LT(red.g + red.b, 0.1f);
}

}  // namespace
}  // namespace specula
