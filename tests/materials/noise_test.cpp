// SPDX-License-Identifier: Apache-2.0
// Specula's gradient noise and turbulence (materials/mapping/noise.h): the hash is a permutation, the
// noise vanishes on the lattice, is continuous, repeats every 289 units, and stays in [-1, 1]
// (proved below from its worst case over every gradient choice, not only sampled); the
// turbulence is self-similar and within its bound; and the procedural patterns keep to their
// stated ranges.
#include "materials/mapping/noise.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "materials/model/interaction.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"

namespace specula {
namespace {

std::vector<glm::dvec3> random_points(int n, double extent, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<glm::dvec3> out;
    for (int i = 0; i < n; ++i)
        out.emplace_back(u(rng), u(rng), u(rng));
    return out;
}

TEST(Noise, HashIsAPermutationOfItsPeriod) {
    std::set<double> seen;
    for (int t = 0; t < 289; ++t) {
        const double p = noise_perm(t);
        EXPECT_EQ(p, std::floor(p));
        EXPECT_GE(p, 0);
        EXPECT_LT(p, 289);
        seen.insert(p);
    }
    EXPECT_EQ(seen.size(), 289u);
}

TEST(Noise, Mod289IsExactForNegativesAndMultiples) {
    for (double x : {-1e6, -289.0 * 1000, -578.0, -289.0, -1.0, 0.0, 288.0, 289.0, 577.0, 578.0,
                     289.0 * 12345, 1e9}) {
        const double m = noise_mod289(x);
        EXPECT_GE(m, 0) << x;
        EXPECT_LT(m, 289) << x;
        EXPECT_EQ(std::fmod(x - m, 289.0), 0.0) << x;
    }
}

TEST(Noise, GradientsAreTheTwelveCubeEdges) {
    // grad(h, d) = g . d for one of (+-1, +-1, 0), (+-1, 0, +-1), (0, +-1, +-1): reading it
    // with unit offsets recovers g, and every one of the twelve occurs.
    std::set<std::array<double, 3>> found;
    for (int h = 0; h < 289; ++h) {
        const std::array<double, 3> g{noise_grad(h, 1, 0, 0), noise_grad(h, 0, 1, 0),
                                      noise_grad(h, 0, 0, 1)};
        EXPECT_EQ(std::abs(g[0]) + std::abs(g[1]) + std::abs(g[2]), 2) << h;
        EXPECT_EQ(noise_grad(h, 0.25, 0.5, 0.75), 0.25 * g[0] + 0.5 * g[1] + 0.75 * g[2]);
        found.insert(g);
    }
    EXPECT_EQ(found.size(), 12u);
}

// The integer lattice is an optimisation, not a second definition: bit for bit the SDL's.
TEST(Noise, IntegerLatticeEqualsTheSdlArithmeticToTheBit) {
    for (double extent : {3.0, 300.0, 1e6, 1e11}) {
        for (const glm::dvec3& p : random_points(20000, extent, 9)) {
            ASSERT_EQ(gradient_noise(p), gradient_noise_sdl_order(p)) << p.x << " " << p.y;
        }
    }
    // Around the switch-over at 2^40, and beyond it.
    for (double x : {1099511627775.25, -1099511627775.75, 1099511627776.5, 3e12})
        EXPECT_EQ(gradient_noise({x, 0.3, -0.7}), gradient_noise_sdl_order({x, 0.3, -0.7}));
}

TEST(Noise, ZeroOnTheLatticeAndPeriodic) {
    for (int i = -3; i <= 3; ++i)
        EXPECT_EQ(gradient_noise({i, 2 * i - 1, 7 - i}), 0.0);
    for (const glm::dvec3& p : random_points(200, 50, 1)) {
        EXPECT_NEAR(gradient_noise(p + glm::dvec3(289, 0, 0)), gradient_noise(p), 1e-11);
        EXPECT_NEAR(gradient_noise(p + glm::dvec3(0, -289, 289)), gradient_noise(p), 1e-11);
    }
}

// Across a cell face the noise changes no faster than inside a cell: the corners shared by
// both cells carry the whole value there (the fade is 0 or 1 and its slope 0).
TEST(Noise, ContinuousAcrossCellFaces) {
    const double eps = 1e-9;
    for (const glm::dvec3& p : random_points(500, 20, 2)) {
        for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 a = p, b = p;
            a[axis] = std::floor(p[axis]) - eps;
            b[axis] = std::floor(p[axis]) + eps;
            EXPECT_LT(std::abs(gradient_noise(a) - gradient_noise(b)), 1e-7) << axis;
        }
    }
}

// The fade's largest slope, 15/8 at t = 1/2.
constexpr double kFadeSlope = 1.875;

// B(f) = sum_c w_c (sum of the two largest |d_c,i|) bounds the unscaled blend at cell offset f
// whatever gradients the hash picks, since |g . d| <= |d_u| + |d_v| for a cube-edge gradient
// on axes (u, v) and the weights are non-negative and sum to 1.
double worst_case_blend(double x, double y, double z) {
    const double f[3] = {x, y, z};
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        double w = 1, d[3];
        for (int a = 0; a < 3; ++a) {
            const bool hi = (c >> a) & 1;
            w *= hi ? noise_fade(f[a]) : 1 - noise_fade(f[a]);
            d[a] = hi ? 1 - f[a] : f[a];
        }
        std::sort(d, d + 3);
        sum += w * (d[1] + d[2]);
    }
    return sum;
}

