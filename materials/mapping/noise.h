// SPDX-License-Identifier: Apache-2.0
// Specula's own gradient noise and turbulence, defined from arithmetic alone so that POV-Ray's
// function VM can evaluate the very same expression (translator/procedural_sdl.h writes it as
// `#declare` functions). It is not POV-Ray's noise, which reads a data table measured from the
// installed POV-Ray (materials/mapping/pov_noise.h); patterns choose between the two
// (docs/povray-mapping.md, "Two noises").
//
// The construction is classic gradient noise (Perlin 1985, with the quintic fade of Perlin's
// 2002 "Improving noise"); the lattice hash is the permutation polynomial (34 t^2 + t) mod 289
// of table-free GPU noise (McEwan, Sheets, Gustavson and Richardson, "Efficient computational
// noise in GLSL", 2012), on integers held exactly in doubles:
//
//   perm(t)      = mod289((34 t + 1) t)              a permutation of 0..288
//   hash(i,j,k)  = perm(perm(perm(i') + j') + k')    with i' = mod289(i) etc.
//   grad(h, d)   = s1 d_u + s2 d_v                   one of the 12 cube-edge gradients of
//                                                    Perlin 2002, picked by k = h mod 12:
//                  k < 4: (u,v) = (x,y); k < 8: (x,z); else (y,z); s1, s2 = signs from the
//                  bits of k
//   N(p)         = kNoiseScale * trilinear blend of grad(hash(corner), p - corner) over the
//                  8 corners of the unit cell, weighted by fade(t) = t^3 (t (6 t - 15) + 10)
//
// Every step is exact in double (integers below 2^24, products by 0.5, selections) up to the
// blend, which both renderers compute with the same operations in the same order: the emitted
// SDL agrees with this code to 1e-12 when POV-Ray evaluates it
// (tests/translator/procedural_export_test.cpp).
//
// Range: |N| <= 1. Before scaling, |sum| <= B(f) = sum_c w_c (sum of the two largest |d_c,i|),
// whatever gradients the hash picks; B peaks at 1.0364 (near f = (0.36, 0.48, 0.5)), and the
// test bounds it on a grid with its Lipschitz constant, so the scale 0.96 keeps N in [-1, 1].
// The noise repeats every 289 units on each axis, and is exactly 0 at lattice points.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

#include "materials/params/params.h"

namespace specula {

/// The factor that brings the worst case of the gradient blend (1.0364) inside [-1, 1].
inline constexpr double kNoiseScale = 0.96;
/// The lattice hash's modulus; the noise's period on each axis.
inline constexpr double kNoisePeriod = 289;

/// (x mod 289) for integer-valued x, in [0, 289); exact for |x| < 2^40. Written with
/// floor((x + 0.5) / 289) so that a multiple of 289 never rounds below its quotient (POV-Ray
/// compiles a division by a constant into a product with its reciprocal, as here).
double noise_mod289(double x);
/// The permutation polynomial (34 t + 1) t mod 289 of t in [0, 289).
double noise_perm(double t);
/// The lattice hash of integer corner (i, j, k), in [0, 289).
double noise_hash(double i, double j, double k);
/// The gradient picked by hash h, dotted with offset (x, y, z).
double noise_grad(double h, double x, double y, double z);
/// The quintic fade, 0 at 0 and 1 at 1 with zero first and second derivatives there.
double noise_fade(double t);

/// Gradient noise at p, in [-1, 1]. The lattice is hashed in integers, which gives exactly
/// the integers of the double arithmetic below while all coordinates are under 2^40 in
/// magnitude; beyond, it is that arithmetic.
double gradient_noise(const glm::dvec3& p);
/// The same noise computed step for step as the exported SDL computes it (doubles, floors,
/// selections); gradient_noise equals it to the bit (tests/materials/noise_test.cpp).
double gradient_noise_sdl_order(const glm::dvec3& p);

/// Turbulence: a sum of octaves of noise, the i-th (from 0) scaled by omega^i in value and by
/// lambda^i in frequency.
struct Turbulence {
    int octaves = 6;
    double omega = 0.5, lambda = 2;

    /// turbulence, octaves, omega and lambda, for a pattern's schema.
    static std::vector<ParamSpec> params();
    /// octaves, omega and lambda from validated parameters.
    static Turbulence from(const ParamSet& p);

    /// sum_i omega^i |N(lambda^i p)|, in [0, sum_i omega^i] (Perlin's 1985 turbulence).
    double scalar(const glm::dvec3& p) const;
    /// sum_i omega^i (N(q_i), N(q_i + kOffsetY), N(q_i + kOffsetZ)) with q_i = lambda^i p:
    /// three decorrelated noises, each component in [-sum omega^i, sum omega^i]. POV-Ray's
    /// DTurbulence plays this part for its turbulence warp and its wood.
    glm::dvec3 vector(const glm::dvec3& p) const;
    /// sum_i omega^i: the bound of both.
    double bound() const;
};

/// Where the second and third components of the vector noise read it: far apart in the
/// lattice and off its grid, exact in binary so SDL writes them without rounding.
inline constexpr double kOffsetY[3] = {31.25, 17.75, 5.5};
inline constexpr double kOffsetZ[3] = {11.5, 43.25, 23.75};

/// POV-Ray's granite sums six octaves (its granite_pattern).
inline constexpr int kGraniteOctaves = 6;
/// sum_{i<6} min(|N(4 2^i p)|, 0.5) / 2^i, in [0, 0.984375]: POV-Ray's granite with our noise.
double granite(const glm::dvec3& p);

/// A pattern's point in POV-Ray's axes (z mirrored, translator/conventions.h): procedural
/// patterns are defined there, so that the exported function sees the same point.
inline glm::dvec3 pov_axes(const glm::dvec3& q) {
    return {q.x, q.y, -q.z};
}

}  // namespace specula
