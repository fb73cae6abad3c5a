// SPDX-License-Identifier: Apache-2.0
// POV-Ray's dispersion in the scene model: the bands' wavelengths and indices, the generated
// hue table and the hues' sums, the material keys' checks (JSON and the builder), the facet
// rule and the interior's SDL.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/model/dispersion.h"
#include "materials/params/builder.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

TEST(SpectralBand, BandsTileTheVisibleRangeVioletFirst) {
    for (int n : {2, 3, 7, 10, 64}) {
        for (int i = 0; i < n; ++i) {
            const SpectralBand b = spectral_band(i, n);
            EXPECT_FLOAT_EQ(b.wavelength, float(380.0 + 350.0 * (i + 0.5) / n)) << i << " of " << n;
            EXPECT_FLOAT_EQ(b.bandwidth, float(350.0 / n));
        }
    }
    // POV-Ray's default 7 bands: 50 nm wide, centred 405, 455, ..., 705 nm.
    EXPECT_EQ(spectral_band(0, 7).wavelength, 405.0f);
    EXPECT_EQ(spectral_band(3, 7).wavelength, 555.0f);
    EXPECT_EQ(spectral_band(6, 7).wavelength, 705.0f);
    EXPECT_EQ(spectral_band(6, 7).bandwidth, 50.0f);
    // The default band spans the whole range.
    EXPECT_EQ(SpectralBand{}.wavelength, 555.0f);
    EXPECT_EQ(SpectralBand{}.bandwidth, 350.0f);
}

TEST(SpectralBand, IndexIsIorTimesDispersionToTheBandsOffset) {
    // 555 nm keeps the index; the ends of the range move it by dispersion^(-+1/2).
    EXPECT_DOUBLE_EQ(band_ior(1.5, 1.15, 555.0f), 1.5);
    EXPECT_DOUBLE_EQ(band_ior(1.5, 1.15, 380.0f), 1.5 * std::sqrt(1.15));
    EXPECT_DOUBLE_EQ(band_ior(1.5, 1.15, 730.0f), 1.5 / std::sqrt(1.15));
    EXPECT_DOUBLE_EQ(band_ior(1.5, 1.02, 405.0f), 1.5 * std::pow(1.02, 150.0 / 350.0));
    // Dispersion 1 leaves every band at the material's index; below 1 violet bends least.
    EXPECT_DOUBLE_EQ(band_ior(1.33, 1.0, 400.0f), 1.33);
    EXPECT_LT(band_ior(1.5, 0.9, 400.0f), 1.5);
    // Float on the hot path follows the double form to float's precision.
    EXPECT_NEAR(band_ior(1.5f, 1.15f, 405.0f), band_ior(1.5, 1.15, 405.0f), 2e-7);
}

TEST(HueTable, RisesFromZeroToOneInFourDecimals) {
    const HueTable& t = hue_integral_table();
    for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(t.front()[c], 0.0f) << c;
        EXPECT_EQ(t.back()[c], 1.0f) << c;
        for (std::size_t j = 1; j < t.size(); ++j) {
            EXPECT_GE(t[j][c], t[j - 1][c]) << j << " " << c;
            // Each entry is a four-decimal number held as a float.
            const double scaled = double(t[j][c]) * 1e4;
            EXPECT_NEAR(scaled, std::round(scaled), 1e-3) << j << " " << c;
        }
    }
    // Red's small violet bump ends near 445 nm, green starts near 500 nm, blue is done by 570.
    const std::size_t at445 = (445 - 375) / 5, at495 = (495 - 375) / 5, at570 = (570 - 375) / 5;
    EXPECT_EQ(t[at445][0], t[at445 + 20][0]);
    EXPECT_EQ(t[at495][1], 0.0f);
    EXPECT_GT(t[at495 + 1][1], 0.0f);
    EXPECT_EQ(t[at570][2], 1.0f);
    EXPECT_LT(t[at570 - 1][2], 1.0f);
}

TEST(HueTable, InterpolatesLinearlyAndHoldsItsEnds) {
    const HueTable& t = hue_integral_table();
    const glm::vec3 mid = hue_integral(502.5);  // halfway between the 500 and 505 nm entries
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(mid[c], 0.5 * (t[25][std::size_t(c)] + t[26][std::size_t(c)]), 1e-7) << c;
    EXPECT_EQ(hue_integral(300.0), glm::vec3(0.0f));
    EXPECT_EQ(hue_integral(800.0), glm::vec3(1.0f));
    EXPECT_EQ(hue_integral(740.0), glm::vec3(1.0f));
}