// |N| <= 1 everywhere, proved: B is symmetric under f_i -> 1 - f_i and under permutations of
// the axes, so its maximum lies in 0 <= x <= y <= z <= 1/2. On that region a grid of step h
// leaves every point within h/2 of a node on each axis, and B changes by at most L per unit
// along an axis, with L = 1 + max fade' (the offsets move at rate 1, and the weights move by
// fade' between two corner sets whose B terms differ by at most 1). So max B <= max over the
// nodes + 3 L h / 2, which the scale must bring to at most 1.
TEST(Noise, RangeIsProvedWithinMinusOneToOne) {
    const int n = 500;  // h = 1/1000 over [0, 1/2]
    const double h = 0.5 / n;
    double peak = 0;
    for (int i = 0; i <= n; ++i)
        for (int j = i; j <= n; ++j)
            for (int k = j; k <= n; ++k)
                peak = std::max(peak, worst_case_blend(i * h, j * h, k * h));
    const double lipschitz = 1 + kFadeSlope;
    const double bound = peak + 3 * lipschitz * h / 2;
    EXPECT_NEAR(peak, 1.0364, 1e-3);  // the worst case stated in noise.h
    EXPECT_LE(kNoiseScale * bound, 1.0) << "peak " << peak << ", bound " << bound;
}

TEST(Noise, SampledValuesUseTheRangeAndAverageZero) {
    double lo = 0, hi = 0, sum = 0;
    const std::vector<glm::dvec3> pts = random_points(200000, 100, 3);
    for (const glm::dvec3& p : pts) {
        const double v = gradient_noise(p);
        ASSERT_LE(std::abs(v), 1.0);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
    }
    // Not degenerate: the noise reaches well into its range on both sides, symmetrically.
    EXPECT_LT(lo, -0.75);
    EXPECT_GT(hi, 0.75);
    EXPECT_NEAR(sum / pts.size(), 0, 0.01);
}

TEST(Turbulence, OneOctaveIsTheNoiseAndSumsAreSelfSimilar) {
    Turbulence one{1, 0.5, 2};
    Turbulence six{6, 0.6, 2.5};
    Turbulence five{5, 0.6, 2.5};
    for (const glm::dvec3& p : random_points(300, 10, 4)) {
        EXPECT_EQ(one.scalar(p), std::abs(gradient_noise(p)));
        EXPECT_EQ(one.vector(p).x, gradient_noise(p));
        // T_6(p) = |N(p)| + omega T_5(lambda p), up to rounding of lambda^i p.
        EXPECT_NEAR(six.scalar(p), std::abs(gradient_noise(p)) + 0.6 * five.scalar(2.5 * p), 1e-12);
        const glm::dvec3 d6 = six.vector(p), d5 = five.vector(2.5 * p);
        EXPECT_NEAR(
            d6.y,
            gradient_noise(p + glm::dvec3(kOffsetY[0], kOffsetY[1], kOffsetY[2])) + 0.6 * d5.y,
            1e-12);
    }
}

