// SPDX-License-Identifier: Apache-2.0
// Resource bounds: an image, or a mesh's ray-tracing structure, that cannot be allocated is
// refused before allocating, with the numbers; 10^4 lights load and render a finite image in
// time proportional to their number.
#include <cmath>
#include <cstdint>
#include <ctime>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "imaging/memory_budget.h"
#include "renderer/image_memory.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/allocatable_cap.h"

namespace specula {
namespace {

TEST(ImageMemory, PixelsAreCountedAsTheImageAndOneCopy) {
    EXPECT_EQ(render_image_bytes(16384, 16384), 2ull * 3 * 4 * 16384 * 16384);
    EXPECT_EQ(render_image_bytes(1, 1), 24u);
}

TEST(ImageMemory, AnImageBeyondWhatCanBeAllocatedIsRefusedWithTheNumbers) {
    try {
        check_image_fits("s.json", 16384, 16384, std::uint64_t(1) << 30);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "s.json: /image: a 16384x16384 render needs 6.0 GiB (6442450944 bytes) for "
                     "its pixels (the float image and one converted copy); only 1.0 GiB "
                     "(1073741824 bytes) can be allocated (the memory available and the "
                     "address-space limit, ulimit -v)");
    }
    EXPECT_NO_THROW(check_image_fits("s.json", 16384, 16384, 6442450944ull));
    EXPECT_THROW(check_image_fits("s.json", 16384, 16384, 6442450943ull), InputError);
    // This machine can hold a small render.
    EXPECT_NO_THROW(check_image_fits("s.json", 320, 240));
    EXPECT_GT(allocatable_bytes(), render_image_bytes(320, 240));
}

// A mesh that fits as triangles but not with Embree's structure over them is refused with
// both numbers before Embree allocates (where Embree's allocation fails, it hands back a null
// buffer).
TEST(ImageMemory, AMeshBeyondWhatEmbreeCanBuildIsRefusedWithTheNumbers) {
    const Scene s = load_scene_text(
        R"({"image": {"width": 8, "height": 6}, "lights": [{"type": "point", "position": [2, 3, 4]}],
            "objects": [{"type": "mesh", "source": "torus", "segments": 1000, "rings": 1000,
                         "material": "m"}],
            "materials": {"m": {"lambert": {"kd": 0.6}}}})",
        "s.json");
    // The mesh (184 MB) fits, its 2 x 10^6 triangles' structure (256 MB) not.
    const testing::AllocatableCap cap(std::uint64_t(200) << 20);
    try {
        render(s);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "s.json: /objects/0: its 2000000 triangles need up to 244.1 MiB (256000000 "
                     "bytes) for Embree's ray-tracing structure; only 200.0 MiB (209715200 "
                     "bytes) can be allocated (the memory available and the address-space "
                     "limit, ulimit -v)");
    }
}

// N point lights around a sphere; light i sits at the position of light i mod 1000, so the
// scene of 10^4 lights is ten copies of the scene of 10^3 and needs exactly ten times the
// shadow rays.
std::string many_lights(int n) {
    std::string lights;
    for (int i = 0; i < n; ++i) {
        const int k = i % 1000;
        const double a = 0.0062831853 * k, h = 1 + (k % 7) * 0.5;
        lights += std::string(i ? ",\n" : "") + R"({"type": "point", "position": [)" +
                  std::to_string(5 * std::cos(a)) + ", " + std::to_string(h) + ", " +
                  std::to_string(5 * std::sin(a)) + R"(], "color": [0.0005, 0.0005, 0.0005]})";
    }
    return R"({"image": {"width": 16, "height": 12},
      "camera": {"location": [0, 1, 5], "look_at": [0, 0, 0], "angle": 50},
      "lights": [)" +
           lights + R"(],
      "materials": {"m": {"color": [0.8, 0.7, 0.6], "lambert": {"kd": 0.8},
                          "phong": {"ks": 0.3, "ns": 20}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"},
                  {"type": "plane", "normal": [0, 1, 0], "offset": -1, "material": "m"}]})";
}

// The least CPU time of three runs of f. CPU time, not wall time: the machine may be shared,
// and the claim is about work.
template <class F>
double least_cpu_seconds(F f) {
    double best = 0;
    for (int i = 0; i < 3; ++i) {
        const std::clock_t t0 = std::clock();
        f();
        const double s = double(std::clock() - t0) / CLOCKS_PER_SEC;
        if (i == 0 || s < best) best = s;
    }
    return best;
}

struct Timed {
    double cpu_seconds = 0;  // the least of three loads and renders
    RenderStats stats;       // of the last (every run renders the same)
    Image image;
};

Timed load_and_render(const std::string& text) {
    Timed t;
    t.cpu_seconds = least_cpu_seconds([&] {
        RenderOptions o;
        o.threads = 1;
        t.image = render(load_scene_text(text, "t.json"), o, &t.stats);
    });
    return t;
}

TEST(ManyLights, TenThousandLightsAreFiniteAndCostInProportion) {
    const Timed small = load_and_render(many_lights(1000));
    const Timed large = load_and_render(many_lights(10000));
    ASSERT_GT(small.stats.shadow_rays, 0u);
    EXPECT_EQ(large.stats.shadow_rays, 10 * small.stats.shadow_rays);
    float most = 0;
    for (float v : large.image.rgb) {
        ASSERT_TRUE(std::isfinite(v) && v >= 0) << v;
        most = std::max(most, v);
    }
    EXPECT_GT(most, 0.f);
    // Ten times the lights: about ten times the work (a quadratic step would give 100).
    std::cout << "1000 lights: " << small.cpu_seconds << " s, 10000 lights: " << large.cpu_seconds
              << " s of CPU\n";
    EXPECT_LT(large.cpu_seconds, 30 * small.cpu_seconds + 0.05);
}

// Loading alone, where a quadratic step hid behind the render's linear cost: nlohmann's parser
// callback rescanned the lights array after each light (sceneio/scene_json.cpp, Prescan). Its
// constant is small once optimised (15x here in the Release tree); the ASan tree, whose
// iterators are not inlined, showed it at 30x and more.
TEST(ManyLights, LoadingTakesTimeInProportionToTheLights) {
    auto load_seconds = [](int n) {
        const std::string text = many_lights(n);
        return least_cpu_seconds(
            [&] { EXPECT_EQ(load_scene_text(text, "t.json").lights.size(), std::size_t(n)); });
    };
    const double small = load_seconds(1000);
    const double large = load_seconds(10000);
    std::cout << "loading 1000 lights: " << small << " s, 10000 lights: " << large << " s of CPU\n";
    EXPECT_LT(large, 30 * small + 0.05);
}

}  // namespace
}  // namespace specula