TEST(BandHue, HuesOfAnyCountSumToTheRiseOverTheRange) {
    // The hues telescope: n bands sum to n (I(730) - I(380)), whatever n, up to float round-off.
    const glm::vec3 rise = hue_integral(730.0) - hue_integral(380.0);
    EXPECT_NEAR(rise.r, 0.9938, 1e-6);
    EXPECT_NEAR(rise.g, 1.0, 1e-6);
    EXPECT_NEAR(rise.b, 0.9962, 1e-6);
    // Where 350 / n is exact in float the band edges meet exactly; elsewhere they are float
    // sums, as POV-Ray's, and the hues telescope only to float's spacing at the edges.
    for (int n = 2; n <= 64; ++n) {
        const bool exact = float(350.0 / n) * float(n) == 350.0f && 350 % n == 0;
        glm::vec3 sum(0.0f);
        for (int i = 0; i < n; ++i)
            sum += band_hue(spectral_band(i, n));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(sum[c] / float(n), rise[c], exact ? 3e-7 : 1e-5)
                << "channel " << c << ", " << n << " bands";
    }
    // Seven bands: violet is mostly blue with a little red, the centre green, the last red.
    const glm::vec3 violet = band_hue(spectral_band(0, 7)), centre = band_hue(spectral_band(3, 7)),
                    red = band_hue(spectral_band(6, 7));
    EXPECT_GT(violet.b, violet.r);
    EXPECT_EQ(violet.g, 0.0f);
    EXPECT_GT(centre.g, centre.r);
    EXPECT_GT(centre.g, centre.b);
    EXPECT_EQ(red.b, 0.0f);
    EXPECT_EQ(red.g, 0.0f);
    EXPECT_GT(red.r, 1.0f);
}

std::string glass_scene(const std::string& keys) {
    return R"({"materials": {"m": {"ior": 1.5, )" + keys +
           R"(, "transparent": {"transmit": 0.9}}}, "objects": [{"type": "sphere", "radius": 1,
           "center": [0, 0, -5], "material": "m"}]})";
}

std::string load_error(const std::string& text) {
    try {
        load_scene_text(text, "d.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(DispersionKeys, OutOfRangeValuesNameTheirPointer) {
    EXPECT_EQ(load_error(glass_scene(R"("dispersion": 0)")),
              "d.json: /materials/m/dispersion: expected a number in (0, 1000], got 0");
    EXPECT_EQ(load_error(glass_scene(R"("dispersion": -1.1)")),
              "d.json: /materials/m/dispersion: expected a number in (0, 1000], got -1.1");
    EXPECT_EQ(load_error(glass_scene(R"("dispersion_samples": 1)")),
              "d.json: /materials/m/dispersion_samples: expected an integer in [2, 1024], got 1");
    EXPECT_EQ(load_error(glass_scene(R"("dispersion_samples": 2.5)")),
              "d.json: /materials/m/dispersion_samples: expected an integer in [2, 1024], got 2.5");
    const Scene s =
        load_scene_text(glass_scene(R"("dispersion": 1.15, "dispersion_samples": 3)"), "d.json");
    EXPECT_EQ(s.materials[0].dispersion, 1.15);
    EXPECT_EQ(s.materials[0].dispersion_samples, 3);
    const Scene plain = load_scene_text(glass_scene(R"("dispersion": 1)"), "d.json");
    EXPECT_EQ(plain.materials[0].dispersion_samples, kDefaultDispersionSamples);
}

TEST(DispersionKeys, TheBuilderChecksThemToo) {
    const auto build = [](double d, int samples) {
        return SceneBuilder()
            .material("glass", Material::none().ior(1.5).dispersion(d, samples))
            .sphere({0, 0, -5}, 1, "glass")
            .build();
    };
    EXPECT_EQ(build(1.02, 7).materials[0].dispersion, 1.02);
    try {
        build(0, 7);
        ADD_FAILURE() << "dispersion 0 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/dispersion: expected a number in (0, 1000], got 0"),
                  std::string::npos)
            << e.what();
    }
    try {
        build(1.1, 1);
        ADD_FAILURE() << "dispersion_samples 1 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "/dispersion_samples: expected an integer in [2, 1024], got 1"),
                  std::string::npos)
            << e.what();
    }
}

TEST(DispersionKeys, AFacetCannotChangeTheObjectsDispersion) {
    const std::string text = R"({"materials": {"glass": {"ior": 1.5, "dispersion": 1.1},
        "facet": {"ior": 1.5, "dispersion": 1.2}},
        "objects": [{"type": "box", "min": [-1, -1, -6], "max": [1, 1, -4], "material": "glass",
        "facets": [{"material": "facet", "depth": 0.01,
                    "polygons": [[[-0.5, -0.5, 1], [0.5, -0.5, 1], [0, 0.5, 1]]]}]}]})";
    EXPECT_EQ(load_error(text),
              "d.json: /objects/0/facets/0/material: material 'facet' disperses as 1.2 in 7 "
              "bands and the object's 'glass' as 1.1 in 7; a facet shades the surface, the "
              "object's interior stays its own, so expected the same dispersion and "
              "dispersion_samples");
}

TEST(DispersionExport, InteriorKeywordsWhereNotPovRaysDefaults) {
    const auto pov = [](const std::string& keys) {
        return export_povray(load_scene_text(glass_scene(keys), "d.json"));
    };
    const std::string both = pov(R"("dispersion": 1.15, "dispersion_samples": 3)");
    EXPECT_NE(both.find("#declare I_m = interior { ior 1.5 dispersion 1.15 dispersion_samples 3 }"),
              std::string::npos)
        << both;
    EXPECT_NE(pov(R"("dispersion": 1.02)").find("interior { ior 1.5 dispersion 1.02 }"),
              std::string::npos);
    // The count alone still matters: a dispersing solid inside this one splits light into the
    // larger of the two counts.
    EXPECT_NE(pov(R"("dispersion_samples": 12)").find("interior { ior 1.5 dispersion_samples 12 }"),
              std::string::npos);
    EXPECT_NE(pov(R"("dispersion": 1)").find("interior { ior 1.5 }"), std::string::npos);
}

}  // namespace
}  // namespace specula
