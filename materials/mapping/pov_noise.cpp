// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/pov_noise.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace specula {
namespace {

// The hash permutation of 0..4095, duplicated to 8192 entries, drawn from s = 0
// (docs/povray-semantics.md 11.2).
const std::array<std::uint16_t, 8192>& hash_table() {
    static const std::array<std::uint16_t, 8192> h = [] {
        std::array<std::uint16_t, 8192> t{};
        for (int i = 0; i < 4096; ++i)
            t[std::size_t(i)] = std::uint16_t(i);
        PovRandom r{0};
        for (int i = 4095; i >= 0; --i)
            std::swap(t[std::size_t(i)], t[std::size_t(r.next() % 4096)]);
        for (int i = 0; i < 4096; ++i)
            t[std::size_t(4096 + i)] = t[std::size_t(i)];
        return t;
    }();
    return h;
}

constexpr int kEntries = 2048;  // Perlin noise's gradients and permutation
constexpr double kRollover = 10000000.023157213;
constexpr int kMin = -10000;  // the lattice's offset, so that negative cells index the table

// Generator 3's gradients on the unit sphere and its permutation, drawn from s = 1.
struct Solid {
    std::vector<int> perm;
    std::vector<glm::dvec3> grad;
};
const Solid& solid_tables() {
    static const Solid t = [] {
        Solid s;
        s.perm.resize(2 * (kEntries + 1));
        s.grad.resize(2 * (kEntries + 1));
        PovRandom r{1};
        for (int i = 0; i < kEntries; ++i) {
            glm::dvec3 v;
            double len2 = 0;
            do {
                for (int j = 0; j < 3; ++j)
                    v[j] = double((r.next() % (kEntries << 1)) - kEntries) / double(kEntries);
                len2 = v.x * v.x + v.y * v.y + v.z * v.z;
            } while (len2 > 1.0 || len2 < 1.0e-5);
            const double k = 1.0 / std::sqrt(len2);
            s.grad[std::size_t(i)] = {v.x * k, v.y * k, v.z * k};
        }
        for (int i = 0; i < kEntries; ++i)
            s.perm[std::size_t(i)] = i;
        for (int i = kEntries; i > 0; i -= 2) {
            const int k = s.perm[std::size_t(i)];
            const int j = r.next() % kEntries;
            s.perm[std::size_t(i)] = s.perm[std::size_t(j)];
            s.perm[std::size_t(j)] = k;
        }
        for (int i = 0; i < kEntries + 2; ++i) {
            s.perm[std::size_t(kEntries + i)] = s.perm[std::size_t(i)];
            s.grad[std::size_t(kEntries + i)] = s.grad[std::size_t(i)];
        }
        return s;
    }();
    return t;
}

// POV-Ray keeps a turbulence's lambda and omega in single precision.
double stored(double v) {
    return double(float(v));
}

double scurve(double a) {
    return a * a * (3.0 - 2.0 * a);
}

double lerp(double t, double a, double b) {
    return a + t * (b - a);
}

// One axis of the lattice: the table index of the cell and the fraction in it.
struct Axis {
    int i;
    double f;
};
Axis axis(double v) {
    const int tmp = PovNoise::cell(v);
    return {(tmp - kMin) & 0xFFF, v - tmp};
}

int hash2(int a, int b) {
    const auto& h = hash_table();
    return h[std::size_t(h[std::size_t(a)] ^ b)];
}

// The offset into the interleaved table of the key at (hash of x and y, z).
std::size_t entry(int xy_hash, int z) {
    return std::size_t((hash_table()[std::size_t(xy_hash ^ z)] & 0xFF) * 2);
}

// A corner's share: s (E[k]/2 + gx dx + gy dy + gz dz), read from m = &rt[2k + 8c].
double incr(const double* m, double s, double x, double y, double z) {
    return s * (m[1] + m[2] * x + m[4] * y + m[6] * z);
}

}  // namespace

int PovNoise::cell(double v) {
    return v >= 0 ? int(v) : int(v - (1 - 1e-10));
}

int PovNoise::hash3(int x, int y, int z) {
    const auto& h = hash_table();
    return h[std::size_t(h[std::size_t(h[std::size_t(x & 0xFFF)] ^ (y & 0xFFF))] ^ (z & 0xFFF))];
}

double PovNoise::pattern_random(std::size_t i) {
    // 32768 draws of uniform_real(0, 1) over a default-seeded mt19937, as POV-Ray makes its
    // sequence once: each 32-bit draw over 2^32, exact in double.
    static const std::vector<double> seq = [] {
        std::mt19937 twister;
        std::vector<double> v(32768);
        for (double& d : v)
            d = double(twister()) / 4294967296.0;
        return v;
    }();
    return seq[i % seq.size()];
}

int PovNoise::key(int x, int y, int z) {
    const int ix = (x - kMin) & 0xFFF, iy = (y - kMin) & 0xFFF, iz = (z - kMin) & 0xFFF;
    return int(entry(hash2(ix, iy), iz) / 2);
}

PovNoise::PovNoise(const PovNoiseTable& table) {
    for (std::size_t i = 0; i < table.size(); ++i) {
        m_rt[2 * i] = table[i];
        m_rt[2 * i + 1] = table[i] * 0.5;
    }
}

