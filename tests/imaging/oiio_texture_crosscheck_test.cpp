// SPDX-License-Identifier: Apache-2.0
// Our trilinear mip-map filter against OpenImageIO's TextureSystem (bilinear within a level,
// trilinear between levels, periodic wrap, both set explicitly) on the same textures and
// footprints: a check of our filter by an independent implementation, not a dependency of the
// renderer (docs/textures.md, "Cross-check against OpenImageIO's TextureSystem").
//
// Why the two differ, and by how much at most. Both build the pyramid with a 2x2 box filter
// (a power-of-two square texture, so the levels are identical up to float rounding), both
// read a level bilinearly with texel centres at +0.5 and v down from row 0, and for an
// isotropic footprint of W level-0 texels both pick the same two levels L - 1 and L around it
// (2^(L-1) < W <= 2^L). They blend them differently: ours by the fraction of log2 W, OIIO
// linearly in the width, 2 W / 2^L - 1 (texturesys.cpp, texture_lookup_trilinear_mipmap). With
// r = W / 2^(L-1) in (1, 2] the weights are log2 r and r - 1, which differ by at most
// max(log2 r - (r - 1)) = 0.0861 (at r = 1 / ln 2). So at each point
//   |ours - oiio| <= 0.0861 |B_L - B_(L-1)| + float rounding,
// B_k the bilinear lookup in level k (ours at W = 2^k, which is exactly that). The test
// asserts that per point, and that OIIO equals our levels blended with its own weight to
// float precision, which pins the levels, the texel centres and the v direction. Exactly at
// powers of two the weights agree and the filters must match to rounding. A filter reading
// the wrong level (W doubled) is shown to break the bound and to multiply the mean difference.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/texture.h>
#include <gtest/gtest.h>

#include "imaging/texture.h"
#include "imaging/texture_sample.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

constexpr int kSize = 256;  // square: OIIO scales its level choice by the width alone
constexpr double kPi = 3.1415926535897932384626433832795;
// max over r in (1, 2] of log2 r - (r - 1): at r = 1 / ln 2.
const double kMaxBlendGap = std::log2(1 / std::log(2.0)) - (1 / std::log(2.0) - 1);
// Float storage and float arithmetic in OIIO's lookups: a few ulps of values near 1.
constexpr double kRounding = 2e-6;

Texture make_texture(bool noise) {
    Texture t;
    t.width = t.height = kSize;
    t.channels = 3;
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double a = 2 * kPi * (x + 0.5) / kSize, b = 2 * kPi * (y + 0.5) / kSize;
            if (noise) {
                t.texels.insert(t.texels.end(), {u(rng), u(rng), u(rng)});
            } else {  // periodic, and not symmetric under a flip of x or y
                t.texels.insert(t.texels.end(),
                                {float(0.5 + 0.3 * std::sin(3 * a + 0.4) * std::cos(2 * b + 0.1)),
                                 float(0.5 + 0.4 * std::sin(b + 0.7)),
                                 float(0.5 + 0.2 * std::cos(a + 2 * b + 1.1))});
            }
        }
    return t;
}

// The texture as OIIO's mip-mapped, tiled float EXR: box filter, periodic wrap.
void write_oiio_texture(const Texture& t, const std::string& file) {
    const OIIO::ImageSpec spec(t.width, t.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf src(spec);
    ASSERT_TRUE(src.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, t.texels.data()));
    OIIO::ImageSpec config;
    config.set_format(OIIO::TypeDesc::FLOAT);
    config.attribute("maketx:filtername", "box");
    config.attribute("wrapmodes", "periodic,periodic");
    config.tile_width = config.tile_height = 64;
    ASSERT_TRUE(
        OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, src, file, config))
        << OIIO::geterror();
}

struct Stats {
    double mean = 0, max = 0;
    int n = 0;
    void add(double d) {
        mean += d;
        max = std::max(max, d);
        ++n;
    }
    double average() const { return n ? mean / n : 0; }
};

class OiioCrossCheck : public ::testing::TestWithParam<bool> {};

