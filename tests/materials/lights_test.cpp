// SPDX-License-Identifier: Apache-2.0
// Attenuation, the two spotlight models, area-light sample weights and the lights' parameter
// checks, against closed forms.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/model/area_weights.h"
#include "materials/model/attenuation.h"
#include "materials/model/registry.h"
#include "materials/model/spot_falloff.h"
#include "sceneio/scene_json.h"
#include "translator/conventions.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

TEST(Attenuation, FadeAtZeroAndFarAndAtItsDistance) {
    Attenuation a;
    a.fade_distance = 4;
    a.fade_power = 2;
    EXPECT_FLOAT_EQ(a.factor(0), 2.0f);  // 2 / (1 + 0)
    EXPECT_FLOAT_EQ(a.factor(4), 1.0f);  // 2 / (1 + 1)
    EXPECT_FLOAT_EQ(a.factor(8), 0.4f);  // 2 / (1 + 4)
    EXPECT_LT(a.factor(1e4f), 1e-6f);    // ~ 2 (4/1e4)^2 = 3.2e-7
}

TEST(Attenuation, ClassicAtZeroAndFar) {
    Attenuation a;
    a.a0 = 0.5;
    a.a1 = 0.25;
    a.a2 = 0.125;
    EXPECT_FLOAT_EQ(a.factor(0), 2.0f);  // 1 / a0
    EXPECT_FLOAT_EQ(a.factor(2), 1.0f / (0.5f + 0.5f + 0.5f));
    EXPECT_LT(a.factor(1e4f), 1e-7f);  // ~ 1 / (0.125 d^2) = 8e-8
}

TEST(Attenuation, NoneIsOne) {
    EXPECT_EQ(Attenuation().factor(0), 1.0f);
    EXPECT_EQ(Attenuation().factor(1e6f), 1.0f);
}

// The translator's fade must give the same factor as the classic form it replaces.
TEST(PovFade, ClassicSinglePowerBecomesAnEquivalentFade) {
    for (int p = 1; p <= 2; ++p) {
        Attenuation a;
        a.a0 = 0.7;
        (p == 1 ? a.a1 : a.a2) = 0.3;
        const auto f = pov_fade(a);
        ASSERT_TRUE(f.has_value());
        EXPECT_EQ(f->power, p);
        for (double d : {0.0, 0.5, 1.0, 3.0, 10.0, 100.0}) {
            const double pov = f->color_scale * 2.0 / (1.0 + std::pow(d / f->distance, f->power));
            EXPECT_NEAR(pov, 1.0 / (a.a0 + a.a1 * d + a.a2 * d * d), 1e-12)
                << "p " << p << " d " << d;
        }
    }
}

TEST(PovFade, WhatPovRayCannotExpressIsRefused) {
    Attenuation both;
    both.a1 = 0.1;
    both.a2 = 0.1;
    EXPECT_FALSE(pov_fade(both).has_value());
    Attenuation inverse_square;
    inverse_square.a0 = 0;
    inverse_square.a2 = 1;
    EXPECT_FALSE(pov_fade(inverse_square).has_value());
    Attenuation fade_and_linear;
    fade_and_linear.fade_distance = 2;
    fade_and_linear.fade_power = 1;
    fade_and_linear.a1 = 0.5;
    EXPECT_FALSE(pov_fade(fade_and_linear).has_value());
    Attenuation constant;
    constant.a0 = 4;
    ASSERT_TRUE(pov_fade(constant).has_value());
    EXPECT_EQ(pov_fade(constant)->color_scale, 0.25);
    EXPECT_EQ(pov_fade(constant)->power, 0);
}

TEST(SpotFalloff, WarnCutsOffAtTheConeEdge) {
    const float cc = cos_degrees(25);
    const float inside = std::cos(24.99f * float(M_PI) / 180.0f);
    EXPECT_FLOAT_EQ(warn_spot_factor(cc, cc, 20), std::pow(cc, 20.0f));  // on the edge: lit
    EXPECT_FLOAT_EQ(warn_spot_factor(inside, cc, 20), std::pow(inside, 20.0f));
    EXPECT_EQ(warn_spot_factor(std::nextafter(cc, 0.0f), cc, 20), 0.0f);  // just outside
    EXPECT_EQ(warn_spot_factor(1.0f, cc, 20), 1.0f);                      // on the axis
    EXPECT_EQ(warn_spot_factor(-0.5f, cos_degrees(90), 0), 0.0f);         // behind the light
}

TEST(SpotFalloff, PovSpotlightSmoothstepBetweenRadiusAndFalloff) {
    const float cr = cos_degrees(12), cf = cos_degrees(22);
    EXPECT_FLOAT_EQ(pov_spot_factor(cr, cr, cf, 4), std::pow(cr, 4.0f));
    EXPECT_FLOAT_EQ(pov_spot_factor(cf, cr, cf, 4), 0.0f);
    const float mid = 0.5f * (cr + cf);  // s = 1/2: smoothstep gives 1/2
    EXPECT_FLOAT_EQ(pov_spot_factor(mid, cr, cf, 0), 0.5f);
    EXPECT_FLOAT_EQ(pov_spot_factor(mid, cr, cf, 3), 0.5f * std::pow(mid, 3.0f));
}

