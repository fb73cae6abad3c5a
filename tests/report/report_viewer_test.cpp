// SPDX-License-Identifier: Apache-2.0
// The report's pieces that are not HTML: margins and order, families, heat-map scales, the
// over-1/255 mask, the signed difference and the viewer's pixel data.
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

// The images object of a pixels.js, as the page receives it.
nlohmann::json images_of(const std::string& script, int w, int h) {
    const std::string head = ", " + std::to_string(w) + ", " + std::to_string(h) + ", ";
    const std::size_t at = script.find(head);
    EXPECT_NE(at, std::string::npos) << script.substr(0, 200);
    EXPECT_EQ(script.substr(script.size() - 3), ");\n");
    return nlohmann::json::parse(
        script.substr(at + head.size(), script.size() - 3 - at - head.size()));
}

std::uint32_t bits(float f) {
    return std::bit_cast<std::uint32_t>(f);
}

TEST(ViewerData, EveryFloatReadsBackBitForBit) {
    const int w = 37, h = 11;
    Image native(w, h), povray(w, h), reference(w, h);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 2.0f);
    for (float& v : native.rgb)
        v = u(rng);
    const float special[] = {0.0f,
                             -0.0f,
                             std::numeric_limits<float>::denorm_min(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN(),
                             1e-8f,
                             -3.5f,
                             std::numeric_limits<float>::max()};
    for (std::size_t i = 0; i < std::size(special); ++i)
        native.rgb[5 * i] = special[i];
    povray = native;
    for (std::size_t i = 0; i < povray.rgb.size(); i += 3)
        povray.rgb[i] = std::nextafter(povray.rgb[i], 10.0f);  // one ulp off: a 1e-8 read-out
    reference = native;

    const std::string script =
        pixel_script("k", {{"native", &native}, {"povray", &povray}, {"reference", &reference}});
    EXPECT_EQ(script.rfind("speculaPixels(\"k\", 37, 11, {", 0), 0u) << script.substr(0, 80);
    const nlohmann::json images = images_of(script, w, h);
    EXPECT_EQ(images["native"]["codec"], "shuffle4-deflate");
    EXPECT_FALSE(images["native"].contains("xor"));
    EXPECT_EQ(images["povray"]["xor"], "native");
    EXPECT_EQ(images["reference"], nlohmann::json({{"same", "native"}}));  // stored once

    std::vector<std::pair<std::string, std::vector<float>>> done;
    for (const auto& [name, img] : {std::pair<std::string, const Image*>{"native", &native},
                                    {"povray", &povray},
                                    {"reference", &reference}}) {
        const std::vector<float> got =
            decode_pixel_image(images[name].dump(), img->rgb.size(), done);
        ASSERT_EQ(got.size(), img->rgb.size()) << name;
        for (std::size_t i = 0; i < got.size(); ++i)
            ASSERT_EQ(bits(got[i]), bits(img->rgb[i])) << name << " float " << i;
        done.emplace_back(name, got);
    }
}

TEST(ViewerData, NearCopiesCostLittle) {
    Image native(64, 64), povray(64, 64);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& v : native.rgb)
        v = u(rng);  // noise: the worst case for the native image itself
    povray = native;
    povray.rgb[100] += 0.25f;
    const nlohmann::json images =
        images_of(pixel_script("k", {{"native", &native}, {"povray", &povray}}), 64, 64);
    const std::size_t raw_b64 = (native.rgb.size() * 4 + 2) / 3 * 4;
    EXPECT_LT(images["native"]["data"].get<std::string>().size(), raw_b64);
    EXPECT_LT(images["povray"]["data"].get<std::string>().size(), raw_b64 / 50);
}

TEST(ViewerData, OlderBareBase64FormStillReads) {
    // 1.0f = 00 00 80 3f, 0.0f = 0, -2.0f = 00 00 00 c0 (little-endian bytes).
    const unsigned char bytes[] = {0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 0, 0xc0};
    const std::string value = nlohmann::json(base64(bytes, sizeof bytes)).dump();
    EXPECT_EQ(decode_pixel_image(value, 3, {}), (std::vector<float>{1.0f, 0.0f, -2.0f}));
    EXPECT_THROW(decode_pixel_image(value, 4, {}), InputError);
}

TEST(ViewerData, MismatchedOrMalformedIsAnInputError) {
    Image a(1, 1), b(2, 1);
    EXPECT_THROW(pixel_script("x", {{"native", &a}, {"povray", &b}}), InputError);
    EXPECT_THROW(decode_pixel_image(R"({"same": "povray"})", 3, {}), InputError);
    EXPECT_THROW(decode_pixel_image(R"({"codec": "shuffle4-deflate", "data": "AAAA"})", 3, {}),
                 InputError);
    EXPECT_THROW(decode_pixel_image(R"({"codec": "lzw", "data": ""})", 3, {}), InputError);
    // The key is a JSON string, quotes and all.
    EXPECT_EQ(
        pixel_script("a \"b\"", {{"native", &a}}).rfind("speculaPixels(\"a \\\"b\\\"\", 1, 1, ", 0),
        0u);
}

}  // namespace
}  // namespace specula