TEST_P(OiioCrossCheck, TrilinearMatchesOiioWithinTheBlendGap) {
    const bool noise = GetParam();
    test_util::TempDir tmp("oiio-cross");
    const std::string file = tmp.file(noise ? "noise.exr" : "smooth.exr");
    const Texture tex = make_texture(noise);
    write_oiio_texture(tex, file);

    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
    OIIO::TextureOpt opt;
    opt.interpmode = OIIO::TextureOpt::InterpBilinear;
    opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
    const OIIO::ustring name(file);

    const double widths[] = {0.5, 1, 1.5, 2, 3, 4, 6, 8, 11, 16, 23, 32, 45, 64};
    std::mt19937_64 rng(noise ? 99 : 98);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Stats all, wrong_all;
    int over_bound_wrong = 0, lookups = 0;
    std::ostringstream table;
    table << std::setprecision(3) << std::scientific;
    for (const double W : widths) {
        Stats st, pred, wrong;
        const int L = W <= 1 ? 0 : int(std::ceil(std::log2(W)));
        for (int i = 0; i < 300; ++i) {
            // Exact in float, so that OIIO's float coordinates are the same point.
            const double s = float(u01(rng)), t = float(u01(rng));
            const TexelFootprint f{s * kSize, t * kSize, W, 0, 0, W};
            double ours[3], lo[3], hi[3], wrong_lod[3];
            sample_texture(tex, TextureFilter::mipmap, f, Wrap::repeat, ours);
            // The two levels OIIO blends, read by our filter at their exact widths.
            const double wl = L == 0 ? 1 : std::ldexp(1.0, L - 1), wh = std::ldexp(1.0, L);
            sample_texture(tex, TextureFilter::mipmap, {f.x, f.y, wl, 0, 0, wl}, Wrap::repeat, lo);
            sample_texture(tex, TextureFilter::mipmap, {f.x, f.y, wh, 0, 0, wh}, Wrap::repeat, hi);
            // A broken filter: one level too coarse.
            sample_texture(tex, TextureFilter::mipmap, {f.x, f.y, 2 * W, 0, 0, 2 * W}, Wrap::repeat,
                           wrong_lod);
            float theirs[3];
            ASSERT_TRUE(ts->texture(name, opt, float(s), float(t), float(W / kSize), 0.0f, 0.0f,
                                    float(W / kSize), 3, theirs))
                << ts->geterror();
            const double blend = L == 0 ? 1.0 : std::clamp(2 * W / wh - 1, 0.0, 1.0);
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(ours[c] - theirs[c]);
                const double gap = std::abs(hi[c] - lo[c]);
                st.add(d);
                all.add(d);
                EXPECT_LE(d, kMaxBlendGap * gap + kRounding)
                    << "W " << W << " at (" << s << ", " << t << ") channel " << c;
                // OIIO is our two levels blended with its own weight.
                const double p = (1 - blend) * lo[c] + blend * hi[c];
                pred.add(std::abs(p - theirs[c]));
                const double dw = std::abs(wrong_lod[c] - theirs[c]);
                wrong.add(dw);
                wrong_all.add(dw);
                if (dw > kMaxBlendGap * gap + kRounding) ++over_bound_wrong;
                ++lookups;
            }
        }
        EXPECT_LT(pred.max, kRounding) << "OIIO is not our levels blended at W " << W;
        if (W == std::ldexp(1.0, L) || W < 1) {
            EXPECT_LT(st.max, kRounding) << "W " << W;
        }
        table << "  W " << std::setw(4) << std::defaultfloat << W << std::scientific << ": mean "
              << st.average() << "  max " << st.max << "  (OIIO vs its blend of our"
              << " levels: max " << pred.max << "; one level too coarse: mean " << wrong.average()
              << ")\n";
    }
    OIIO::TextureSystem::destroy(ts);

    std::cout << (noise ? "noise" : "smooth") << " " << kSize << "^2, |ours - OIIO| per channel"
              << " (bound " << kMaxBlendGap << " |B_L - B_L-1| + " << kRounding << "):\n"
              << table.str() << "  all: mean " << all.average() << "  max " << all.max
              << "; one level too coarse: mean " << wrong_all.average() << "  max " << wrong_all.max
              << ", " << over_bound_wrong << " of " << lookups << " over the bound\n";
    RecordProperty("mean_difference", std::to_string(all.average()));
    RecordProperty("max_difference", std::to_string(all.max));
    RecordProperty("wrong_lod_mean_difference", std::to_string(wrong_all.average()));
    // The check has teeth: reading one level off is far outside what the filters' shapes allow.
    EXPECT_GT(wrong_all.average(), 4 * all.average());
    EXPECT_GT(over_bound_wrong, lookups / 4);
}

INSTANTIATE_TEST_SUITE_P(Images, OiioCrossCheck, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Noise" : "Smooth"; });

}  // namespace
}  // namespace specula
