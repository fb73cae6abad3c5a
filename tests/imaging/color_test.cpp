// SPDX-License-Identifier: Apache-2.0
// ColorManager against the numbers verified for the shipped config (docs/validation.md,
// "Colour").
#include "imaging/color.h"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

const std::string kConfig = SPECULA_DEFAULT_OCIO_CONFIG;

Image uniform(int w, int h, float r, float g, float b) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.set(x, y, {r, g, b});
    return img;
}

// Sets or unsets $OCIO for one scope and restores the previous value.
class ScopedOcioEnv {
  public:
    explicit ScopedOcioEnv(const char* value) {
        if (const char* old = std::getenv("OCIO")) old_ = old;
        if (value)
            setenv("OCIO", value, 1);
        else
            unsetenv("OCIO");
    }
    ~ScopedOcioEnv() {
        if (old_)
            setenv("OCIO", old_->c_str(), 1);
        else
            unsetenv("OCIO");
    }

  private:
    std::optional<std::string> old_;
};

TEST(ColorManager, LoadsShippedConfig) {
    const ColorManager cm(kConfig);
    EXPECT_EQ(cm.config_path(), kConfig);
    for (const char* name : {"lin_rec709", "srgb_tx", "acescg", "aces2065_1", "raw"})
        EXPECT_TRUE(cm.has_space(name)) << name;
    EXPECT_TRUE(cm.has_space("sRGB"));          // alias
    EXPECT_TRUE(cm.has_space("scene_linear"));  // role
    EXPECT_TRUE(cm.has_space("data"));          // role
    EXPECT_FALSE(cm.has_space("no_such_space"));
    EXPECT_FALSE(cm.has_space(""));
}

TEST(ColorManager, MissingConfigIsInputErrorNamingThePath) {
    const std::string path = "/nonexistent/specula/config.ocio";
    try {
        ColorManager cm(path);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path), std::string::npos) << msg;
        EXPECT_NE(msg.find("cannot load OCIO config"), std::string::npos) << msg;
    }
}

TEST(ColorManager, SrgbTextureDecodesToLinear) {
    const ColorManager cm(kConfig);
    Image img = uniform(2, 2, 0.5f, 0.0f, 1.0f);
    cm.to_scene_linear(img, "srgb_tx");
    EXPECT_NEAR(img.rgb[0], 0.2140411f, 1e-6f);
    EXPECT_NEAR(img.rgb[1], 0.0f, 1e-7f);
    EXPECT_NEAR(img.rgb[2], 1.0f, 1e-6f);
    cm.from_scene_linear(img, "srgb_tx");
    EXPECT_NEAR(img.rgb[0], 0.5f, 1e-6f);
}

TEST(ColorManager, AcescgPrimariesToRec709) {
    const ColorManager cm(kConfig);
    Image img = uniform(1, 1, 1.0f, 0.0f, 0.0f);
    cm.convert(img, "ACEScg", "lin_rec709");
    EXPECT_NEAR(img.rgb[0], 1.70505f, 1e-4f);
    EXPECT_NEAR(img.rgb[1], -0.13026f, 1e-4f);
    EXPECT_NEAR(img.rgb[2], -0.02400f, 1e-4f);
    Image white = uniform(1, 1, 1.0f, 1.0f, 1.0f);
    cm.convert(white, "aces2065_1", "scene_linear");
    for (float v : white.rgb)
        EXPECT_NEAR(v, 1.0f, 1e-5f);
}

TEST(ColorManager, RawIsNeverConverted) {
    const ColorManager cm(kConfig);
    Image img = uniform(3, 1, 0.25f, 0.5f, 0.75f);
    const Image before = img;
    cm.convert(img, "raw", "srgb_tx");
    EXPECT_EQ(img.rgb, before.rgb);
}

TEST(ColorManager, DisplayTransformIsSrgbAndUnclamped) {
    const ColorManager cm(kConfig);
    Image lin(3, 1);
    lin.set(0, 0, {0.18f, 0.18f, 0.18f});
    lin.set(1, 0, {2.0f, 1.0f, 0.0f});
    lin.set(2, 0, {-0.1f, -0.1f, -0.1f});
    const Image d = cm.to_display(lin);
    EXPECT_NEAR(d.rgb[0], 0.4613561f, 2e-6f);
    EXPECT_GT(d.rgb[3], 1.0f);  // not clamped above
    EXPECT_NEAR(d.rgb[4], 1.0f, 1e-5f);
    EXPECT_LT(d.rgb[6], 0.0f);     // nor below
    EXPECT_EQ(lin.rgb[0], 0.18f);  // input untouched
}

TEST(ColorManager, UnknownSpaceNamesItAndListsKnownOnes) {
    const ColorManager cm(kConfig);
    Image img = uniform(1, 1, 0.5f, 0.5f, 0.5f);
    try {
        cm.convert(img, "srgb_tx", "rec2020_oops");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("'rec2020_oops'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("lin_rec709"), std::string::npos) << msg;
        EXPECT_NE(msg.find("scene_linear"), std::string::npos) << msg;
    }
    EXPECT_FLOAT_EQ(img.rgb[0], 0.5f);  // untouched on error
}

TEST(ColorManager, EnvironmentOverridesDefault) {
    test_util::TempDir tmp("ocio-env");
    const std::string copy = tmp.file("other.ocio");
    std::filesystem::copy_file(kConfig, copy);
    {
        ScopedOcioEnv env(nullptr);
        EXPECT_EQ(ColorManager::from_environment(kConfig).config_path(), kConfig);
    }
    {
        ScopedOcioEnv env("");
        EXPECT_EQ(ColorManager::from_environment(kConfig).config_path(), kConfig);
    }
    {
        ScopedOcioEnv env(copy.c_str());
        EXPECT_EQ(ColorManager::from_environment(kConfig).config_path(), copy);
    }
    {
        ScopedOcioEnv env("/nonexistent/env.ocio");
        EXPECT_THROW(ColorManager::from_environment(kConfig), InputError);
    }
}

TEST(ColorManager, ConcurrentUseGivesSameResults) {
    const ColorManager cm(kConfig);
    Image expected = uniform(16, 16, 0.3f, 0.6f, 0.9f);
    cm.to_scene_linear(expected, "srgb_tx");
    std::vector<Image> images(4, uniform(16, 16, 0.3f, 0.6f, 0.9f));
    std::vector<std::thread> threads;
    for (auto& img : images)
        threads.emplace_back([&cm, &img] {
            for (int i = 0; i < 20; ++i) {
                cm.to_scene_linear(img, "srgb_tx");
                cm.from_scene_linear(img, "srgb_tx");
            }
            cm.to_scene_linear(img, "srgb_tx");
        });
    for (auto& t : threads)
        t.join();
    for (const auto& img : images)
        for (std::size_t i = 0; i < img.rgb.size(); ++i)
            ASSERT_NEAR(img.rgb[i], expected.rgb[i], 1e-5f);
}

}  // namespace
}  // namespace specula
