// SPDX-License-Identifier: Apache-2.0
// The operations here are written in the order translator/procedural_sdl.cpp emits them, so
// that POV-Ray's function VM, which computes in double, takes the same steps.
#include "materials/mapping/noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace specula {

namespace {

// The hot path's copies, visible to the optimiser (the exported functions below could be
// interposed in a shared library, so calls to them are not inlined).
inline double mod289(double x) {
    return x - kNoisePeriod * std::floor((x + 0.5) * (1.0 / kNoisePeriod));
}

// floor(v) for 0 <= v < 2^63 by truncation, which compiles to one instruction where
// std::floor may be a library call; the same value as the SDL's floor.
inline double floor_nonneg(double v) {
    return double(std::int64_t(v));
}

inline double perm(double t) {
    // 0 <= t < 578 (a permutation plus a reduced coordinate): the product stays below 2^24.
    const double n = (34 * t + 1) * t;
    return n - kNoisePeriod * floor_nonneg((n + 0.5) * (1.0 / kNoisePeriod));
}

inline double grad(double h, double x, double y, double z) {
    const double k = h - 12 * floor_nonneg((h + 0.5) * (1.0 / 12));  // 0..11
    const double e = floor_nonneg(k * 0.5);
    const double s1 = 1 - 2 * (k - 2 * e);                      // bit 0 of k
    const double s2 = 1 - 2 * (e - 2 * floor_nonneg(e * 0.5));  // bit 1 of k
    const double u = k < 8 ? x : y;
    const double v = k < 4 ? y : z;
    return s1 * u + s2 * v;
}

inline double fade(double t) {
    return t * t * t * (t * (t * 6 - 15) + 10);
}

inline double lerp(double a, double b, double t) {
    return a + t * (b - a);
}

}  // namespace

double noise_mod289(double x) {
    return mod289(x);
}

double noise_perm(double t) {
    return perm(t);
}

double noise_hash(double i, double j, double k) {
    return perm(perm(perm(mod289(i)) + mod289(j)) + mod289(k));
}

double noise_grad(double h, double x, double y, double z) {
    return grad(h, x, y, z);
}

double noise_fade(double t) {
    return fade(t);
}

