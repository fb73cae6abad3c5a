// SPDX-License-Identifier: Apache-2.0
// sample_texture (imaging/texture_sample.h) on tiny textures with known texels: POV-Ray's point
// filters against hand-worked weights (docs/povray-semantics.md 9.2), the edges under repeat and
// clamp, and the footprint filters against what they must equal: mip-mapping the block average of
// the level its footprint selects, anisotropic the mip-map where the footprint is round and nearer
// the box average where it is long, the summed-area table bilinear for one texel and the exact box
// average for more. The SAT's own precision (4096^2 16-bit within 1e-6 relative) is proved in
// summed_area_test.cpp and not repeated here.
#include "imaging/texture_sample.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "imaging/texture.h"

namespace specula {
namespace {

using Rgb = std::array<double, 3>;

Texture make(int w, int h, const std::function<Rgb(int, int)>& f) {
    Texture t;
    t.width = w;
    t.height = h;
    t.channels = 3;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Rgb v = f(x, y);
            t.texels.insert(t.texels.end(), {float(v[0]), float(v[1]), float(v[2])});
        }
    return t;
}

// 8-bit codes k / 255 in each channel: the SAT stores them exactly.
Texture random_codes(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> code(0, 255);
    return make(w, h, [&](int, int) {
        return Rgb{code(rng) / 255.0, code(rng) / 255.0, code(rng) / 255.0};
    });
}

Rgb texel(const Texture& t, int x, int y) {
    const float* p = t.texel(x, y);
    return {p[0], p[1], p[2]};
}

TexelFootprint at(double x, double y, double dxdx = 0, double dydx = 0, double dxdy = 0,
                  double dydy = 0) {
    return {x, y, dxdx, dydx, dxdy, dydy};
}

Rgb sample(const Texture& t, TextureFilter f, const TexelFootprint& fp, Wrap wrap = Wrap::repeat) {
    Rgb out;
    sample_texture(t, f, fp, wrap, out.data());
    return out;
}

void expect_near(const Rgb& got, const Rgb& want, double tol, const std::string& what = "") {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], tol) << what << " channel " << c;
}

Rgb mix(const Rgb& a, double wa, const Rgb& b, double wb) {
    return {wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2]};
}

// The average of the texture as piecewise-constant texels over [x0, x1) x [y0, y1), the image
// repeating: each texel weighted by the area of its overlap, summed directly in double.
Rgb box_average(const Texture& t, double x0, double y0, double x1, double y1) {
    Rgb sum{0, 0, 0};
    for (int j = int(std::floor(y0)); j < int(std::ceil(y1)); ++j)
        for (int i = int(std::floor(x0)); i < int(std::ceil(x1)); ++i) {
            const double wx = std::min(x1, i + 1.0) - std::max(x0, double(i));
            const double wy = std::min(y1, j + 1.0) - std::max(y0, double(j));
            const Rgb v = texel(t, ((i % t.width) + t.width) % t.width,
                                ((j % t.height) + t.height) % t.height);
            for (int c = 0; c < 3; ++c)
                sum[c] += wx * wy * v[c];
        }
    const double area = (x1 - x0) * (y1 - y0);
    return {sum[0] / area, sum[1] / area, sum[2] / area};
}

// ---- POV-Ray's point filters ----

