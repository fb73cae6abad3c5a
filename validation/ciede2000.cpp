// SPDX-License-Identifier: Apache-2.0
// XYZ -> CIELAB, and CIEDE2000 written from the numbered equations of
// Sharma, Wu, Dalal (2005); the equation numbers below are the paper's.
#include "validation/ciede2000.h"

#include <cmath>
#include <numbers>

namespace specula {

namespace {

// CIE 1976 companding: cube root above (6/29)^3, the linear segment below, which meets it
// with equal value and slope so that near-black colours have a finite, smooth Lab.
double lab_f(double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

constexpr double kDeg = std::numbers::pi / 180.0;

double pow7(double v) {
    const double v2 = v * v;
    return v2 * v2 * v2 * v;
}

// Hue angle in degrees in [0, 360); 0 for the achromatic case (eq. 7). The explicit test also
// keeps atan2(-0, -0) = -180 out of the result.
double hue_deg(double b, double a) {
    if (a == 0 && b == 0) return 0;
    const double h = std::atan2(b, a) / kDeg;
    return h < 0 ? h + 360 : h;
}

}  // namespace

glm::dvec3 xyz_to_lab(glm::dvec3 xyz, glm::dvec3 white) {
    const double fx = lab_f(xyz.x / white.x), fy = lab_f(xyz.y / white.y),
                 fz = lab_f(xyz.z / white.z);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double ciede2000(glm::dvec3 lab1, glm::dvec3 lab2) {
    const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
    const double L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
    constexpr double k25_7 = 6103515625.0;  // 25^7

    // Step 1: a' stretches the a axis near the neutral axis, where CIELAB hue is poorly
    // scaled (eqs. 2-7).
    const double C1 = std::hypot(a1, b1), C2 = std::hypot(a2, b2);
    const double Cbar7 = pow7((C1 + C2) / 2);
    const double G = 0.5 * (1 - std::sqrt(Cbar7 / (Cbar7 + k25_7)));
    const double a1p = (1 + G) * a1, a2p = (1 + G) * a2;
    const double C1p = std::hypot(a1p, b1), C2p = std::hypot(a2p, b2);
    const double h1p = hue_deg(b1, a1p), h2p = hue_deg(b2, a2p);

    // Step 2: differences; the hue difference is taken the short way round the circle, and is
    // 0 when either colour is achromatic (its hue is undefined) (eqs. 8-11).
    const double dLp = L2 - L1;
    const double dCp = C2p - C1p;
    const double CpProd = C1p * C2p;
    double dhp = 0;
    if (CpProd != 0) {
        dhp = h2p - h1p;
        if (dhp > 180)
            dhp -= 360;
        else if (dhp < -180)
            dhp += 360;
    }
    const double dHp = 2 * std::sqrt(CpProd) * std::sin(dhp / 2 * kDeg);

    // Step 3: weights at the pair's mean L', C' and h' (eqs. 12-22). The mean hue is also
    // taken the short way round; with an achromatic colour it is the other colour's hue.
    const double Lbarp = (L1 + L2) / 2;
    const double Cbarp = (C1p + C2p) / 2;
    double hbarp = h1p + h2p;
    if (CpProd != 0) {
        if (std::abs(h1p - h2p) <= 180)
            hbarp = (h1p + h2p) / 2;
        else if (h1p + h2p < 360)
            hbarp = (h1p + h2p + 360) / 2;
        else
            hbarp = (h1p + h2p - 360) / 2;
    }
    const double T = 1 - 0.17 * std::cos((hbarp - 30) * kDeg) + 0.24 * std::cos(2 * hbarp * kDeg) +
                     0.32 * std::cos((3 * hbarp + 6) * kDeg) -
                     0.20 * std::cos((4 * hbarp - 63) * kDeg);
    const double dtheta = 30 * std::exp(-std::pow((hbarp - 275) / 25, 2));
    const double Cbarp7 = pow7(Cbarp);
    const double RC = 2 * std::sqrt(Cbarp7 / (Cbarp7 + k25_7));
    const double Lm50sq = (Lbarp - 50) * (Lbarp - 50);
    const double SL = 1 + 0.015 * Lm50sq / std::sqrt(20 + Lm50sq);
    const double SC = 1 + 0.045 * Cbarp;
    const double SH = 1 + 0.015 * Cbarp * T;
    const double RT = -std::sin(2 * dtheta * kDeg) * RC;

    constexpr double kL = 1, kC = 1, kH = 1;
    const double tL = dLp / (kL * SL), tC = dCp / (kC * SC), tH = dHp / (kH * SH);
    return std::sqrt(tL * tL + tC * tC + tH * tH + RT * tC * tH);
}

}  // namespace specula