TEST(Turbulence, WithinItsBoundAndComponentsDecorrelated) {
    const Turbulence t{6, 0.5, 2};
    EXPECT_DOUBLE_EQ(t.bound(), 1.96875);
    double sxy = 0, sxx = 0, syy = 0;
    for (const glm::dvec3& p : random_points(20000, 30, 5)) {
        const double s = t.scalar(p);
        EXPECT_GE(s, 0);
        EXPECT_LE(s, t.bound());
        const glm::dvec3 d = t.vector(p);
        EXPECT_LE(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}), t.bound());
        sxy += d.x * d.y;
        sxx += d.x * d.x;
        syy += d.y * d.y;
    }
    EXPECT_LT(std::abs(sxy) / std::sqrt(sxx * syy), 0.05);
}

std::unique_ptr<Pattern> pattern(const std::string& name,
                                 const std::map<std::string, ParamValue>& given = {}) {
    const PatternPlugin* plugin = Registry::global().find<PatternPlugin>(name);
    EXPECT_NE(plugin, nullptr) << name;
    return plugin->create(validate_params(plugin->info().schema, given, name + ": "));
}

TEST(ProceduralPatterns, ValuesStayInTheirRanges) {
    const SurfaceInteraction si;
    const auto noise = pattern("noise", {{"turbulence", 0.7}});
    const auto granite = pattern("granite");
    const auto marble = pattern("marble", {{"turbulence", 1.5}, {"wave", std::string("sine")}});
    const auto wood = pattern("wood", {{"turbulence", 0.2}, {"frequency", 3.0}});
    for (const glm::dvec3& p : random_points(5000, 5, 6)) {
        const double n = noise->value(p, si), g = granite->value(p, si);
        EXPECT_GE(n, 0);
        EXPECT_LE(n, 1);
        EXPECT_GE(g, 0);
        EXPECT_LE(g, 0.984375);
        for (const Pattern* w : {marble.get(), wood.get()}) {
            EXPECT_GE(w->value(p, si), 0);
            EXPECT_LE(w->value(p, si), 1);
        }
    }
}

// Without turbulence marble and wood are POV-Ray's noise-free built-ins, exactly.
TEST(ProceduralPatterns, WithoutTurbulenceMarbleAndWoodNeedNoNoise) {
    const SurfaceInteraction si;
    const auto marble = pattern("marble", {{"wave", std::string("ramp")}, {"frequency", 0.0}});
    const auto wood = pattern("wood", {{"wave", std::string("ramp")}, {"frequency", 0.0}});
    for (const glm::dvec3& p : random_points(100, 5, 7)) {
        EXPECT_EQ(marble->value(p, si), p.x);
        EXPECT_EQ(wood->value(p, si), std::sqrt(p.x * p.x + p.y * p.y));
    }
    // The default wave is the triangle, as in POV-Ray: 0.25 -> 0.5, 0.75 -> 0.5.
    EXPECT_EQ(pattern("marble")->value({0.25, 0, 0}, si), 0.5);
    EXPECT_EQ(pattern("marble")->value({0.75, 0, 0}, si), 0.5);
}

// The patterns are defined in POV-Ray's axes: the noise pattern at (x, y, z) is the noise at
// (x, y, -z), which is what the exported function sees.
TEST(ProceduralPatterns, EvaluatedInPovRayAxes) {
    const SurfaceInteraction si;
    const auto noise = pattern("noise");
    for (const glm::dvec3& p : random_points(50, 5, 8))
        EXPECT_EQ(noise->value(p, si), 0.5 * gradient_noise({p.x, p.y, -p.z}) + 0.5);
}

}  // namespace
}  // namespace specula