// Catmull-Rom (a = -1/2) at fraction p, worked by hand: for p = 1/4, q = 3/4,
//   w0 = -p q^2 / 2 = -9/128, w1 = q (q (3p + 1) + 1) / 2 = 111/128,
//   w2 = p (p (3q + 1) + 1) / 2 = 29/128, w3 = -q p^2 / 2 = -3/128.
// Every value is a dyadic rational, so double computes them exactly.
TEST(TextureSample, CubicWeightsMatchHandWorkedValues) {
    double w[4];
    cubic_weights(0.25, w);
    EXPECT_EQ(w[0], -0.0703125);
    EXPECT_EQ(w[1], 0.8671875);
    EXPECT_EQ(w[2], 0.2265625);
    EXPECT_EQ(w[3], -0.0234375);
    cubic_weights(0.75, w);  // the mirror image
    EXPECT_EQ(w[0], -0.0234375);
    EXPECT_EQ(w[1], 0.2265625);
    EXPECT_EQ(w[2], 0.8671875);
    EXPECT_EQ(w[3], -0.0703125);
    cubic_weights(0.5, w);  // -1/16, 9/16, 9/16, -1/16
    EXPECT_EQ(w[0], -0.0625);
    EXPECT_EQ(w[1], 0.5625);
    EXPECT_EQ(w[2], 0.5625);
    EXPECT_EQ(w[3], -0.0625);
    cubic_weights(0.0, w);  // interpolating: the texel itself
    EXPECT_EQ(w[0], 0.0);
    EXPECT_EQ(w[1], 1.0);
    EXPECT_EQ(w[2], 0.0);
    EXPECT_EQ(w[3], 0.0);
    // At any p the weights sum to 1 and reproduce a linear function (their centroid is p
    // past the second texel).
    for (double p = 0.0; p < 1.0; p += 0.0625) {
        cubic_weights(p, w);
        EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15) << p;
        EXPECT_NEAR(-w[0] + w[2] + 2 * w[3], p, 1e-15) << p;
    }
}

TEST(TextureSample, NearestPicksTheTruncatedTexel) {
    const Texture t = make(4, 3, [](int x, int y) { return Rgb{double(x), double(y), 0}; });
    EXPECT_EQ(sample(t, TextureFilter::nearest, at(0, 0)), (Rgb{0, 0, 0}));
    EXPECT_EQ(sample(t, TextureFilter::nearest, at(2.999, 0.5)), (Rgb{2, 0, 0}));
    EXPECT_EQ(sample(t, TextureFilter::nearest, at(3.0, 2.9999)), (Rgb{3, 2, 0}));
    EXPECT_EQ(sample(t, TextureFilter::nearest, at(1.5, 1.0)), (Rgb{1, 1, 0}));
    // The footprint is ignored by the point filters.
    EXPECT_EQ(sample(t, TextureFilter::nearest, at(1.5, 1.0, 9, 9, 9, 9)), (Rgb{1, 1, 0}));
}

TEST(TextureSample, BilinearIsTheTexelAtItsCentreAndTheAverageBetween) {
    const Texture t = random_codes(5, 4, 11);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x) {
            EXPECT_EQ(sample(t, TextureFilter::bilinear, at(x + 0.5, y + 0.5)), texel(t, x, y));
            EXPECT_EQ(sample(t, TextureFilter::bicubic, at(x + 0.5, y + 0.5)), texel(t, x, y));
        }
    for (int y = 0; y + 1 < 4; ++y)
        for (int x = 0; x + 1 < 5; ++x) {
            const Rgb a = texel(t, x, y), b = texel(t, x + 1, y), c = texel(t, x, y + 1),
                      d = texel(t, x + 1, y + 1);
            expect_near(sample(t, TextureFilter::bilinear, at(x + 1.0, y + 0.5)),
                        mix(a, 0.5, b, 0.5), 1e-15, "between two in a row");
            expect_near(sample(t, TextureFilter::bilinear, at(x + 0.5, y + 1.0)),
                        mix(a, 0.5, c, 0.5), 1e-15, "between two in a column");
            expect_near(sample(t, TextureFilter::bilinear, at(x + 1.0, y + 1.0)),
                        mix(mix(a, 0.25, b, 0.25), 1, mix(c, 0.25, d, 0.25), 1), 1e-15,
                        "between four");
        }
    // Hand-worked: x = 1.25 is three quarters of the way from texel 0's centre (0.5) to
    // texel 1's (1.5): 1/4 of texel 0, 3/4 of texel 1.
    const Texture ramp = make(3, 1, [](int x, int) { return Rgb{10.0 * (x + 1), 0, 0}; });
    EXPECT_EQ(sample(ramp, TextureFilter::bilinear, at(1.25, 0.5))[0], 17.5);
}

