// SPDX-License-Identifier: Apache-2.0
// Texture's lazy filters: nothing built until asked, built once (also when many threads ask
// first at once), built from the texture's own texels, and counted by memory_bytes().
#include <cstddef>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "imaging/texture_cache.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

Texture gradient(int w, int h) {
    Texture tex;
    tex.width = w;
    tex.height = h;
    tex.channels = 3;
    tex.texels.resize(std::size_t(w) * h * 3);
    for (std::size_t i = 0; i < tex.texels.size(); ++i)
        tex.texels[i] = float(i % 97) / 97.0f;
    return tex;
}

TEST(TextureFilters, BuiltOnFirstUseOnlyAndCounted) {
    const Texture tex = gradient(8, 4);
    const std::size_t texels = 8 * 4 * 3 * sizeof(float);
    EXPECT_EQ(tex.bytes(), texels);
    const MipPyramid& mips = tex.mips();
    EXPECT_EQ(&tex.mips(), &mips);
    EXPECT_EQ(mips.levels(), 4);
    EXPECT_EQ(mips.level(0).texels, tex.texels.data());  // level 0 is the texels, not a copy
    EXPECT_EQ(tex.bytes(), texels + mips.bytes());
    const SummedAreaTable& sat = tex.summed_area();
    EXPECT_EQ(&tex.summed_area(), &sat);
    EXPECT_EQ(tex.bytes(), texels + mips.bytes() + sat.bytes());
    double avg[3];
    sat.box_average(0, 0, 8, 4, avg);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(avg[c], mips.level(3).texels[c], 1e-6);  // both are the image's mean
}

TEST(TextureFilters, ConcurrentFirstCallsBuildOnce) {
    const Texture tex = gradient(64, 64);
    std::vector<const MipPyramid*> mips(8);
    std::vector<const SummedAreaTable*> sats(8);
    std::vector<std::thread> threads;
    for (int i = 0; i < 8; ++i)
        threads.emplace_back([&, i] {
            mips[i] = &tex.mips();
            sats[i] = &tex.summed_area();
        });
    for (auto& t : threads)
        t.join();
    for (int i = 1; i < 8; ++i) {
        EXPECT_EQ(mips[i], mips[0]);
        EXPECT_EQ(sats[i], sats[0]);
    }
}

TEST(TextureFilters, ACopyBuildsFromItsOwnTexels) {
    const Texture a = gradient(4, 4);
    a.mips();
    Texture b = a;
    EXPECT_EQ(b.bytes(), b.texels.size() * sizeof(float));  // unbuilt
    EXPECT_EQ(b.mips().level(0).texels, b.texels.data());
}

TEST(TextureFilters, MemoryBytesOfTheCacheCountsBuiltFilters) {
    test_util::TempDir tmp("tex-filters");
    const std::string file = tmp.file("t.exr");
    const std::vector<float> px(4 * 2 * 3, 0.25f);
    {
        OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::FLOAT);
        auto out = OIIO::ImageOutput::create(file);
        ASSERT_TRUE(out && out->open(file, spec) &&
                    out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
    }
    TextureCache cache(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG));
    const auto tex = cache.get(file, "raw");
    EXPECT_EQ(cache.memory_bytes(), px.size() * sizeof(float));
    const std::size_t extra = tex->mips().bytes() + tex->summed_area().bytes();
    EXPECT_GT(extra, 0u);
    EXPECT_EQ(cache.memory_bytes(), px.size() * sizeof(float) + extra);
    EXPECT_EQ(cache.entries()[0].bytes, cache.memory_bytes());
}

}  // namespace
}  // namespace specula