double gradient_noise_sdl_order(const glm::dvec3& p) {
    const double i = std::floor(p.x), j = std::floor(p.y), k = std::floor(p.z);
    const double x = p.x - i, y = p.y - j, z = p.z - k;
    const double u = fade(x), v = fade(y), w = fade(z);
    // noise_hash of the 8 corners, sharing the partial hashes: the same integers as eight
    // separate calls (the SDL makes those), since every step is exact.
    const double j0 = mod289(j), j1 = mod289(j + 1), k0 = mod289(k), k1 = mod289(k + 1);
    const double a0 = perm(mod289(i)), a1 = perm(mod289(i + 1));
    const double b00 = perm(a0 + j0), b10 = perm(a1 + j0), b01 = perm(a0 + j1), b11 = perm(a1 + j1);
    const double x00 = lerp(grad(perm(b00 + k0), x, y, z), grad(perm(b10 + k0), x - 1, y, z), u);
    const double x10 =
        lerp(grad(perm(b01 + k0), x, y - 1, z), grad(perm(b11 + k0), x - 1, y - 1, z), u);
    const double x01 =
        lerp(grad(perm(b00 + k1), x, y, z - 1), grad(perm(b10 + k1), x - 1, y, z - 1), u);
    const double x11 =
        lerp(grad(perm(b01 + k1), x, y - 1, z - 1), grad(perm(b11 + k1), x - 1, y - 1, z - 1), u);
    return kNoiseScale * lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

namespace {

// The lattice in integers. Every step of the double arithmetic above is exact, so these are
// the same integers, at a fraction of the cost (no floor, no conversions).
inline int imod289(std::int64_t x) {
    const int m = int(x % 289);
    return m < 0 ? m + 289 : m;
}

inline int iperm(int t) {
    return (34 * t + 1) * t % 289;  // t < 578: below 2^24
}

// grad() without branches, which the hash makes unpredictable: the axes by index and the
// signs as +-1 factors, the same products and sum as grad().
inline double igrad(int h, double x, double y, double z) {
    const int k = h % 12;
    const double d[3] = {x, y, z};
    const double u = d[k >= 8], v = d[1 + (k >= 4)];
    return double(1 - 2 * (k & 1)) * u + double(1 - (k & 2)) * v;
}

// Beyond this the double lattice arithmetic is no longer exact (noise.h), so only the SDL's
// order of operations says what the value is.
constexpr double kIntegerLatticeLimit = 1099511627776.0;  // 2^40

}  // namespace

double gradient_noise(const glm::dvec3& p) {
    if (!(std::abs(p.x) < kIntegerLatticeLimit && std::abs(p.y) < kIntegerLatticeLimit &&
          std::abs(p.z) < kIntegerLatticeLimit))
        return gradient_noise_sdl_order(p);
    const double fi = std::floor(p.x), fj = std::floor(p.y), fk = std::floor(p.z);
    const double x = p.x - fi, y = p.y - fj, z = p.z - fk;
    const double u = fade(x), v = fade(y), w = fade(z);
    const auto i = std::int64_t(fi), j = std::int64_t(fj), k = std::int64_t(fk);
    const int j0 = imod289(j), j1 = imod289(j + 1), k0 = imod289(k), k1 = imod289(k + 1);
    const int a0 = iperm(imod289(i)), a1 = iperm(imod289(i + 1));
    const int b00 = iperm(a0 + j0), b10 = iperm(a1 + j0), b01 = iperm(a0 + j1),
              b11 = iperm(a1 + j1);
    const double x00 =
        lerp(igrad(iperm(b00 + k0), x, y, z), igrad(iperm(b10 + k0), x - 1, y, z), u);
    const double x10 =
        lerp(igrad(iperm(b01 + k0), x, y - 1, z), igrad(iperm(b11 + k0), x - 1, y - 1, z), u);
    const double x01 =
        lerp(igrad(iperm(b00 + k1), x, y, z - 1), igrad(iperm(b10 + k1), x - 1, y, z - 1), u);
    const double x11 = lerp(igrad(iperm(b01 + k1), x, y - 1, z - 1),
                            igrad(iperm(b11 + k1), x - 1, y - 1, z - 1), u);
    return kNoiseScale * lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

std::vector<ParamSpec> Turbulence::params() {
    return {promoting(specula::vector(
                "turbulence", glm::dvec3(0.0),
                "amount of turbulence on each axis, or one number for all (0: none)")),
            integer("octaves", 6, 1, 10, "octaves of noise summed by the turbulence"),
            number("omega", 0.5, 0, 10, "amplitude factor from one octave to the next"),
            number("lambda", 2, 1, 16, "frequency factor from one octave to the next")};
}

Turbulence Turbulence::from(const ParamSet& p) {
    return {int(p.number("octaves")), p.number("omega"), p.number("lambda")};
}

double Turbulence::scalar(const glm::dvec3& p) const {
    double sum = 0, o = 1, l = 1;
    for (int i = 0; i < octaves; ++i) {
        sum += o * std::abs(gradient_noise(p * l));
        o *= omega;
        l *= lambda;
    }
    return sum;
}

glm::dvec3 Turbulence::vector(const glm::dvec3& p) const {
    const glm::dvec3 oy(kOffsetY[0], kOffsetY[1], kOffsetY[2]);
    const glm::dvec3 oz(kOffsetZ[0], kOffsetZ[1], kOffsetZ[2]);
    glm::dvec3 sum(0.0);
    double o = 1, l = 1;
    for (int i = 0; i < octaves; ++i) {
        const glm::dvec3 q = p * l;
        sum += o * glm::dvec3(gradient_noise(q), gradient_noise(q + oy), gradient_noise(q + oz));
        o *= omega;
        l *= lambda;
    }
    return sum;
}

double Turbulence::bound() const {
    double sum = 0, o = 1;
    for (int i = 0; i < octaves; ++i) {
        sum += o;
        o *= omega;
    }
    return sum;
}

// Factors 4, 8, ... and weights 1, 0.5, ... are exact, so the products and the sum happen
// alike in both renderers.
double granite(const glm::dvec3& p) {
    double sum = 0, weight = 1, freq = 4;
    for (int i = 0; i < kGraniteOctaves; ++i) {
        sum += std::min(std::abs(gradient_noise(p * freq)), 0.5) * weight;
        weight *= 0.5;
        freq *= 2;
    }
    return sum;
}

}  // namespace specula
