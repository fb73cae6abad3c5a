// SPDX-License-Identifier: Apache-2.0
// A stack of one layer is its layer: every material of a suite scene wrapped in a layered
// material of that one layer (the interior moved onto the stack, where it belongs) renders
// the same image to the bit. The scenes cover glass, mirrors, bump maps with total internal
// reflection, fades and shadows through transparent blockers, so every path the layered
// shading takes beside the plain one is held to it.
#include <string>

#include <gtest/gtest.h>

#include "imaging/color.h"
#include "imaging/texture_cache.h"
#include "materials/model/scene.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/same_bits.h"

namespace specula {
namespace {

// Each material m becomes a layer under a new material "m_stack" that takes m's interior;
// objects and facets are shaded by the stacks.
Scene stacked(Scene s) {
    const std::size_t n = s.materials.size();
    for (std::size_t i = 0; i < n; ++i) {
        MaterialDesc& layer = s.materials[i];
        MaterialDesc stack;
        stack.name = layer.name + "_stack";
        stack.layers = {layer.name};
        stack.ior = layer.ior;
        stack.fade_distance = layer.fade_distance;
        stack.fade_power = layer.fade_power;
        stack.fade_color = layer.fade_color;
        stack.caustics = layer.caustics;
        stack.dispersion = layer.dispersion;
        stack.dispersion_samples = layer.dispersion_samples;
        layer.ior = 1;
        layer.fade_distance = layer.fade_power = 0;
        layer.caustics = 0;
        layer.dispersion = kDefaultDispersion;
        layer.dispersion_samples = kDefaultDispersionSamples;
        s.materials.push_back(stack);
    }
    for (ObjectDesc& o : s.objects) {
        o.material += int(n);
        for (FacetSet& f : o.facets)
            f.material += int(n);
    }
    check_scene(s);
    return s;
}

class OneLayer : public ::testing::TestWithParam<std::string> {};

TEST_P(OneLayer, RendersAsItsLayer) {
    const Scene plain =
        load_scene_file(std::string(SPECULA_SUITE_DIR) + "/" + GetParam() + "/scene.json");
    const Scene layered = stacked(plain);
    TextureCache textures(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG));
    for (const bool specialize : {true, false}) {
        RenderOptions opts;
        opts.specialize = specialize;
        opts.textures = &textures;
        const Image a = render(plain, opts);
        const Image b = render(layered, opts);
        EXPECT_TRUE(testing::same_bits(a, b))
            << GetParam() << (specialize ? "" : " (--no-specialize)");
    }
}

INSTANTIATE_TEST_SUITE_P(Suite, OneLayer,
                         ::testing::Values("bump_glass", "glass_refraction", "combined_all",
                                           "total_internal_reflection", "interior_fade",
                                           "interior_caustics", "finish_conserve_energy",
                                           "reflection_min_max", "env_glass"));

}  // namespace
}  // namespace specula
