// SPDX-License-Identifier: Apache-2.0
#include "materials/mapping/pov_crackle.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <utility>

namespace specula {
namespace {

// POV-Ray's EPSILON: the floor of a coordinate is taken just below it.
constexpr double kEpsilon = 1e-10;

// The cubes searched around the point's own: every offset in -2..2 on each axis with at most
// one axis at distance 2, 81 of them, in POV-Ray's order (x outermost). The nearest random
// point can lie two cubes away along one axis, never along two.
constexpr int kCubes = 81;
struct Offsets {
    int d[kCubes][3] = {};
};
constexpr Offsets make_offsets() {
    Offsets o;
    int n = 0;
    for (int x = -2; x <= 2; ++x)
        for (int y = -2; y <= 2; ++y)
            for (int z = -2; z <= 2; ++z)
                if ((x == 2 || x == -2) + (y == 2 || y == -2) + (z == 2 || z == -2) <= 1) {
                    o.d[n][0] = x;
                    o.d[n][1] = y;
                    o.d[n][2] = z;
                    ++n;
                }
    return o;
}
constexpr Offsets kOffsets = make_offsets();
static_assert(kOffsets.d[kCubes - 1][0] == 2 && kOffsets.d[kCubes - 1][1] == 1 &&
              kOffsets.d[kCubes - 1][2] == 1);

// Integer sums that wrap as POV-Ray's do at the edge of int (no undefined behaviour).
int add(int a, int b) {
    return int(unsigned(a) + unsigned(b));
}

// The 81 random points around a cube, kept per thread for the last cube asked: neighbouring
// points mostly share a cube, and the points depend on nothing but the cube.
struct CubePoints {
    bool valid = false;
    int x = 0, y = 0, z = 0;
    std::array<glm::dvec3, kCubes> p;
};
const std::array<glm::dvec3, kCubes>& points_around(int x, int y, int z) {
    thread_local CubePoints c;
    if (!c.valid || c.x != x || c.y != y || c.z != z) {
        for (int i = 0; i < kCubes; ++i)
            c.p[std::size_t(i)] = pov_cube_point(add(x, kOffsets.d[i][0]), add(y, kOffsets.d[i][1]),
                                                 add(z, kOffsets.d[i][2]));
        c.valid = true;
        c.x = x;
        c.y = y;
        c.z = z;
    }
    return c.p;
}

}  // namespace

int pov_floor_int(double v) {
    const double f = std::floor(v);
    return f >= double(INT_MIN) && f <= double(INT_MAX) ? int(f) : INT_MIN;
}

glm::dvec3 pov_cube_point(int x, int y, int z) {
    const std::size_t seed = std::size_t(PovNoise::hash3(x, y, z));
    return {x + PovNoise::pattern_random(seed), y + PovNoise::pattern_random(seed + 1),
            z + PovNoise::pattern_random(seed + 2)};
}

double PovCrackle::value(const glm::dvec3& p, const PovNoise* noise, int generator) const {
    const auto& pts = points_around(pov_floor_int(p.x - kEpsilon), pov_floor_int(p.y - kEpsilon),
                                    pov_floor_int(p.z - kEpsilon));
    const bool square = metric == 2, unity = metric == 1;
    const auto distance = [&](const glm::dvec3& q) {
        const double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
        if (square) return dx * dx + dy * dy + dz * dz;
        if (unity) return std::abs(dx) + std::abs(dy) + std::abs(dz);
        return std::pow(std::abs(dx), metric) + std::pow(std::abs(dy), metric) +
               std::pow(std::abs(dz), metric);
    };
    // The three smallest (as POV-Ray sorts the first three, then scans the rest), and which
    // point is the nearest; on a tie the earlier point stays nearest.
    double d1 = distance(pts[0]), d2 = distance(pts[1]), d3 = distance(pts[2]);
    int nearest = 0;
    if (d2 < d1) {
        std::swap(d1, d2);
        nearest = 1;
    }
    if (d3 < d1) {
        std::swap(d1, d3);
        nearest = 2;
    }
    if (d3 < d2) std::swap(d2, d3);
    for (int i = 3; i < kCubes; ++i) {
        const double d = distance(pts[std::size_t(i)]);
        if (d < d1) {
            d3 = d2;
            d2 = d1;
            d1 = d;
            nearest = i;
        } else if (d < d2) {
            d3 = d2;
            d2 = d;
        } else if (d < d3) {
            d3 = d;
        }
    }
    if (offset != 0) {
        const double o = square ? offset * offset : unity ? offset : std::pow(offset, metric);
        d1 += o;
        d2 += o;
        d3 += o;
    }
    double v;
    if (solid)
        v = noise->noise(pts[std::size_t(nearest)], generator);
    else if (square)
        v = form.x * std::sqrt(d1) + form.y * std::sqrt(d2) + form.z * std::sqrt(d3);
    else if (unity)
        v = form.x * d1 + form.y * d2 + form.z * d3;
    else
        v = form.x * std::pow(d1, 1.0 / metric) + form.y * std::pow(d2, 1.0 / metric) +
            form.z * std::pow(d3, 1.0 / metric);
    return std::max(std::min(v, 1.0), 0.0);
}

}  // namespace specula