// Half a texel from the left edge: repeat blends in the last column (weight 1/4 at a quarter
// texel in), clamp the first column's own value; the same for rows.
TEST(TextureSample, EdgesRepeatOrClamp) {
    const Texture t = random_codes(4, 3, 5);
    for (int y = 0; y < 3; ++y) {
        const Rgb first = texel(t, 0, y), last = texel(t, 3, y);
        expect_near(sample(t, TextureFilter::bilinear, at(0.25, y + 0.5), Wrap::repeat),
                    mix(last, 0.25, first, 0.75), 1e-15, "repeat, left");
        expect_near(sample(t, TextureFilter::bilinear, at(3.75, y + 0.5), Wrap::repeat),
                    mix(last, 0.75, first, 0.25), 1e-15, "repeat, right");
        EXPECT_EQ(sample(t, TextureFilter::bilinear, at(0.25, y + 0.5), Wrap::clamp), first);
        EXPECT_EQ(sample(t, TextureFilter::bilinear, at(3.75, y + 0.5), Wrap::clamp), last);
    }
    for (int x = 0; x < 4; ++x) {
        const Rgb top = texel(t, x, 0), bottom = texel(t, x, 2);
        expect_near(sample(t, TextureFilter::bilinear, at(x + 0.5, 0.0), Wrap::repeat),
                    mix(top, 0.5, bottom, 0.5), 1e-15, "repeat, top");
        EXPECT_EQ(sample(t, TextureFilter::bilinear, at(x + 0.5, 0.0), Wrap::clamp), top);
        EXPECT_EQ(sample(t, TextureFilter::bilinear, at(x + 0.5, 3.0 - 1e-12), Wrap::clamp),
                  bottom);
    }
    // Bicubic reads two texels either side: at the left edge, repeat reaches columns 2 and 3.
    double w[4];
    cubic_weights(0.75, w);  // x = 0.25: xs = 0.75, ix = 0, texels -2, -1, 0, 1
    const Rgb got = sample(t, TextureFilter::bicubic, at(0.25, 1.5), Wrap::repeat);
    Rgb want{0, 0, 0};
    const int cols[4] = {2, 3, 0, 1};
    for (int i = 0; i < 4; ++i)
        want = mix(want, 1, texel(t, cols[i], 1), w[i]);
    expect_near(got, want, 1e-15, "bicubic, repeat");
    const int clamped[4] = {0, 0, 0, 1};
    want = {0, 0, 0};
    for (int i = 0; i < 4; ++i)
        want = mix(want, 1, texel(t, clamped[i], 1), w[i]);
    expect_near(sample(t, TextureFilter::bicubic, at(0.25, 1.5), Wrap::clamp), want, 1e-15,
                "bicubic, clamp");
}

// A texture sampling the plane a X + b Y + c at its texel centres (exact in float): bilinear
// and bicubic both give the plane back wherever their texels lie inside the image (bicubic
// reads texels ix - 2 ... ix + 1 of ix = int(X + 1/2), so X in [1.5, w - 1.5)).
TEST(TextureSample, BicubicReproducesALinearRampAwayFromEdges) {
    const double a = 3, b = -2, c = 0.25;
    const Texture t = make(16, 12, [&](int x, int y) {
        const double v = a * (x + 0.5) + b * (y + 0.5) + c;
        return Rgb{v, -v, 2 * v};
    });
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(1.5, 14.5 - 1e-9), uy(1.5, 10.5 - 1e-9);
    for (int n = 0; n < 500; ++n) {
        const double X = ux(rng), Y = uy(rng);
        const double v = a * X + b * Y + c;
        expect_near(sample(t, TextureFilter::bicubic, at(X, Y)), {v, -v, 2 * v}, 1e-12, "bicubic");
        expect_near(sample(t, TextureFilter::bilinear, at(X, Y)), {v, -v, 2 * v}, 1e-12,
                    "bilinear");
    }
    // At the edge the repeat wrap breaks the ramp (the last column follows the first), so
    // the test above would notice a filter reading the wrong texels.
    const double v = a * 0.75 + b * 5.5 + c;
    EXPECT_GT(std::abs(sample(t, TextureFilter::bicubic, at(0.75, 5.5))[0] - v), 1.0);
}

// ---- The footprint filters ----

