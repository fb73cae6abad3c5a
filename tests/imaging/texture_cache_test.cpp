// SPDX-License-Identifier: Apache-2.0
// TextureCache: decoding against the sRGB formula, pass-through of linear and data textures,
// alpha, one read per key (also under concurrent first use), memory accounting, and an
// InputError naming the file for each kind of bad input.
#include "imaging/texture_cache.h"

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using test_util::TempDir;

ColorManager colors() {
    return ColorManager(SPECULA_DEFAULT_OCIO_CONFIG);
}

// Writes `pixels` (w x h x nc of `type`, row 0 at the top) with OIIO. `straight_alpha` tells
// the PNG writer the values are not premultiplied, so it stores them as given.
void write(const std::string& path, int w, int h, int nc, OIIO::TypeDesc type, const void* pixels,
           bool straight_alpha = false) {
    OIIO::ImageSpec spec(w, h, nc, type);
    if (straight_alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(path, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(type, pixels)) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

void write_float(const std::string& path, int w, int h, int nc, const std::vector<float>& v) {
    write(path, w, h, nc, OIIO::TypeDesc::FLOAT, v.data());
}

// A binary PNM whose text header claims w x h with no pixel data after it: the cheap way to
// make a file whose header lies about its size (OIIO parses the header on open).
void write_pnm_header(const std::string& path, const char* magic, long w, long h) {
    std::ofstream(path, std::ios::binary) << magic << "\n" << w << " " << h << "\n255\n";
}

// The sRGB decoding (IEC 61966-2-1), the formula srgb_tx must match.
double srgb_to_linear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

using specula::testing::input_error;

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(TextureCache, SrgbPngDecodesToLinearBySrgbFormula) {
    TempDir tmp("tex-srgb");
    // Row 0: every code in R, reversed in G, a constant in B; row 1 all zero (proves row order).
    std::vector<std::uint8_t> px(256 * 2 * 3, 0);
    for (int c = 0; c < 256; ++c) {
        px[3 * c] = std::uint8_t(c);
        px[3 * c + 1] = std::uint8_t(255 - c);
        px[3 * c + 2] = 188;
    }
    const std::string file = tmp.file("ramp.png");
    write(file, 256, 2, 3, OIIO::TypeDesc::UINT8, px.data());

    TextureCache cache(colors());
    const auto tex = cache.get(file, "srgb_tx");
    ASSERT_EQ(tex->width, 256);
    ASSERT_EQ(tex->height, 2);
    ASSERT_EQ(tex->channels, 3);
    EXPECT_FALSE(tex->has_alpha());
    EXPECT_EQ(tex->colorspace, "srgb_tx");
    EXPECT_EQ(tex->path, fs::canonical(file).string());
    for (int c = 0; c < 256; ++c) {
        const float* t = tex->texel(c, 0);
        EXPECT_NEAR(t[0], srgb_to_linear(c / 255.0), 2e-6) << "code " << c;
        EXPECT_NEAR(t[1], srgb_to_linear((255 - c) / 255.0), 2e-6) << "code " << 255 - c;
        EXPECT_NEAR(t[2], srgb_to_linear(188 / 255.0), 2e-6);
        EXPECT_EQ(tex->texel(c, 1)[0], 0.0f);
    }
}

TEST(TextureCache, LinearExrPassesThroughExactly) {
    TempDir tmp("tex-exr");
    const std::vector<float> v = {0.18f, -0.25f, 7.5f, 1e-8f, 1.0f, 65000.0f};
    const std::string file = tmp.file("lin.exr");
    write_float(file, 2, 1, 3, v);
    TextureCache cache(colors());
    const auto tex = cache.get(file, "linear");  // an alias of lin_rec709, the scene_linear space
    EXPECT_EQ(tex->texels, v);
    EXPECT_EQ(tex->colorspace, "lin_rec709");
}

TEST(TextureCache, RawAndDataSkipConversion) {
    TempDir tmp("tex-raw");
    const std::uint8_t px[] = {0, 51, 128, 255, 200, 1};
    const std::string file = tmp.file("bump.png");
    write(file, 2, 1, 3, OIIO::TypeDesc::UINT8, px);
    TextureCache cache(colors());
    const auto raw = cache.get(file, "raw");
    ASSERT_EQ(raw->texels.size(), 6u);
    for (int i = 0; i < 6; ++i)
        EXPECT_FLOAT_EQ(raw->texels[i], px[i] / 255.0f);
    EXPECT_EQ(raw->colorspace, "raw");
    EXPECT_EQ(cache.get(file, "data"), raw);  // one key for both spellings of "no conversion"
    EXPECT_NE(cache.get(file, "srgb_tx"), raw);
    EXPECT_EQ(cache.entries().size(), 2u);
}

TEST(TextureCache, SecondGetReturnsSamePointerWithoutReadingAgain) {
    TempDir tmp("tex-once");
    const std::uint8_t px[] = {10, 20, 30};
    const std::string file = tmp.file("once.png");
    write(file, 1, 1, 3, OIIO::TypeDesc::UINT8, px);
    TextureCache cache(colors());
    const auto first = cache.get(file, "srgb_tx");
    fs::remove(file);  // a second read would now fail
    EXPECT_EQ(cache.get(file, "srgb_tx"), first);
    EXPECT_EQ(cache.get(tmp.file("./sub/../once.png"), "sRGB"), first);  // path, alias: one key
    EXPECT_EQ(cache.entries().size(), 1u);
}

TEST(TextureCache, ConcurrentFirstGetsShareOneRead) {
    TempDir tmp("tex-threads");
    std::vector<float> v(64 * 64 * 3, 0.5f);
    const std::string file = tmp.file("shared.exr");
    write_float(file, 64, 64, 3, v);
    TextureCache cache(colors());
    std::vector<std::shared_ptr<const Texture>> got(8);
    std::vector<std::thread> threads;
    for (auto& g : got)
        threads.emplace_back([&cache, &file, &g] { g = cache.get(file, "acescg"); });
    for (auto& t : threads)
        t.join();
    for (const auto& g : got)
        EXPECT_EQ(g, got[0]);
    EXPECT_EQ(cache.entries().size(), 1u);
}

TEST(TextureCache, MemoryBytesIsTheSumOfEntries) {
    TempDir tmp("tex-memory");
    write_float(tmp.file("a.exr"), 4, 3, 3, std::vector<float>(4 * 3 * 3, 0.1f));
    write_float(tmp.file("b.exr"), 5, 2, 4, std::vector<float>(5 * 2 * 4, 1.0f));
    TextureCache cache(colors());
    EXPECT_EQ(cache.memory_bytes(), 0u);
    cache.get(tmp.file("b.exr"), "lin_rec709");
    cache.get(tmp.file("a.exr"), "lin_rec709");
    cache.get(tmp.file("a.exr"), "raw");
    const auto entries = cache.entries();
    ASSERT_EQ(entries.size(), 3u);
    std::size_t sum = 0;
    for (const auto& e : entries)
        sum += e.bytes;
    EXPECT_EQ(cache.memory_bytes(), sum);
    EXPECT_EQ(sum, (2 * 4 * 3 * 3 + 5 * 2 * 4) * sizeof(float));
    // Ordered by path, then colour space.
    EXPECT_EQ(entries[0].path, fs::canonical(tmp.file("a.exr")).string());
    EXPECT_EQ(entries[0].colorspace, "lin_rec709");
    EXPECT_EQ(entries[1].colorspace, "raw");
    EXPECT_EQ(entries[2].width, 5);
    EXPECT_EQ(entries[2].height, 2);
    EXPECT_EQ(entries[2].bytes, 5 * 2 * 4 * sizeof(float));
}

TEST(TextureCache, GreyIsExpandedAndAlphaIsKeptStraight) {
    TempDir tmp("tex-alpha");
    const std::uint8_t grey[] = {0, 255, 188};
    const std::uint8_t grey_alpha[] = {188, 51};
    const std::uint8_t rgba[] = {188, 0, 255, 128};
    write(tmp.file("g.png"), 3, 1, 1, OIIO::TypeDesc::UINT8, grey);
    write(tmp.file("ga.png"), 1, 1, 2, OIIO::TypeDesc::UINT8, grey_alpha, true);
    write(tmp.file("rgba.png"), 1, 1, 4, OIIO::TypeDesc::UINT8, rgba, true);
    TextureCache cache(colors());
    const float mid = float(srgb_to_linear(188 / 255.0));

    const auto g = cache.get(tmp.file("g.png"), "srgb_tx");
    ASSERT_EQ(g->channels, 3);
    EXPECT_EQ(g->texel(1, 0)[2], 1.0f);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(g->texel(2, 0)[k], mid, 2e-6f);

    const auto ga = cache.get(tmp.file("ga.png"), "srgb_tx");
    ASSERT_EQ(ga->channels, 4);
    EXPECT_NEAR(ga->texel(0, 0)[1], mid, 2e-6f);
    EXPECT_FLOAT_EQ(ga->texel(0, 0)[3], 51 / 255.0f);  // alpha is never colour-converted

    // Straight alpha: the colour is decoded as stored, not multiplied by alpha.
    const auto c = cache.get(tmp.file("rgba.png"), "srgb_tx");
    ASSERT_TRUE(c->has_alpha());
    EXPECT_NEAR(c->texel(0, 0)[0], mid, 2e-6f);
    EXPECT_EQ(c->texel(0, 0)[1], 0.0f);
    EXPECT_NEAR(c->texel(0, 0)[2], 1.0f, 1e-6f);
    EXPECT_FLOAT_EQ(c->texel(0, 0)[3], 128 / 255.0f);
}

TEST(TextureCache, PremultipliedExrIsMadeStraight) {
    TempDir tmp("tex-exr-alpha");
    // OpenEXR stores colour times alpha; alpha 0 keeps its (unrecoverable) colour.
    write_float(tmp.file("p.exr"), 2, 1, 4, {0.25f, 0.125f, 0.0f, 0.5f, 0.3f, 0.2f, 0.1f, 0.0f});
    TextureCache cache(colors());
    const auto tex = cache.get(tmp.file("p.exr"), "lin_rec709");
    EXPECT_EQ(tex->texels, (std::vector<float>{0.5f, 0.25f, 0.0f, 0.5f, 0.3f, 0.2f, 0.1f, 0.0f}));
}

TEST(TextureCache, MissingFileIsInputErrorNamingIt) {
    TempDir tmp("tex-missing");
    const std::string file = tmp.file("missing.png");
    TextureCache cache(colors());
    const std::string msg = input_error([&] { cache.get(file, "srgb_tx"); });
    EXPECT_TRUE(contains(msg, file + ": cannot read texture: file does not exist")) << msg;
    EXPECT_TRUE(contains(input_error([&] { cache.get(tmp.path().string(), "raw"); }),
                         "expected an image file"));
    EXPECT_TRUE(contains(input_error([&] { cache.get("", "raw"); }), "expected the path"));

    // A failure is not cached: once the file exists, the same key loads.
    const std::uint8_t px[] = {1, 2, 3};
    write(file, 1, 1, 3, OIIO::TypeDesc::UINT8, px);
    EXPECT_EQ(cache.get(file, "srgb_tx")->width, 1);
}

TEST(TextureCache, UnreadableFileIsInputErrorNamingIt) {
    TempDir tmp("tex-junk");
    const std::string file = tmp.file("junk.png");
    std::ofstream(file) << "this is not an image";
    TextureCache cache(colors());
    const std::string msg = input_error([&] { cache.get(file, "srgb_tx"); });
    EXPECT_TRUE(contains(msg, file + ": cannot read texture: ")) << msg;
    EXPECT_TRUE(contains(msg, "expected an image file")) << msg;
    EXPECT_EQ(cache.memory_bytes(), 0u);
}

TEST(TextureCache, UnknownColourSpaceNamesFileAndListsKnownOnes) {
    TempDir tmp("tex-space");
    const std::string file = tmp.file("t.png");
    TextureCache cache(colors());
    // Checked before the file is opened: it does not even exist.
    const std::string msg = input_error([&] { cache.get(file, "rec2020_oops"); });
    EXPECT_TRUE(contains(msg, file + ": unknown colour space 'rec2020_oops'")) << msg;
    EXPECT_TRUE(contains(msg, "\"raw\"")) << msg;
    EXPECT_TRUE(contains(msg, "lin_rec709, srgb_tx")) << msg;
}

TEST(TextureCache, ZeroSizeImageIsRefused) {
    TempDir tmp("tex-zero");
    const std::string file = tmp.file("zero.ppm");
    write_pnm_header(file, "P6", 0, 5);
    TextureCache cache(colors());
    const std::string msg = input_error([&] { cache.get(file, "srgb_tx"); });
    EXPECT_TRUE(contains(msg, file + ": image is 0x5; expected at least 1x1 texels")) << msg;
}

TEST(TextureCache, HugeHeaderIsRefusedBeforeReadingPixels) {
    TempDir tmp("tex-huge");
    const std::string file = tmp.file("huge.ppm");  // claims 10^10 texels, holds none
    write_pnm_header(file, "P6", 100000, 100000);
    TextureCache cache(colors());
    const auto start = std::chrono::steady_clock::now();
    const std::string msg = input_error([&] { cache.get(file, "srgb_tx"); });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(contains(msg, file + ": image header claims 100000x100000 (10000000000 texels)"))
        << msg;
    EXPECT_TRUE(contains(msg, "expected at most 65536 per side and 268435456 in all")) << msg;
    EXPECT_LT(seconds, 1.0);  // refused from the header: no 120 GB allocation, no pixel read

    // One side over the limit is refused even when the texel count is small.
    const std::string wide = tmp.file("wide.pgm");
    write_pnm_header(wide, "P5", 70000, 1);
    EXPECT_TRUE(contains(input_error([&] { cache.get(wide, "raw"); }), wide + ": image header"));
}

TEST(TextureCache, LimitsComeFromTheConstructor) {
    TempDir tmp("tex-limits");
    write_float(tmp.file("small.exr"), 10, 10, 3, std::vector<float>(300, 0.5f));
    write_float(tmp.file("large.exr"), 20, 10, 3, std::vector<float>(600, 0.5f));
    TextureCache cache(colors(), {.max_side = 16, .max_texels = 150});
    EXPECT_EQ(cache.limits().max_texels, 150u);
    EXPECT_EQ(cache.get(tmp.file("small.exr"), "raw")->width, 10);
    const std::string msg = input_error([&] { cache.get(tmp.file("large.exr"), "raw"); });
    EXPECT_TRUE(contains(msg, tmp.file("large.exr") + ": image header claims 20x10 (200 texels)"))
        << msg;
    EXPECT_TRUE(contains(msg, "at most 16 per side and 150 in all")) << msg;
}

TEST(TextureCache, NonFiniteTexelsAreNamed) {
    TempDir tmp("tex-nan");
    std::vector<float> v(4 * 3 * 3, 0.5f);
    v[(1 * 4 + 2) * 3 + 1] = std::numeric_limits<float>::quiet_NaN();  // (2, 1) G
    v[(2 * 4 + 3) * 3 + 0] = std::numeric_limits<float>::infinity();   // (3, 2) R, later
    const std::string nan_file = tmp.file("nan.exr");
    write_float(nan_file, 4, 3, 3, v);
    std::vector<float> w(4 * 3 * 3, 0.5f);
    w[(0 * 4 + 1) * 3 + 2] = -std::numeric_limits<float>::infinity();  // (1, 0) B
    const std::string inf_file = tmp.file("inf.exr");
    write_float(inf_file, 4, 3, 3, w);

    TextureCache cache(colors());
    std::string msg = input_error([&] { cache.get(nan_file, "lin_rec709"); });
    EXPECT_TRUE(contains(msg, nan_file + ": texel (2, 1) channel G is NaN; expected finite values"))
        << msg;
    msg = input_error([&] { cache.get(inf_file, "raw"); });
    EXPECT_TRUE(contains(msg, inf_file + ": texel (1, 0) channel B is infinite")) << msg;
    EXPECT_EQ(cache.entries().size(), 0u);
}

// Finite as stored is not enough: 3e38 in ACEScg is beyond float once the conversion's matrix
// (coefficients above 1) has taken it to the working space, so it is refused after it.
TEST(TextureCache, TexelsThatTheConversionMakesInfiniteAreNamed) {
    TempDir tmp("tex-huge");
    std::vector<float> v(2 * 2 * 3, 0.5f);
    v[(1 * 2 + 0) * 3 + 0] = 3e38f;  // (0, 1) R
    const std::string file = tmp.file("huge.exr");
    write_float(file, 2, 2, 3, v);
    TextureCache cache(colors());
    const std::string msg = input_error([&] { cache.get(file, "acescg"); });
    EXPECT_TRUE(contains(msg, file + ": texel (0, 1) channel ")) << msg;
    EXPECT_TRUE(contains(msg, "is infinite after conversion from ")) << msg;
    EXPECT_EQ(cache.entries().size(), 0u);
    // As data the same texels are not converted, and stay as stored.
    EXPECT_EQ(cache.get(file, "raw")->texels[(1 * 2 + 0) * 3 + 0], 3e38f);
}

// A texture that is a FIFO or a device is refused before it is opened: OpenImageIO would
// block on the one and read the other for ever.
TEST(TextureCache, FifosAndDevicesAreRefusedBeforeOpening) {
    TempDir tmp("tex-fifo");
    const std::string fifo = tmp.file("f.png");
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::string link = tmp.file("zero.exr");
    fs::create_symlink("/dev/zero", link);
    TextureCache cache(colors());
    std::string msg = input_error([&] { cache.get(fifo, "srgb_texture"); });
    EXPECT_TRUE(contains(msg, fifo + ": texture: is a FIFO; expected a regular file")) << msg;
    msg = input_error([&] { cache.get(link, "raw"); });
    EXPECT_TRUE(contains(msg, link + ": texture: is a character device")) << msg;
}

// The render's cache: no colour config until a texture is asked for; a config that fails to
// load is reported by that request and tried again by the next.
TEST(LazyTextureCache, MakesItsColoursOnTheFirstRequestAndRetriesAfterAFailure) {
    TempDir tmp("tex-lazy");
    const std::string file = tmp.file("c.exr");
    write_float(file, 1, 1, 3, {0.25f, 0.5f, 0.75f});
    int calls = 0;
    LazyTextureCache lazy([&] {
        if (++calls == 1) return ColorManager(tmp.file("missing.ocio"));
        return colors();
    });
    EXPECT_FALSE(lazy.made());
    EXPECT_EQ(lazy.count(), 0u);
    EXPECT_EQ(lazy.memory_bytes(), 0u);
    EXPECT_EQ(calls, 0);
    const std::string msg = input_error([&] { lazy.get(file, "lin_rec709"); });
    EXPECT_TRUE(contains(msg, "missing.ocio: cannot load OCIO config")) << msg;
    EXPECT_FALSE(lazy.made());
    const auto tex = lazy.get(file, "lin_rec709");
    EXPECT_EQ(calls, 2);
    EXPECT_TRUE(lazy.made());
    EXPECT_EQ(tex->texels, (std::vector<float>{0.25f, 0.5f, 0.75f}));
    EXPECT_EQ(lazy.count(), 1u);
    EXPECT_EQ(lazy.memory_bytes(), tex->bytes());
    EXPECT_EQ(lazy.get(file, "lin_rec709"), tex);
    EXPECT_EQ(lazy.colors().config_path(), SPECULA_DEFAULT_OCIO_CONFIG);
    EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace specula
