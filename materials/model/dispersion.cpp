// SPDX-License-Identifier: Apache-2.0
// The integrated hue table of POV-Ray's dispersion, generated rather than copied (POV-Ray's
// own is a literal table in AGPL code; docs/povray-semantics.md 6.1 gives the measurements).
//
// POV-Ray 3.7's table comes from the hue formula of its earlier versions: each channel a
// clipped downward parabola in a spectral coordinate h that runs from 0.03 (violet) to 0.964
// (red), red with a second, small bump at the violet end. The generator reproduced here
// samples that formula at the table's 74 wavelengths (375 to 740 nm every 5 nm, h linear in
// the index), sums the samples cumulatively, divides each channel by its total and rounds to
// four decimals. The resulting 222 values equal POV-Ray's entry for entry; no gamma is applied
// to the formula's values (any power other than 1 moves entries by up to 0.07).
#include "materials/model/dispersion.h"

#include <algorithm>

namespace specula {

namespace {

// The old per-band hue at spectral coordinate h in [0.03, 0.964]: peaks at h = 0.28 (blue),
// 0.57 (green) and 0.75 (red), negative parts cut to 0; red falls back to its violet bump
// where its main parabola is negative.
std::array<double, 3> formula_hue(double h) {
    const auto sq = [](double x) { return x * x; };
    const double blue = std::max(0.0, 0.98 * (1.0 - sq(4.0 * (h - 0.28))));
    const double green = std::max(0.0, 0.97 * (1.1 - sq(4.5 * (h - 0.57))));
    double red = 1.15 - sq(5.0 * (h - 0.75));
    if (red < 0.0) red = std::max(0.0, 0.12 - sq(4.0 * (h - 0.12)));
    return {red, green, blue};
}

HueTable generate_hue_table() {
    constexpr double kLowest = 0.03, kSpan = 0.934;  // h at the first entry, and its rise
    std::array<std::array<double, 3>, kHueTableSize> sums{};
    std::array<double, 3> running{0.0, 0.0, 0.0};
    for (int j = 0; j < kHueTableSize; ++j) {
        const std::array<double, 3> hue =
            formula_hue(kLowest + kSpan * double(j) / double(kHueTableSize - 1));
        for (int c = 0; c < 3; ++c)
            sums[std::size_t(j)][std::size_t(c)] = running[std::size_t(c)] += hue[std::size_t(c)];
    }
    HueTable table{};
    for (int j = 0; j < kHueTableSize; ++j)
        for (std::size_t c = 0; c < 3; ++c) {
            // Four decimals, then float: what a literal such as 0.0404 in a float table holds.
            // No entry lies within 9e-7 of a rounding boundary: double's sums decide alike.
            const double share = sums[std::size_t(j)][c] / running[c];
            table[std::size_t(j)][c] = float(std::round(share * 1e4) / 1e4);
        }
    return table;
}

}  // namespace

const HueTable& hue_integral_table() {
    static const HueTable table = generate_hue_table();
    return table;
}

glm::vec3 hue_integral(double wavelength) {
    const HueTable& t = hue_integral_table();
    double offset =
        std::clamp((wavelength - kHueTableBase) / kHueTableStep, 0.0, double(kHueTableSize - 1));
    const int i = std::min(int(offset), kHueTableSize - 2);
    offset -= i;
    glm::vec3 v;
    for (std::size_t c = 0; c < 3; ++c)
        v[int(c)] =
            float((1.0 - offset) * t[std::size_t(i)][c]) + float(offset * t[std::size_t(i) + 1][c]);
    return v;
}

glm::vec3 band_hue(const SpectralBand& band) {
    // The edges are float sums, as POV-Ray's; the scale is a double, each product a float.
    const float half = band.bandwidth / 2.0f;
    const glm::vec3 rise =
        hue_integral(band.wavelength + half) - hue_integral(band.wavelength - half);
    const double scale = kSpectralWidth / double(band.bandwidth);
    return {float(rise.r * scale), float(rise.g * scale), float(rise.b * scale)};
}

}  // namespace specula
