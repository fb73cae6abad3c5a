// SPDX-License-Identifier: Apache-2.0
// SummedAreaTable: every rectangle of small images against brute-force sums (exact for codes),
// clamped, fractional and wrapped (u, v) rectangles, and the project's precision requirement
// on a 4096^2 16-bit texture.
#include "imaging/summed_area.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace specula {
namespace {

using Storage = SummedAreaTable::Storage;

// A fixed-seed LCG (Knuth's MMIX constants): the same values on every platform.
struct Lcg {
    std::uint64_t state;
    std::uint64_t bits() { return state = state * 6364136223846793005ULL + 1442695040888963407ULL; }
    double next() { return double(bits() >> 11) * 0x1p-53; }
    std::uint32_t code() { return std::uint32_t(bits() >> 48); }  // 16 bits, the best ones
    int below(int n) { return int(next() * n); }
};

struct Image {
    int w, h, c;
    std::vector<float> v;
    float at(int x, int y, int k) const { return v[(std::size_t(y) * w + x) * c + k]; }
};

Image random_floats(int w, int h, int c, std::uint64_t seed) {
    Lcg lcg{seed};
    Image img{w, h, c, std::vector<float>(std::size_t(w) * h * c)};
    for (float& x : img.v)
        x = float(lcg.next());
    return img;
}

Image random_codes(int w, int h, int c, std::uint64_t seed) {
    Lcg lcg{seed};
    Image img{w, h, c, std::vector<float>(std::size_t(w) * h * c)};
    for (float& x : img.v)
        x = float(lcg.code() / 65535.0);
    return img;
}

long double brute_sum(const Image& img, int x0, int y0, int x1, int y1, int k) {
    long double s = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            s += img.at(x, y, k);
    return s;
}

double brute_average(const Image& img, int x0, int y0, int x1, int y1, int k) {
    return double(brute_sum(img, x0, y0, x1, y1, k) / ((long double)(x1 - x0) * (y1 - y0)));
}

TEST(SummedAreaTable, EveryRectangleOfARandomFloatImage) {
    const Image img = random_floats(13, 7, 3, 1);
    const SummedAreaTable sat(img.v.data(), img.w, img.h, img.c);
    ASSERT_EQ(sat.storage(), Storage::double_offset);
    EXPECT_EQ(sat.bytes(), (14 * 8 * 3 + 3) * sizeof(double));
    double out[3];
    for (int y0 = 0; y0 < img.h; ++y0)
        for (int y1 = y0 + 1; y1 <= img.h; ++y1)
            for (int x0 = 0; x0 < img.w; ++x0)
                for (int x1 = x0 + 1; x1 <= img.w; ++x1) {
                    sat.box_average(x0, y0, x1, y1, out);
                    for (int k = 0; k < img.c; ++k)
                        ASSERT_NEAR(out[k], brute_average(img, x0, y0, x1, y1, k), 1e-15)
                            << x0 << " " << y0 << " " << x1 << " " << y1;
                }
}

TEST(SummedAreaTable, EveryRectangleOfRandomCodesIsExact) {
    const Image img = random_codes(11, 9, 2, 2);
    const SummedAreaTable sat(img.v.data(), img.w, img.h, img.c);
    ASSERT_EQ(sat.storage(), Storage::exact_codes);
    double out[2];
    for (int y0 = 0; y0 < img.h; ++y0)
        for (int y1 = y0 + 1; y1 <= img.h; ++y1)
            for (int x0 = 0; x0 < img.w; ++x0)
                for (int x1 = x0 + 1; x1 <= img.w; ++x1) {
                    sat.box_average(x0, y0, x1, y1, out);
                    for (int k = 0; k < img.c; ++k) {
                        std::uint64_t codes = 0;
                        for (int y = y0; y < y1; ++y)
                            for (int x = x0; x < x1; ++x)
                                codes += std::uint64_t(std::lround(img.at(x, y, k) * 65535.0));
                        const double exact =
                            double(codes) / 65535.0 / (double(x1 - x0) * (y1 - y0));
                        ASSERT_EQ(out[k], exact) << x0 << " " << y0 << " " << x1 << " " << y1;
                    }
                }
}

TEST(SummedAreaTable, EightBitCodesAreCodesAndOtherValuesAreNot) {
    std::vector<float> eight = {0.0f, float(1 / 255.0), float(254 / 255.0), 1.0f};
    EXPECT_EQ(SummedAreaTable(eight.data(), 2, 2, 1).storage(), Storage::exact_codes);
    std::vector<float> linear = {0.0f, 0.1f, 0.5f, 1.0f};  // 0.1 is no k / 65535
    EXPECT_EQ(SummedAreaTable(linear.data(), 2, 2, 1).storage(), Storage::double_offset);
    EXPECT_THROW(SummedAreaTable(linear.data(), 2, 2, 1, Storage::exact_codes),
                 std::invalid_argument);
    EXPECT_EQ(SummedAreaTable(eight.data(), 2, 2, 1, Storage::double_offset).storage(),
              Storage::double_offset);
    std::vector<float> bad = {0.0f, std::numeric_limits<float>::infinity()};
    EXPECT_THROW(SummedAreaTable(bad.data(), 2, 1, 1), std::invalid_argument);
    EXPECT_THROW(SummedAreaTable(nullptr, 2, 1, 1), std::invalid_argument);
}

TEST(SummedAreaTable, RectanglesAreClampedToTheImage) {
    const Image img = random_floats(6, 5, 1, 3);
    const SummedAreaTable sat(img.v.data(), img.w, img.h, img.c);
    double out = 0;
    sat.box_average(-5, -5, 100, 100, &out);
    EXPECT_NEAR(out, brute_average(img, 0, 0, 6, 5, 0), 1e-15);
    sat.box_average(3, 1, 3, 4, &out);  // empty in x: column 3
    EXPECT_NEAR(out, brute_average(img, 3, 1, 4, 4, 0), 1e-15);
    sat.box_average(9, 9, 12, 12, &out);  // beyond the corner: the corner texel
    EXPECT_NEAR(out, img.at(5, 4, 0), 1e-15);
}

TEST(SummedAreaTable, FractionalCornersWeighTheTexelsTheyCut) {
    const float img[] = {1, 2, 3, 4};  // 4x1
    const SummedAreaTable sat(img, 4, 1, 1);
    double out = 0;
    sat.box_average_uv(0.125, 0, 0.625, 1, Wrap::clamp, &out);  // texels [0.5, 2.5)
    EXPECT_DOUBLE_EQ(out, (0.5 * 1 + 2 + 0.5 * 3) / 2);
    sat.box_average_uv(0.3, 0, 0.45, 1, Wrap::clamp, &out);  // inside texel 1
    EXPECT_DOUBLE_EQ(out, 2.0);
    sat.box_average_uv(0.6, 0.5, 0.6, 0.5, Wrap::repeat, &out);  // a point: texel 2
    EXPECT_DOUBLE_EQ(out, 3.0);
}

TEST(SummedAreaTable, WrappedRectanglesSplitAtTheEdges) {
    const Image img = random_floats(8, 4, 2, 4);
    const SummedAreaTable sat(img.v.data(), img.w, img.h, img.c);
    double out[2];
    // Columns 6, 7, 0, 1, all rows: across the right edge, and the same from negative u.
    for (double shift : {0.0, -1.0, 3.0}) {
        sat.box_average_uv(shift + 6 / 8.0, 0, shift + 10 / 8.0, 1, Wrap::repeat, out);
        for (int k = 0; k < 2; ++k)
            EXPECT_NEAR(
                out[k],
                double((brute_sum(img, 6, 0, 8, 4, k) + brute_sum(img, 0, 0, 2, 4, k)) / 16),
                1e-15);
    }
    // Across the corner: columns 7, 0 and rows 3, 0.
    sat.box_average_uv(7 / 8.0, 3 / 4.0, 9 / 8.0, 5 / 4.0, Wrap::repeat, out);
    for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(
            out[k],
            (double(img.at(7, 3, k)) + img.at(0, 3, k) + img.at(7, 0, k) + img.at(0, 0, k)) / 4.0,
            1e-15);
    // Two and a half periods in u: twice the whole rows, then half of them.
    sat.box_average_uv(0, 0, 2.5, 1, Wrap::repeat, out);
    for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(
            out[k],
            double((2 * brute_sum(img, 0, 0, 8, 4, k) + brute_sum(img, 0, 0, 4, 4, k)) / 80),
            1e-15);
    // Clamp: four texels left of the edge read column 0, then columns 0 and 1.
    sat.box_average_uv(-0.5, 0, 2 / 8.0, 1, Wrap::clamp, out);
    for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(
            out[k],
            double((5 * brute_sum(img, 0, 0, 1, 4, k) + brute_sum(img, 1, 0, 2, 4, k)) / 24),
            1e-15);
    // An unbounded footprint is the whole image.
    sat.box_average_uv(0, 0, std::numeric_limits<double>::infinity(), 1, Wrap::repeat, out);
    for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(out[k], brute_average(img, 0, 0, 8, 4, k), 1e-15);
}

TEST(SummedAreaTable, ConstantImageAveragesToItselfEverywhere) {
    const std::vector<float> img(9 * 5, 0.3f);
    const SummedAreaTable sat(img.data(), 9, 5, 1);
    Lcg lcg{9};
    for (Wrap wrap : {Wrap::repeat, Wrap::clamp})
        for (int i = 0; i < 200; ++i) {
            const double u0 = 6 * lcg.next() - 3, v0 = 6 * lcg.next() - 3;
            double out = 0;
            sat.box_average_uv(u0, v0, u0 + 3 * lcg.next(), v0 + 3 * lcg.next(), wrap, &out);
            ASSERT_NEAR(out, 0.3f, 1e-12);
        }
}

// The project's requirement: every box average over a 4096^2 16-bit texture within 1e-6
// (relative) of the direct sum. The reference is exact: per-row prefix sums of the codes in
// integers, a rectangle summing its rows, independent of the 2D table. A few rectangles are
// also summed directly over the float texels in long double.
TEST(SummedAreaTable, BoxAveragesOfA4096SquaredSixteenBitTextureKeepPrecision) {
    const auto start = std::chrono::steady_clock::now();
    const int n = 4096;
    Lcg lcg{20261215};
    std::vector<std::uint16_t> codes(std::size_t(n) * n);
    std::vector<float> texels(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i) {
        codes[i] = std::uint16_t(lcg.code());
        texels[i] = float(codes[i] / 65535.0);
    }
    std::vector<std::uint32_t> rows(std::size_t(n) * (n + 1));  // a row sums to < 2^28
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            rows[std::size_t(y) * (n + 1) + x + 1] =
                rows[std::size_t(y) * (n + 1) + x] + codes[std::size_t(y) * n + x];
    const auto exact_average = [&](int x0, int y0, int x1, int y1) {
        std::uint64_t s = 0;
        for (int y = y0; y < y1; ++y)
            s += rows[std::size_t(y) * (n + 1) + x1] - rows[std::size_t(y) * (n + 1) + x0];
        return (long double)s / 65535.0L / ((long double)(x1 - x0) * (y1 - y0));
    };
    struct Rect {
        int x0, y0, x1, y1;
    };
    std::vector<Rect> rects = {{0, 0, n, n}, {n - 1, n - 1, n, n}, {0, 0, 1, 1}, {n - 2, 0, n, n}};
    while (rects.size() < 70) {  // 1x1, where a float table is worst (far from the origin)
        const int x = n - 1 - lcg.below(n / 4), y = n - 1 - lcg.below(n / 4);
        rects.push_back({x, y, x + 1, y + 1});
    }
    while (rects.size() < 130) {  // small boxes anywhere
        const int x = lcg.below(n - 16), y = lcg.below(n - 16);
        rects.push_back({x, y, x + 1 + lcg.below(16), y + 1 + lcg.below(16)});
    }
    while (rects.size() < 200) {  // any box
        int x0 = lcg.below(n), x1 = lcg.below(n), y0 = lcg.below(n), y1 = lcg.below(n);
        if (x0 > x1) std::swap(x0, x1);
        if (y0 > y1) std::swap(y0, y1);
        rects.push_back({x0, y0, x1 + 1, y1 + 1});
    }
    // Relative error; a rectangle of zeros must give exactly 0 (the reference is exact).
    const auto relative = [](double got, long double want) {
        if (want == 0) return got == 0 ? 0.0 : std::numeric_limits<double>::infinity();
        return double(std::abs((long double)got - want) / want);
    };
    for (Storage storage : {Storage::automatic, Storage::double_offset}) {
        const auto built = std::chrono::steady_clock::now();
        const SummedAreaTable sat(texels.data(), n, n, 1, storage);
        const double build_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
        double worst = 0, worst_direct = 0;
        for (std::size_t i = 0; i < rects.size(); ++i) {
            const Rect& r = rects[i];
            double got = 0;
            sat.box_average(r.x0, r.y0, r.x1, r.y1, &got);
            const double err = relative(got, exact_average(r.x0, r.y0, r.x1, r.y1));
            worst = std::max(worst, err);
            ASSERT_LE(err, 1e-6) << "rectangle " << i << ": " << r.x0 << " " << r.y0 << " " << r.x1
                                 << " " << r.y1;
            if (i < 8) {  // the literal direct sum of the float texels, the first few only
                long double s = 0;
                for (int y = r.y0; y < r.y1; ++y)
                    for (int x = r.x0; x < r.x1; ++x)
                        s += texels[std::size_t(y) * n + x];
                const double e = relative(got, s / ((long double)(r.x1 - r.x0) * (r.y1 - r.y0)));
                worst_direct = std::max(worst_direct, e);
                ASSERT_LE(e, 1e-6) << "rectangle " << i;
            }
        }
        EXPECT_EQ(sat.bytes(), std::size_t(n + 1) * (n + 1) * 8 +
                                   (sat.storage() == Storage::double_offset ? sizeof(double) : 0));
        std::cout << (sat.storage() == Storage::exact_codes ? "exact_codes" : "double_offset")
                  << ": build " << build_s << " s, worst relative error " << worst
                  << " against exact code sums, " << worst_direct << " against direct float sums\n";
        RecordProperty(
            sat.storage() == Storage::exact_codes ? "worst_exact_codes" : "worst_double_offset",
            std::to_string(worst));
    }
    // Printed, not asserted: the build's speed is a benchmark's subject (BM_SummedAreaBuild in
    // bench/texture_bench.cpp), since a timed unit test fails on a loaded machine.
    std::cout << "total "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              << " s\n";
}

}  // namespace
}  // namespace specula
