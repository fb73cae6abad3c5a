// SPDX-License-Identifier: Apache-2.0
// The report's pieces that are not HTML: margins and order, families, heat-map scales, the
// over-1/255 mask, the signed difference and the viewer's pixel data.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "report/report.h"
#include "report/viewer_data.h"
#include "validation/diff_images.h"

namespace specula {
namespace {

const ColorManager& cm() {
    static const ColorManager instance(SPECULA_DEFAULT_OCIO_CONFIG);
    return instance;
}

Comparison cmp(double mean, double frac, double max_mean, double max_frac) {
    Comparison c;
    c.present = true;
    c.metrics.mean_abs = mean;
    c.metrics.frac_over_1_255 = frac;
    c.thresholds.max_mean_abs = max_mean;
    c.thresholds.max_frac_over_1_255 = max_frac;
    return c;
}

TEST(Margin, IsTheWorstMetricAsAShareOfItsThreshold) {
    EXPECT_DOUBLE_EQ(threshold_use(cmp(5e-4, 0.0, 1e-3, 1e-3)), 0.5);
    EXPECT_DOUBLE_EQ(threshold_use(cmp(1e-4, 3e-3, 1e-3, 1e-3)), 3.0);
    EXPECT_EQ(threshold_use(cmp(0, 0, 0, 0)), 0.0);  // 0 of a zero threshold: exact
    EXPECT_TRUE(std::isinf(threshold_use(cmp(0, 0.5, 1e-3, 0))));
    Comparison nonfinite = cmp(0, 0, 1, 1);
    nonfinite.metrics.nonfinite = 1;
    EXPECT_TRUE(std::isinf(threshold_use(nonfinite)));
    EXPECT_TRUE(std::isnan(threshold_use(Comparison{})));

    CaseReport c;
    EXPECT_TRUE(std::isnan(case_margin(c)));
    c.native_vs_povray = cmp(2e-4, 0, 1e-3, 1e-3);
    c.native_vs_reference = cmp(0, 0.4, 1, 0.5);
    EXPECT_DOUBLE_EQ(case_margin(c), 0.8);
}

TEST(Order, ErrorsThenFailuresThenPassesEachByMargin) {
    std::vector<CaseReport> cases(6);
    const char* names[] = {"p_small", "f_small", "e_one", "p_big", "f_big", "p_none"};
    const char* status[] = {"pass", "fail", "error", "pass", "fail", "pass"};
    const double use[] = {0.1, 1.5, -1, 0.9, 40, -1};  // -1: not compared
    for (int i = 0; i < 6; ++i) {
        cases[i].name = names[i];
        cases[i].status = status[i];
        if (use[i] >= 0) cases[i].native_vs_povray = cmp(use[i] * 1e-3, 0, 1e-3, 1e-3);
    }
    std::vector<std::string> got;
    for (const CaseReport* c : report_order(cases))
        got.push_back(c->name);
    EXPECT_EQ(
        got, (std::vector<std::string>{"e_one", "f_big", "f_small", "p_big", "p_small", "p_none"}));
}

TEST(Family, IsThePrefixBeforeTheFirstUnderscore) {
    EXPECT_EQ(case_family("tex_checker_far"), "tex");
    EXPECT_EQ(case_family("mesh_bunny"), "mesh");
    EXPECT_EQ(case_family("nounderscore"), "nounderscore");
    EXPECT_EQ(case_family("_hidden"), "_hidden");
}

TEST(Heatmap, ScaleIsARoundNumberAtOrAboveTheMaximum) {
    EXPECT_DOUBLE_EQ(heatmap_scale(0.0189), 0.02);
    EXPECT_DOUBLE_EQ(heatmap_scale(0.02), 0.02);
    EXPECT_DOUBLE_EQ(heatmap_scale(0.021), 0.05);
    EXPECT_DOUBLE_EQ(heatmap_scale(0.07), 0.1);
    EXPECT_DOUBLE_EQ(heatmap_scale(3.0), 5.0);
    EXPECT_DOUBLE_EQ(heatmap_scale(0.0), kMinHeatmapScale);
    EXPECT_DOUBLE_EQ(heatmap_scale(std::numeric_limits<double>::infinity()), kMinHeatmapScale);
}

TEST(Heatmap, ColourBarIsTheHeatmapRamp) {
    const Image bar = heatmap_colorbar(5, 2);
    Image a(5, 1), b(5, 1);
    for (int x = 0; x < 5; ++x)
        a.set(x, 0, glm::vec3(0.25f * float(x)));
    const Image ref = heatmap(a, b, 1.0);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 5; ++x)
            EXPECT_EQ(bar.at(x, y), ref.at(x, 0)) << x << "," << y;
    EXPECT_EQ(bar.at(0, 0), glm::vec3(0.0f));          // exactly equal: black
    EXPECT_EQ(bar.at(4, 0), glm::vec3(1.0f));          // full scale: white
    EXPECT_THROW(heatmap_colorbar(1, 1), InputError);  // a bar needs two ends
}

TEST(DiffImages, MaskMarksPixelsOffByMoreThanOneCode) {
    Image a(3, 1), b(3, 1);
    a.set(0, 0, glm::vec3(0.5f));
    b.set(0, 0, glm::vec3(0.5f));
    a.set(1, 0, glm::vec3(0.5f));
    b.set(1, 0, glm::vec3(0.5f, 0.5f, 0.52f));  // several 8-bit steps in blue
    a.set(2, 0, glm::vec3(std::numeric_limits<float>::quiet_NaN()));
    const Image m = over_1_255_mask(a, b, cm());
    EXPECT_EQ(m.at(0, 0), glm::vec3(0.0f));
    EXPECT_EQ(m.at(1, 0), glm::vec3(1.0f));
    EXPECT_EQ(m.at(2, 0), glm::vec3(1.0f, 0.0f, 1.0f));
    EXPECT_NEAR(max_finite_difference(a, b), 0.02, 1e-6);  // the NaN pixel is left out
}

TEST(DiffImages, SignedDifferenceKeepsTheSign) {
    Image a(1, 1), b(1, 1);
    a.set(0, 0, {0.25f, 0.5f, 1.0f});
    b.set(0, 0, {0.5f, 0.5f, 0.75f});
    EXPECT_EQ(signed_difference(a, b).at(0, 0), glm::vec3(-0.25f, 0.0f, 0.25f));
    EXPECT_THROW(signed_difference(a, Image(2, 1)), InputError);
}

TEST(ViewerData, Base64MatchesRfc4648Vectors) {
    auto b64 = [](const char* s) {
        return base64(reinterpret_cast<const unsigned char*>(s), std::strlen(s));
    };
    EXPECT_EQ(b64(""), "");
    EXPECT_EQ(b64("f"), "Zg==");
    EXPECT_EQ(b64("fo"), "Zm8=");
    EXPECT_EQ(b64("foo"), "Zm9v");
    EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

TEST(ViewerData, PixelScriptCarriesLittleEndianFloats) {
    Image a(1, 1), b(2, 1);
    a.set(0, 0, {1.0f, 0.0f, -2.0f});
    // 1.0f = 00 00 80 3f, 0.0f = 0, -2.0f = 00 00 00 c0 (little-endian bytes).
    const unsigned char bytes[] = {0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0xc0};
    const std::string want = "speculaPixels(\"a \\\"b\\\"\", 1, 1, {\"native\":\"" +
                             base64(bytes, sizeof bytes) + "\"});\n";
    EXPECT_EQ(pixel_script("a \"b\"", {{"native", &a}}), want);
    EXPECT_THROW(pixel_script("x", {{"native", &a}, {"povray", &b}}), InputError);
}

}  // namespace
}  // namespace specula