// Footprints of 1, 2, 4, 8, 16 texels select levels 0 to 4, and at a level-L texel centre
// trilinear reads that texel alone: the average of the 2^L x 2^L block it covers, summed here
// directly. A footprint's length counts, not its direction, and its longer axis decides.
TEST(TextureSample, MipmapReadsTheLevelOfItsFootprint) {
    const Texture t = random_codes(16, 16, 21);
    for (int level = 0; level <= 4; ++level) {
        const int k = 1 << level;
        for (int j = 0; j < 16 / k; ++j)
            for (int i = 0; i < 16 / k; ++i) {
                const double X = (i + 0.5) * k, Y = (j + 0.5) * k;
                const Rgb want = box_average(t, i * k, j * k, (i + 1) * k, (j + 1) * k);
                const std::string what = "level " + std::to_string(level);
                expect_near(sample(t, TextureFilter::mipmap, at(X, Y, k, 0, 0, k)), want, 1e-6,
                            what);
                const double d = k / std::sqrt(2.0);  // rotated by 45 degrees
                expect_near(sample(t, TextureFilter::mipmap, at(X, Y, d, d, -d, d)), want, 1e-6,
                            what + " rotated");
                expect_near(sample(t, TextureFilter::mipmap, at(X, Y, 0.5, 0, 0, k)), want, 1e-6,
                            what + " longer axis");
            }
    }
    // Between powers of two the level is log2 of the width, blended linearly.
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(0.0, 16.0);
    for (int n = 0; n < 100; ++n) {
        const double X = u(rng), Y = u(rng);
        const double f = std::log2(3.0) - 1;
        const Rgb two = sample(t, TextureFilter::mipmap, at(X, Y, 2, 0, 0, 2));
        const Rgb four = sample(t, TextureFilter::mipmap, at(X, Y, 4, 0, 0, 4));
        expect_near(sample(t, TextureFilter::mipmap, at(X, Y, 3, 0, 0, 3)),
                    mix(two, 1 - f, four, f), 1e-6, "width 3");
    }
}

// Zero derivatives (a point, or magnification) read level 0: the bilinear filter. Infinite or
// NaN ones read the last level, the image's mean, and never produce NaN.
TEST(TextureSample, MipmapAtZeroAndNonFiniteFootprints) {
    const Texture t = random_codes(16, 8, 8);
    const Rgb mean = box_average(t, 0, 0, 16, 8);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> ux(0.0, 16.0), uy(0.0, 8.0);
    for (int n = 0; n < 200; ++n) {
        const double X = ux(rng), Y = uy(rng);
        expect_near(sample(t, TextureFilter::mipmap, at(X, Y)),
                    sample(t, TextureFilter::bilinear, at(X, Y)), 1e-6, "zero footprint");
        expect_near(sample(t, TextureFilter::mipmap, at(X, Y, 0.3, 0, 0, 0.2)),
                    sample(t, TextureFilter::bilinear, at(X, Y)), 1e-6, "magnified");
        for (const TexelFootprint& f : {at(X, Y, inf, 0, 0, 1), at(X, Y, 1, 0, 0, -inf),
                                        at(X, Y, nan, 0, 0, 1), at(X, Y, nan, nan, nan, nan)}) {
            for (TextureFilter filter : {TextureFilter::mipmap, TextureFilter::anisotropic}) {
                const Rgb got = sample(t, filter, f);
                for (int c = 0; c < 3; ++c)
                    ASSERT_TRUE(std::isfinite(got[c]));
                expect_near(got, mean, 1e-6, "non-finite footprint");
            }
        }
    }
}

TEST(TextureSample, AnisotropicEqualsMipmapForARoundFootprint) {
    const Texture t = random_codes(64, 64, 13);
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> u(0.0, 64.0), width(0.25, 40.0);
    for (int n = 0; n < 500; ++n) {
        const double X = u(rng), Y = u(rng), k = width(rng);
        for (const TexelFootprint& f : {at(X, Y, k, 0, 0, k), at(X, Y, 0, k, -k, 0)})
            EXPECT_EQ(sample(t, TextureFilter::anisotropic, f), sample(t, TextureFilter::mipmap, f))
                << X << " " << Y << " " << k;
    }
}

