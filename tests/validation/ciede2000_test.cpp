// SPDX-License-Identifier: Apache-2.0
// CIEDE2000 against the published test data, its symmetry and zero, and the Rec.709 -> Lab
// conversion at white, black, 18 % grey and the red primary.
#include "validation/ciede2000.h"

#include <cmath>

#include <gtest/gtest.h>

#include "imaging/color.h"
#include "imaging/image.h"

namespace specula {
namespace {

struct Pair {
    glm::dvec3 lab1, lab2;
    double de00;
};

// All 34 pairs of Table 1 of Sharma, Wu, Dalal, "The CIEDE2000 color-difference formula:
// implementation notes, supplementary test data, and mathematical observations", Color Res.
// Appl. 30(1):21-30, 2005, with the published dE00 (4 decimals, kL = kC = kH = 1).
const Pair kSharma[] = {
    // 1-6: chroma and hue differences around the blue region, where R_T matters.
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    // 7-8: one colour achromatic (C' = 0): hue difference 0, mean hue = the other's hue.
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    // 9-12: hue difference just under / over 180 degrees: the wrap of dh' by -+360.
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    // 13-16: hues ~90 and ~270 (and 0 / 270): the mean hue's +-360 wrap, on both sides of
    // h1' + h2' = 360.
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    // 17-20: large differences.
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    // 21-34: the CIE technical report's examples.
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, MatchesSharmaWuDalalTable1) {
    int n = 0;
    for (const Pair& p : kSharma) {
        ++n;
        // The table's inputs are exact, its outputs rounded to 4 decimals.
        EXPECT_NEAR(ciede2000(p.lab1, p.lab2), p.de00, 1e-4) << "pair " << n;
    }
    EXPECT_EQ(n, 34);
}

TEST(Ciede2000, IsSymmetric) {
    // Exactly: every asymmetric term (dL', dC', dH') only changes sign, and they enter squared
    // or as the product dC' dH'.
    for (const Pair& p : kSharma)
        EXPECT_EQ(ciede2000(p.lab1, p.lab2), ciede2000(p.lab2, p.lab1));
}

TEST(Ciede2000, IdenticalColoursAreZero) {
    for (const Pair& p : kSharma) {
        EXPECT_EQ(ciede2000(p.lab1, p.lab1), 0.0);
        EXPECT_EQ(ciede2000(p.lab2, p.lab2), 0.0);
    }
    EXPECT_EQ(ciede2000({0, 0, 0}, {0, 0, 0}), 0.0);
    EXPECT_EQ(ciede2000({100, -0.0, -0.0}, {100, -0.0, -0.0}), 0.0);
}

TEST(Ciede2000, LightnessOnlyDifferenceAtMidGreyIsDeltaL) {
    // At L' mean 50 the lightness weight S_L is 1 and nothing else contributes.
    EXPECT_NEAR(ciede2000({49, 0, 0}, {51, 0, 0}), 2.0, 1e-12);
}

// Lab of a scene-linear colour the way the metrics take it: OCIO to CIE XYZ, then the formula.
glm::dvec3 lab_of(glm::dvec3 rgb) {
    static const ColorManager cm(SPECULA_DEFAULT_OCIO_CONFIG);
    auto xyz = [&](glm::dvec3 c) {
        Image img(1, 1);
        img.set(0, 0, glm::vec3(c));
        cm.convert(img, "scene_linear", "cie_xyz_d65_interchange");
        return glm::dvec3(img.at(0, 0));
    };
    return xyz_to_lab(xyz(rgb), xyz({1, 1, 1}));
}

// OCIO's CPU processor works in float32, so XYZ carries about 6e-8 relative error, which is
// about 1e-5 in L*, a* and b*: the tolerances below are that float bound, not the formula's.
constexpr double kFloatLab = 1e-5;

TEST(LabThroughOcio, WhiteBlackAndGrey) {
    const glm::dvec3 white = lab_of({1, 1, 1});
    EXPECT_NEAR(white.x, 100, kFloatLab);
    EXPECT_NEAR(white.y, 0, kFloatLab);
    EXPECT_NEAR(white.z, 0, kFloatLab);

    const glm::dvec3 black = lab_of({0, 0, 0});
    EXPECT_NEAR(black.x, 0, 1e-12);
    EXPECT_NEAR(black.y, 0, 1e-12);
    EXPECT_NEAR(black.z, 0, 1e-12);

    // 18 % grey: Y = 0.18, L* = 116 cbrt(0.18) - 16 = 49.496, neutral.
    const glm::dvec3 grey = lab_of({0.18, 0.18, 0.18});
    EXPECT_NEAR(grey.x, 116 * std::cbrt(0.18) - 16, kFloatLab);
    EXPECT_NEAR(grey.x, 49.496, 1e-3);
    EXPECT_NEAR(grey.y, 0, kFloatLab);
    EXPECT_NEAR(grey.z, 0, kFloatLab);

    // Below (6/29)^3 = 0.008856 the linear segment applies: L* = 903.3 Y.
    const glm::dvec3 dark = lab_of({0.001, 0.001, 0.001});
    EXPECT_NEAR(dark.x, 24389.0 / 27.0 * 0.001, kFloatLab);
}

TEST(LabThroughOcio, RedPrimary) {
    // The sRGB red primary is L*a*b* (53.24, 80.09, 67.20) under D65; this checks the primaries
    // part of the matrix, which white and grey alone do not.
    const glm::dvec3 red = lab_of({1, 0, 0});
    EXPECT_NEAR(red.x, 53.24, 0.01);
    EXPECT_NEAR(red.y, 80.09, 0.01);
    EXPECT_NEAR(red.z, 67.20, 0.01);
}

}  // namespace
}  // namespace specula