// Where the models coincide (radius = falloff = cut-off, tightness = exponent) they agree,
// which is what lets the translator express Warn's light as a POV-Ray spotlight.
TEST(SpotFalloff, WarnEqualsPovSpotlightWithEqualRadiusAndFalloff) {
    for (float cutoff : {5.0f, 25.0f, 60.0f, 90.0f})
        for (float p : {0.0f, 1.0f, 20.0f, 300.0f}) {
            const float cc = cos_degrees(cutoff);
            for (int i = -100; i <= 1000; ++i) {
                const float c = i / 1000.0f;
                EXPECT_EQ(warn_spot_factor(c, cc, p), pov_spot_factor(c, cc, cc, p))
                    << "cutoff " << cutoff << " p " << p << " cos " << c;
            }
        }
}

TEST(AreaLightWeights, PovRaysRecursiveHalving) {
    using V = std::vector<double>;
    EXPECT_EQ(area_light_weights(1), V({1}));
    EXPECT_EQ(area_light_weights(2), V({0.5, 0.5}));
    EXPECT_EQ(area_light_weights(3), V({0.25, 0.5, 0.25}));
    EXPECT_EQ(area_light_weights(4), V({0.25, 0.25, 0.25, 0.25}));
    EXPECT_EQ(area_light_weights(5), V({0.125, 0.25, 0.25, 0.25, 0.125}));
    EXPECT_EQ(area_light_weights(6), V({0.125, 0.25, 0.125, 0.125, 0.25, 0.125}));
    for (int n = 1; n <= 64; ++n) {
        const V w = area_light_weights(n);
        EXPECT_DOUBLE_EQ(std::accumulate(w.begin(), w.end(), 0.0), 1.0) << n;
    }
}

std::string scene_with_light(const std::string& light) {
    return R"({"lights": [)" + light + R"(], "materials": {"m": {"lambert": {}}},
      "objects": [{"type": "sphere", "radius": 1, "center": [0, 0, -5], "material": "m"}]})";
}

void expect_error(const std::string& light, const std::string& message) {
    try {
        load_scene_text(scene_with_light(light), "l.json");
        ADD_FAILURE() << "accepted: " << light;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
}

TEST(LightParameters, BadValuesNameTheParameter) {
    expect_error(R"({"type": "point", "fade_distance": -1})",
                 "l.json: /lights/0/fade_distance: expected a number >= 0, got -1");
    expect_error(R"({"type": "point", "atten_a0": 0})", "l.json: /lights/0/atten_a0: expected");
    expect_error(R"({"type": "spot", "falloff": 95})",
                 "l.json: /lights/0/falloff: expected a number in [0, 90], got 95");
    expect_error(R"({"type": "spot", "radius": 40, "falloff": 30})",
                 "l.json: /lights/0/falloff: expected falloff >= radius");
    expect_error(R"({"type": "warn_spot", "cutoff": 0})",
                 "l.json: /lights/0/cutoff: expected a number in (0, 90], got 0");
    expect_error(R"({"type": "warn_spot", "point_at": [0, 0, 0]})",
                 "l.json: /lights/0/point_at: expected a point different from position");
    expect_error(R"({"type": "area", "samples1": 0})",
                 "l.json: /lights/0/samples1: expected an integer in [1, 64], got 0");
    expect_error(R"({"type": "area", "samples2": 2.5})", "l.json: /lights/0/samples2");
    expect_error(R"({"type": "area", "axis1": [0, 0, 0]})", "l.json: /lights/0/axis1");
}

TEST(LightExport, InexpressibleAttenuationIsRefusedNotDropped) {
    const Scene s = load_scene_text(
        scene_with_light(R"({"type": "point", "atten_a1": 0.1, "atten_a2": 0.1})"), "l.json");
    try {
        export_povray(s);
        ADD_FAILURE() << "exported";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("l.json: /lights/0: attenuation"), std::string::npos)
            << e.what();
    }
}

TEST(LightExport, ClassicAttenuationAndSpotsBecomePovRayKeywords) {
    const std::string pov = export_povray(load_scene_text(
        scene_with_light(R"({"type": "point", "color": [1, 1, 1], "atten_a0": 0.5, "atten_a2": 2},
          {"type": "warn_spot", "cutoff": 25, "exponent": 20},
          {"type": "area", "samples1": 3, "samples2": 5, "jitter": true})"),
        "l.json"));
    // fd = sqrt(0.5 / 2) = 0.5, colour * 1/(2 * 0.5) = 1.
    EXPECT_NE(pov.find("color rgb <1, 1, 1>\n  fade_distance 0.5 fade_power 2"), std::string::npos)
        << pov;
    EXPECT_NE(pov.find("radius 25\n  falloff 25\n  tightness 20"), std::string::npos) << pov;
    EXPECT_NE(pov.find("area_light <1, 0, 0>, <0, 0, -1>, 3, 5\n  jitter"), std::string::npos)
        << pov;
}

}  // namespace
}  // namespace specula
