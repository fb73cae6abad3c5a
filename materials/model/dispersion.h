// SPDX-License-Identifier: Apache-2.0
// POV-Ray's dispersion (docs/povray-semantics.md 6.1): a refracted ray of white light split
// into spectral bands, each refracted by its own index and weighed by its hue. The bands and
// their indices follow POV-Ray's arithmetic (float band limits, a double index); the hues come
// from an integrated hue table that Specula generates (dispersion.cpp) rather than copies.
#pragma once

#include <array>
#include <cmath>

#include <glm/vec3.hpp>

namespace specula {

/// The visible range POV-Ray splits into bands, in nm, and the wavelength whose index is the
/// material's own ior.
inline constexpr double kSpectralViolet = 380.0, kSpectralRed = 730.0;
inline constexpr double kSpectralWidth = kSpectralRed - kSpectralViolet;
inline constexpr double kSpectralCentre = (kSpectralViolet + kSpectralRed) / 2;

/// POV-Ray's interior defaults: no dispersion, and 7 bands when there is some.
inline constexpr double kDefaultDispersion = 1.0;
inline constexpr int kDefaultDispersionSamples = 7;
/// The accepted range: a dispersion within float's comfortable range (a band's index moves
/// by at most its square root), and no more bands than one camera sample may trace
/// (renderer/tracer.h kSecondaryBudget); POV-Ray's least count is 2.
inline constexpr double kMaxDispersion = 1e3;
inline constexpr int kMinDispersionSamples = 2, kMaxDispersionSamples = 1024;

/// One of N equal bands of the visible range. POV-Ray holds both numbers as floats: the
/// band's edges (wavelength +- bandwidth / 2) are float sums, which the hue reads.
struct SpectralBand {
    float wavelength = float(kSpectralCentre), bandwidth = float(kSpectralWidth);
};

/// Band i of n (0 <= i < n), violet first: centred on 380 + 350 (i + 0.5) / n nm, 350 / n wide.
inline SpectralBand spectral_band(int i, int n) {
    const double fn = double(float(n));
    return {float(kSpectralViolet + kSpectralWidth * ((double(float(i)) + 0.5) / fn)),
            float(kSpectralWidth / fn)};
}

/// The index ratio of a band: eta x dispersion^(-(wavelength - 555) / 350), for the relative
/// index eta and relative dispersion across a surface. Violet (short) takes the larger index
/// when dispersion > 1. In T: float on the hot path, double in the tests.
template <class T>
T band_ior(T eta, T dispersion, float wavelength) {
    return eta * std::pow(dispersion, -(T(wavelength) - T(kSpectralCentre)) / T(kSpectralWidth));
}

/// The integrated hue table: kHueTableSize RGB entries, every kHueTableStep nm from
/// kHueTableBase, rising from 0 to 1 per channel (dispersion.cpp says how it is generated).
inline constexpr int kHueTableSize = 74;
inline constexpr double kHueTableBase = 375.0, kHueTableStep = 5.0;
using HueTable = std::array<std::array<float, 3>, kHueTableSize>;
const HueTable& hue_integral_table();

/// The table at `wavelength` nm, linear between entries and held at its ends: float products
/// of double weights, summed in float, as POV-Ray's colours are.
glm::vec3 hue_integral(double wavelength);

/// The colour a band's light is weighed by: the table's rise across the band, scaled by
/// 350 / bandwidth, so that the hues of the n bands sum to n times the rise over 380-730 nm
/// (about (0.994, 1, 0.996)).
glm::vec3 band_hue(const SpectralBand& band);

}  // namespace specula
