// SPDX-License-Identifier: Apache-2.0
// The memory a texture and its filter's data cost, estimated from the size alone and checked
// before anything is decoded or built: the estimate matches what the filters keep, the check
// holds at its boundary, and the cache refuses a header (or a filter of a cached texture)
// that would not fit, naming the file, the cost and the limit.
#include "imaging/texture_memory.h"

#include <chrono>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
#include "imaging/texture_cache.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

using specula::testing::input_error;
using test_util::TempDir;

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(TextureMemory, TheEstimateIsWhatTheFiltersKeepAndBuildWith) {
    const int sizes[][2] = {{1, 1}, {2, 2}, {4, 4}, {5, 3}, {17, 9}, {64, 1}, {1, 33}};
    for (const auto& s : sizes)
        for (int c : {3, 4}) {
            const int w = s[0], h = s[1];
            std::vector<float> t(std::size_t(w) * h * c, 0.3f);
            const std::uint64_t rows = std::uint64_t(w / 2) * h * c * sizeof(double);
            EXPECT_EQ(filter_build_bytes(TextureFilter::mipmap, w, h, c),
                      MipPyramid(t.data(), w, h, c).bytes() + rows)
                << w << "x" << h << "x" << c;
            EXPECT_EQ(filter_build_bytes(TextureFilter::anisotropic, w, h, c),
                      filter_build_bytes(TextureFilter::mipmap, w, h, c));
            // 0.3 is no 16-bit code: the double sums and their means.
            EXPECT_EQ(filter_build_bytes(TextureFilter::sat, w, h, c),
                      SummedAreaTable(t.data(), w, h, c).bytes());
            const std::vector<float> codes(t.size(), 0.0f);
            EXPECT_GE(filter_build_bytes(TextureFilter::sat, w, h, c),
                      SummedAreaTable(codes.data(), w, h, c).bytes());
            for (TextureFilter f :
                 {TextureFilter::nearest, TextureFilter::bilinear, TextureFilter::bicubic})
                EXPECT_EQ(filter_build_bytes(f, w, h, c), 0u);
        }
    // The case that took 9.6 GB unchecked: a 16384^2 RGB image's table is 6 GiB.
    EXPECT_EQ(filter_build_bytes(TextureFilter::sat, 16384, 16384, 3),
              16385ull * 16385 * 3 * 8 + 24);
}

TEST(TextureMemory, TheCheckHoldsAtItsBoundaryAndNamesTheCost) {
    const std::uint64_t texels = 1000;
    const std::uint64_t need = texels + filter_build_bytes(TextureFilter::sat, 10, 10, 3);
    EXPECT_NO_THROW(check_texture_fits("t.png", 10, 10, 3, texels, TextureFilter::sat, need));
    const std::string msg = input_error(
        [&] { check_texture_fits("t.png", 10, 10, 3, texels, TextureFilter::sat, need - 1); });
    EXPECT_EQ(msg,
              "t.png: a 10x10 texture with filter 'sat' needs 3.8 KiB (3928 bytes) (texels "
              "1000 bytes, summed-area table 2.9 KiB (2928 bytes)); only 3.8 KiB "
              "(3927 bytes) can be allocated (the memory available and the address-space "
              "limit, ulimit -v)");
    EXPECT_TRUE(contains(input_error([&] {
                             check_texture_fits("t.png", 10, 10, 3, texels, TextureFilter::nearest,
                                                texels - 1);
                         }),
                         "t.png: a 10x10 texture with filter 'nearest' needs 1000 bytes for "
                         "its texels;"));
    // This machine holds a small texture and its table.
    EXPECT_NO_THROW(check_texture_fits("t.png", 64, 64, 3, 64 * 64 * 24, TextureFilter::sat,
                                       allocatable_bytes()));
}

// A header that lies about its size (no pixel data follows) is refused on the header, before
// a byte is decoded: the texels and the table could not be allocated together.
TEST(TextureMemory, TheCacheRefusesAHeaderWhoseFilterWouldNotFit) {
    TempDir tmp("tex-memory");
    const std::string file = tmp.file("huge.ppm");
    std::ofstream(file, std::ios::binary) << "P6\n16384 16384\n255\n";
    const std::uint64_t gib = std::uint64_t{1} << 30;
    TextureCache cache(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG), {.allocatable = 8 * gib});
    const auto start = std::chrono::steady_clock::now();
    std::string msg = input_error([&] { cache.get_filtered(file, "raw", TextureFilter::sat); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    EXPECT_EQ(msg, file +
                       ": a 16384x16384 texture with filter 'sat' needs 12.0 GiB (12885688368 "
                       "bytes) (texels 6.0 GiB (6442450944 bytes), summed-area table 6.0 GiB "
                       "(6443237424 bytes)); only 8.0 GiB (8589934592 bytes) can be "
                       "allocated (the memory available and the address-space limit, "
                       "ulimit -v)");
    msg = input_error([&] { cache.get_filtered(file, "raw", TextureFilter::mipmap); });
    EXPECT_TRUE(contains(msg, "with filter 'mipmap' needs 10.0 GiB")) << msg;
    EXPECT_TRUE(contains(msg, "mip pyramid 4.0 GiB")) << msg;
    EXPECT_EQ(cache.count(), 0u);
}

// A texture read for a point filter and then asked for a table that does not fit beside it is
// refused without building the table; one that fits is built at once.
TEST(TextureMemory, AFilterOfACachedTextureIsCheckedBeforeItIsBuilt) {
    TempDir tmp("tex-memory-cached");
    const std::string file = tmp.file("t.exr");
    const std::vector<float> px(64 * 64 * 3, 0.25f);
    auto out = OIIO::ImageOutput::create(file);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file, OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    ASSERT_TRUE(out->close());
    // Reading takes 64 * 64 * 6 floats; the table 65 * 65 * 3 doubles and 3 means.
    TextureCache cache(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG), {.allocatable = 100000});
    const auto tex = cache.get(file, "raw");
    const std::string msg =
        input_error([&] { cache.get_filtered(file, "raw", TextureFilter::sat); });
    EXPECT_EQ(msg, file +
                       ": a 64x64 texture with filter 'sat' needs 99.0 KiB (101424 bytes) for "
                       "its summed-area table; only 97.7 KiB (100000 bytes) can be allocated "
                       "(the memory available and the address-space limit, ulimit -v)");
    EXPECT_FALSE(tex->summed_area_built());
    EXPECT_FALSE(tex->mips_built());
    EXPECT_EQ(cache.get_filtered(file, "raw", TextureFilter::mipmap), tex);
    EXPECT_TRUE(tex->mips_built());
    EXPECT_EQ(cache.memory_bytes(), px.size() * sizeof(float) + tex->mips().bytes());
}

}  // namespace
}  // namespace specula
