// SPDX-License-Identifier: Apache-2.0
// Cross-module checks: the suite's thresholds reject a perturbed render, and an external
// plugin library loads into a registry and renders.
#include <gtest/gtest.h>

#include "imaging/color.h"
#include "imaging/error.h"
#include "materials/model/registry.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/registry.h"
#include "validation/metrics.h"
#include "validation/suite.h"
#include "validation/thresholds.h"

namespace specula {
namespace {

const ColorManager& cm() {
    static const ColorManager c(SPECULA_DEFAULT_OCIO_CONFIG);
    return c;
}

const CaseSpec& lambert_case() {
    static const std::vector<CaseSpec> suite = load_suite(SPECULA_SUITE_DIR);
    for (const CaseSpec& c : suite)
        if (c.name == "lambert_kd") return c;
    throw std::runtime_error("lambert_kd case missing");
}

// The suite's own judgement (validation/thresholds.h), so this test cannot drift from it.
bool passes(const Image& native, const Image& other, const Thresholds& t) {
    Comparison cmp;
    cmp.present = true;
    cmp.thresholds = t;
    measure_comparison(cmp, native, other, cm());
    judge_comparison(cmp, "test");
    return cmp.pass;
}

// Habit 5 of docs/contributing.md: thresholds must separate renders that really differ.
TEST(Thresholds, RejectADeliberatelyPerturbedRender) {
    const CaseSpec& c = lambert_case();
    Scene s = load_scene_file(c.scene_file);
    const Image base = render(s);
    EXPECT_TRUE(passes(base, base, c.vs_povray));

    // kd 2% higher on every material: the kind of mapping slip validation exists to catch.
    for (MaterialDesc& m : s.materials)
        for (PluginUse& t : m.terms)
            if (t.type == "lambert") t.params.set_unchecked("kd", t.params.number("kd") * 1.02);
    const Image perturbed = render(s);
    const Metrics m = compare_images(base, perturbed, cm());
    EXPECT_FALSE(passes(base, perturbed, c.vs_povray))
        << "mean_abs " << m.mean_abs << " frac " << m.frac_over_1_255;
    EXPECT_FALSE(passes(base, perturbed, c.vs_reference));
}

TEST(Thresholds, RejectANonFinitePixel) {
    const CaseSpec& c = lambert_case();
    const Image base = render(load_scene_file(c.scene_file));
    Image bad = base;
    bad.rgb[0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(passes(base, bad, c.vs_povray));
}

TEST(ExternalPlugin, LoadsIntoARegistryAndRenders) {
    Registry reg = testing::builtins_with();
    const std::string lib = std::string(SPECULA_PLUGIN_DIR) + "/libspecula_brilliance.so";
    reg.load_library(lib);
    ASSERT_NE(reg.find<TermPlugin>("brilliant_diffuse"), nullptr);
    EXPECT_NO_THROW(reg.load_library(lib)) << "loading twice is a no-op";

    const char* text = R"({"image": {"width": 33, "height": 25},
      "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "materials": {"m": {"color": [1, 1, 1], "brilliant_diffuse": {"kd": 1, "brilliance": 2}}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})";
    const Scene s = load_scene_text(text, "plugin.json", reg);
    const Image img = render(s, {}, nullptr, reg);
    // The centre pixel of an odd-sized image looks straight down -z at the sphere's pole,
    // which faces the light head-on: N.L = 1, so kd * 1^brilliance * C * Il = 1.
    EXPECT_NEAR(img.at(16, 12).r, 1.0f, 1e-5f);
    // One pixel off the centre, N.L < 1 and brilliance 2 darkens it by more than Lambert would.
    EXPECT_LT(img.at(20, 12).r, 0.999f);
    // The global registry never saw the library.
    EXPECT_THROW(load_scene_text(text, "plugin.json"), InputError);
}

TEST(ExternalPlugin, RefusesALibraryWithoutEntryPoints) {
    Registry reg;
    EXPECT_THROW(reg.load_library(SPECULA_NOT_A_PLUGIN), InputError);
}

}  // namespace
}  // namespace specula
