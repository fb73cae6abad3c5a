// SPDX-License-Identifier: Apache-2.0
// The camera samples inside a pixel: a two-dimensional Sobol (0,2)-sequence, Owen-scrambled
// per pixel by hashing (B. Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4), 2020). Every prefix of 2^m samples of a pixel is then a (0,m,2)-net: each of
// the 2^m elementary intervals of every shape (2^m x 1, 2^(m-1) x 2, ..., 1 x 2^m) holds one
// sample, so the pixel is stratified in x, in y and jointly; the scrambling keeps that and
// makes neighbouring pixels' patterns independent. No table, no state: a sample depends only
// on the pixel, its index and the seed, so images are bit-identical on any thread count.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

#include "materials/model/hash.h"

namespace specula {

inline std::uint32_t reverse_bits(std::uint32_t x) {
    x = ((x >> 1) & 0x55555555U) | ((x & 0x55555555U) << 1);
    x = ((x >> 2) & 0x33333333U) | ((x & 0x33333333U) << 2);
    x = ((x >> 4) & 0x0F0F0F0FU) | ((x & 0x0F0F0F0FU) << 4);
    x = ((x >> 8) & 0x00FF00FFU) | ((x & 0x00FF00FFU) << 8);
    return (x >> 16) | (x << 16);
}

/// Sobol's first dimension in 32-bit fixed point: van der Corput's base-2 radical inverse.
inline std::uint32_t sobol_dim0(std::uint32_t i) {
    return reverse_bits(i);
}

/// Sobol's second dimension in 32-bit fixed point. Its primitive polynomial is x + 1 with the
/// initial direction number m1 = 1, so the direction numbers follow v1 = 1/2,
/// v(j+1) = v(j) xor v(j)/2 (the generator matrix is Pascal's triangle mod 2); the point is
/// the xor of the direction numbers of the index's set bits, in index order (not Gray code),
/// which keeps every aligned block of 2^m indices a net.
inline std::uint32_t sobol_dim1(std::uint32_t i) {
    std::uint32_t v = 1U << 31, r = 0;
    for (; i; i >>= 1, v ^= v >> 1)
        if (i & 1) r ^= v;
    return r;
}

/// Burley's Laine-Karras-style hash (his paper, listing 2, with its constants), on a value
/// whose bits are reversed: multiplying by an even constant carries only upwards, so every bit
/// is flipped by a function of the bits below it alone.
inline std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cU;
    x ^= x * 0xb82f1e52U;
    x ^= x * 0xc7afe638U;
    x ^= x * 0x8d22f6e6U;
    return x;
}

/// A nested uniform (Owen) scramble of a 32-bit fixed-point value: each bit flipped by a hash
/// of the bits above it (the Laine-Karras hash on the reversed bits).
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    return reverse_bits(laine_karras(reverse_bits(x), seed));
}

/// The seed of one pixel's samples: the pixel's index mixed with the render's seed, itself
/// mixed once per render (render_seed_mix).
inline std::uint32_t render_seed_mix(std::uint32_t seed) {
    return hash32(seed ^ 0x5bd1e995U);
}
inline std::uint32_t pixel_seed(std::uint32_t pixel, std::uint32_t mixed_seed) {
    return hash32(pixel ^ mixed_seed);
}

/// Sample k of a pixel whose seed is `ps`, in [0,1)^2: Sobol point k, each coordinate with its
/// own scramble. Two dimensions need no shuffle of the index (Burley's is for padding
/// several 2-D sets together): the first 2^m points are a net as they are, and the scrambles
/// randomise it per pixel. Since the radical inverse and the scramble's bit reversal undo one
/// another, x is the reversed Laine-Karras hash of k itself.
inline glm::vec2 sobol_owen_2d(std::uint32_t k, std::uint32_t ps) {
    const std::uint32_t x = reverse_bits(laine_karras(k, ps));
    const std::uint32_t y = owen_scramble(sobol_dim1(k), hash32(ps));
    // The top 24 bits, exact in float, so a coordinate is never rounded up to 1.
    return {float(x >> 8) * 0x1p-24f, float(y >> 8) * 0x1p-24f};
}

/// Sub-pixel position of sample k of n in [0,1)^2: the centre for n = 1 (POV-Ray's one ray),
/// else the pixel's scrambled Sobol sample k. Inline: the tile loop calls it per camera ray,
/// and at one sample it is a constant.
/// `mixed_seed` is render_seed_mix(RenderOptions::seed).
inline glm::vec2 sample_position(int k, int n, std::uint32_t pixel, std::uint32_t mixed_seed) {
    if (n <= 1) return {0.5f, 0.5f};
    return sobol_owen_2d(std::uint32_t(k), pixel_seed(pixel, mixed_seed));
}

}  // namespace specula