double PovNoise::solid(const glm::dvec3& p) const {
    const Solid& t = solid_tables();
    int b0[3], b1[3];
    double r0[3], r1[3];
    for (int a = 0; a < 3; ++a) {
        const double v = p[a] + kRollover;
        const int it = int(std::floor(v));
        b0[a] = it & (kEntries - 1);
        b1[a] = (b0[a] + 1) & (kEntries - 1);
        r0[a] = v - it;
        r1[a] = r0[a] - 1.0;
    }
    const auto& P = t.perm;
    const int i = P[std::size_t(b0[0])], j = P[std::size_t(b1[0])];
    const int b00 = P[std::size_t(i + b0[1])], b10 = P[std::size_t(j + b0[1])];
    const int b01 = P[std::size_t(i + b1[1])], b11 = P[std::size_t(j + b1[1])];
    const double sx = scurve(r0[0]), sy = scurve(r0[1]), sz = scurve(r0[2]);
    const auto at = [&](int b, double rx, double ry, double rz) {
        const glm::dvec3& q = t.grad[std::size_t(b)];
        return rx * q.x + ry * q.y + rz * q.z;
    };
    double a = lerp(sx, at(b00 + b0[2], r0[0], r0[1], r0[2]), at(b10 + b0[2], r1[0], r0[1], r0[2]));
    double b = lerp(sx, at(b01 + b0[2], r0[0], r1[1], r0[2]), at(b11 + b0[2], r1[0], r1[1], r0[2]));
    const double c = lerp(sy, a, b);
    a = lerp(sx, at(b00 + b1[2], r0[0], r0[1], r1[2]), at(b10 + b1[2], r1[0], r0[1], r1[2]));
    b = lerp(sx, at(b01 + b1[2], r0[0], r1[1], r1[2]), at(b11 + b1[2], r1[0], r1[1], r1[2]));
    const double d = lerp(sy, a, b);
    return lerp(sz, c, d);
}

namespace {

// The lattice cell around a point, as both the scalar and the vector noise read it: per axis
// the offsets from the cell's low and high corners, the s-curve weights, the hashes of the
// four (x, y) corners and the z index.
struct Cell {
    double f[3][2];           // axis, corner (0 low, 1 high): the offset from it
    double wxy[2][2], wz[2];  // weights: (x, y) corner products, then z's
    int hash[2][2], iz;       // the (x, y) corners' hashes
    explicit Cell(const glm::dvec3& p) {
        const Axis a[3] = {axis(p.x), axis(p.y), axis(p.z)};
        double sc[3], tc[3];
        for (int k = 0; k < 3; ++k) {
            f[k][0] = a[k].f;
            f[k][1] = a[k].f - 1;
            sc[k] = scurve(a[k].f);
            tc[k] = 1 - sc[k];
        }
        wxy[0][0] = tc[0] * tc[1];
        wxy[1][0] = sc[0] * tc[1];
        wxy[0][1] = tc[0] * sc[1];
        wxy[1][1] = sc[0] * sc[1];
        wz[0] = tc[2];
        wz[1] = sc[2];
        for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
                hash[x][y] = hash2(a[0].i + x, a[1].i + y);
        iz = a[2].i;
    }
    // Corner (x, y, z)'s share from the table entries at m (+ 8c for DNoise's component c).
    double share(const double* rt, int x, int y, int z, int c) const {
        return incr(rt + entry(hash[x][y], iz + z) + 8 * c, wxy[x][y] * wz[z], f[0][x], f[1][y],
                    f[2][z]);
    }
};

// POV-Ray's corner orders: the scalar noise's, and the vector noise's, which differs.
constexpr int kNoiseCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
constexpr int kDNoiseCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                      {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, {0, 0, 1}};

}  // namespace

double PovNoise::noise(const glm::dvec3& p, int generator) const {
    if (generator == 3) return std::clamp(0.5 * (1.59 * solid(p) + 0.985), 0.0, 1.0);
    const Cell cell(p);
    double sum = 0;
    for (int k = 0; k < 8; ++k) {
        const auto& q = kNoiseCorners[k];
        const double v = cell.share(m_rt.data(), q[0], q[1], q[2], 0);
        sum = k == 0 ? v : sum + v;
    }
    if (generator == 2) {
        sum += 1.05242;
        sum *= 0.48985582;
    } else {
        sum = sum + 0.5;
    }
    return std::clamp(sum, 0.0, 1.0);
}

glm::dvec3 PovNoise::dnoise(const glm::dvec3& p) const {
    const Cell cell(p);
    glm::dvec3 r(0.0);
    for (int k = 0; k < 8; ++k) {
        const auto& q = kDNoiseCorners[k];
        for (int c = 0; c < 3; ++c) {
            const double v = cell.share(m_rt.data(), q[0], q[1], q[2], c);
            r[c] = k == 0 ? v : r[c] + v;
        }
    }
    return r;
}

double PovNoise::turbulence(const glm::dvec3& p, const PovTurbulence& t, int generator) const {
    double value = generator > 1 ? std::min(std::max(2.0 * noise(p, generator) - 0.5, 0.0), 1.0)
                                 : noise(p, generator);
    const double lambda = stored(t.lambda), omega = stored(t.omega);
    double l = lambda, o = omega;
    for (int i = 2; i <= t.octaves; ++i) {
        const glm::dvec3 q(p.x * l, p.y * l, p.z * l);
        if (generator > 1)
            value += o * (2.0 * noise(q, generator) - 0.5);
        else
            value += o * noise(q, generator);
        if (i < t.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return value;
}

glm::dvec3 PovNoise::dturbulence(const glm::dvec3& p, const PovTurbulence& t) const {
    glm::dvec3 r = dnoise(p);
    const double lambda = stored(t.lambda), omega = stored(t.omega);
    double l = lambda, o = omega;
    for (int i = 2; i <= t.octaves; ++i) {
        const glm::dvec3 v = dnoise(glm::dvec3(p.x * l, p.y * l, p.z * l));
        r.x += o * v.x;
        r.y += o * v.y;
        r.z += o * v.z;
        if (i < t.octaves) {
            l *= lambda;
            o *= omega;
        }
    }
    return r;
}

}  // namespace specula
