// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7's own solid noise, so that a POV-Ray material's bozo, granite, turbulence and the
// rest look the same here as in POV-Ray: its lattice noise for noise_generator 1 (the original)
// and 2 (range-corrected, the default), Perlin's gradient noise for generator 3, the vector
// noise DNoise, and the Turbulence and DTurbulence sums; also the hash and the random sequence
// its cell patterns read (crackle, cells). Reimplemented from the algorithm
// (docs/povray-semantics.md 11.2-11.5), in double, with POV-Ray's order of operations.
//
// Generators 1 and 2 read a table of 267 constants that POV-Ray's source holds as literal data;
// Specula's source does not. The table is measured from the installed POV-Ray
// (validation/pov_noise_table.h) and given to PovNoise at run time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

namespace specula {

/// POV-Ray's generator of its tables: s <- s * 1812433253 + 12345 (mod 2^32), each draw bits
/// 16..30 of the new state (0..32767).
struct PovRandom {
    std::uint32_t s;
    int next() {
        s = s * 1812433253u + 12345u;
        return int((s >> 16) & 0x7FFF);
    }
};

/// The 267 constants of POV-Ray's noise table, E[0..266]: at a lattice key k, noise reads the
/// constant E[k] / 2 and the gradient (E[k+1], E[k+2], E[k+3]); DNoise's component c reads
/// E[k + 4c] to E[k + 4c + 3].
using PovNoiseTable = std::array<double, 267>;

/// A turbulence's octaves (POV-Ray clamps them to 1..10), omega and lambda as written; the
/// sums use them as POV-Ray stores them, in single precision.
struct PovTurbulence {
    int octaves = 6;
    double omega = 0.5, lambda = 2.0;
    bool operator==(const PovTurbulence&) const = default;
};

class PovNoise {
  public:
    explicit PovNoise(const PovNoiseTable& table);

    /// POV-Ray's Noise(p, generator) for generator 1, 2 or 3, in [0, 1].
    double noise(const glm::dvec3& p, int generator) const;
    /// POV-Ray's DNoise(p): the same for every generator, not clamped.
    glm::dvec3 dnoise(const glm::dvec3& p) const;
    /// POV-Ray's Turbulence(p): the octaves' noise summed, the first clamped.
    double turbulence(const glm::dvec3& p, const PovTurbulence& t, int generator) const;
    /// POV-Ray's DTurbulence(p): the octaves' DNoise summed.
    glm::dvec3 dturbulence(const glm::dvec3& p, const PovTurbulence& t) const;

    /// The table key (0..255) noise reads at the integer lattice point (x, y, z).
    static int key(int x, int y, int z);
    /// The lattice cell of coordinate v: POV-Ray's floor, which rounds a value less than 1e-10
    /// below an integer up to it (and leaves a tiny negative fraction).
    static int cell(double v);

    /// POV-Ray's Hash3d: the hash permutation applied to x, then xor y, then xor z, each
    /// argument reduced to its low 12 bits (two's complement for negative ones); 0..4095.
    static int hash3(int x, int y, int z);
    /// POV-Ray's pattern random sequence at index i (modulo its 32768 entries): the Mersenne
    /// twister mt19937 from its default seed, each draw divided by 2^32, in [0, 1). Cells and
    /// crackle read it at hash3 of a unit cube.
    static double pattern_random(std::size_t i);

  private:
    double solid(const glm::dvec3& p) const;
    std::array<double, 2 * 267> m_rt;  // POV-Ray's layout: E[i] at 2i, E[i] / 2 at 2i + 1
};

/// Where a render gets POV-Ray's noise. Its table is measured from the installed POV-Ray
/// (validation/pov_noise_table.h), which the materials library does not run itself, so the
/// program that renders hands a source to the render (RenderOptions::pov_noise); patterns
/// that read POV-Ray's noise ask it once, when they are compiled.
class PovNoiseSource {
  public:
    virtual ~PovNoiseSource() = default;
    /// The noise, made on the first call; throws (naming what failed) when it cannot be.
    virtual const PovNoise& pov_noise() = 0;
};

/// A source that holds a table already at hand (tests, benchmarks).
class FixedPovNoise final : public PovNoiseSource {
  public:
    explicit FixedPovNoise(const PovNoiseTable& table) : m_noise(table) {}
    const PovNoise& pov_noise() override { return m_noise; }

  private:
    PovNoise m_noise;
};

}  // namespace specula