// A 16:1 footprint: mip-mapping blurs 16 texels across it as well as along, the anisotropic
// probes keep its width of one texel. Against the exact box average of the footprint's
// rectangle, anisotropic must be much the closer. Here it is exact: 16 level-0 bilinear probes
// one texel apart weigh each texel by the sum of 16 unit tents, which is the overlap of the
// 16-texel box with that texel (the same trapezoid), and across the footprint one bilinear
// tap is the one-texel box. Measured: mipmap 0.046, anisotropic 2.7e-9 (float texels).
TEST(TextureSample, AnisotropicIsSharperForALongFootprint) {
    const Texture t = random_codes(256, 256, 15);
    std::mt19937_64 rng(16);
    std::uniform_real_distribution<double> u(0.0, 256.0);
    double err_mip = 0, err_aniso = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        const double X = u(rng), Y = u(rng);
        const bool along_x = i % 2 == 0;  // the long axis along a row, or down a column
        const TexelFootprint f = along_x ? at(X, Y, 16, 0, 0, 1) : at(X, Y, 0, 16, 1, 0);
        const Rgb want = along_x ? box_average(t, X - 8, Y - 0.5, X + 8, Y + 0.5)
                                 : box_average(t, X - 0.5, Y - 8, X + 0.5, Y + 8);
        const Rgb mip = sample(t, TextureFilter::mipmap, f);
        const Rgb aniso = sample(t, TextureFilter::anisotropic, f);
        for (int c = 0; c < 3; ++c) {
            err_mip += std::abs(mip[c] - want[c]) / (3 * n);
            err_aniso += std::abs(aniso[c] - want[c]) / (3 * n);
        }
    }
    std::cout << "16:1 footprint, mean |error| against the box average: mipmap " << err_mip
              << ", anisotropic " << err_aniso << "\n";
    ::testing::Test::RecordProperty("mipmap_error", std::to_string(err_mip));
    ::testing::Test::RecordProperty("anisotropic_error", std::to_string(err_aniso));
    EXPECT_LT(err_aniso, 0.5 * err_mip);
    EXPECT_LT(err_aniso, 1e-6);
}

// The SAT filter's box is at least one texel wide: one texel at a fractional position overlaps
// the four texels bilinear reads with bilinear's weights, so the two agree (both wraps). Over
// a larger footprint it is the exact average of the footprint's bounding box. The reference
// sums the float texels, float(k / 255), within 3e-8 of the codes k / 255 the table sums
// exactly; hence 1e-7.
TEST(TextureSample, SatIsBilinearForOneTexelAndTheBoxAverageBeyond) {
    const Texture t = random_codes(12, 10, 17);
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> ux(0.0, 12.0), uy(0.0, 10.0);
    for (int n = 0; n < 500; ++n) {
        const double X = ux(rng), Y = uy(rng);
        for (Wrap wrap : {Wrap::repeat, Wrap::clamp}) {
            const Rgb bilinear = sample(t, TextureFilter::bilinear, at(X, Y), wrap);
            expect_near(sample(t, TextureFilter::sat, at(X, Y, 1, 0, 0, 1), wrap), bilinear, 1e-6,
                        "one texel");
            expect_near(sample(t, TextureFilter::sat, at(X, Y), wrap), bilinear, 1e-6,
                        "zero footprint");
        }
        // 6 x 4 texels, axis-aligned: the box [X - 3, X + 3) x [Y - 2, Y + 2), tiled.
        expect_near(sample(t, TextureFilter::sat, at(X, Y, 6, 0, 0, 4)),
                    box_average(t, X - 3, Y - 2, X + 3, Y + 2), 1e-7, "6 x 4");
        // A sheared footprint: its bounding box, half of |4| + |-1| by half of |2| + |3|.
        expect_near(sample(t, TextureFilter::sat, at(X, Y, 4, 2, -1, 3)),
                    box_average(t, X - 2.5, Y - 2.5, X + 2.5, Y + 2.5), 1e-7, "sheared");
        // Larger than the image: whole periods plus the pieces.
        expect_near(sample(t, TextureFilter::sat, at(X, Y, 30, 0, 0, 23)),
                    box_average(t, X - 15, Y - 11.5, X + 15, Y + 11.5), 1e-7, "many tiles");
    }
}

}  // namespace
}  // namespace specula
