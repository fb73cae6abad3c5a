// SPDX-License-Identifier: Apache-2.0
// The renderer's double-precision shading reference (`--precision double`, docs/precision.md):
// the same hits, inputs and shadows as the float render, every term and light in double. The
// two images must then differ by float's shading error alone: a missed shadow, term or light
// would differ by a visible amount, far above it.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "support/lit_floor.h"

namespace specula {
namespace {

// Phong and Lambert under point lights and an area light (shadows and their edges), a mirror
// and a glass sphere (secondary hits shaded in their own batches, transparent shadows), a
// spotlight, and fog along the rays.
Scene scene() {
    SceneBuilder b = testing::lit_floor(80, 60, 3.0);
    b.light("spot", {{"position", glm::dvec3(-3, 6, 2)},
                     {"point_at", glm::dvec3(-1, 0, -1)},
                     {"radius", 12.0},
                     {"falloff", 20.0},
                     {"color", glm::dvec3(0.5, 0.4, 0.3)}})
        .atmosphere("fog", {{"distance", 40.0}, {"color", glm::dvec3(0.5, 0.5, 0.6)}})
        .material("m", Material::phong().color({0.8, 0.3, 0.2}).ks(0.5).ns(40))
        .material("b", Material::blinn_phong().color({0.2, 0.5, 0.8}).ks(0.7).ns(200))
        .material("floor", Material::lambert().color({0.8, 0.8, 0.8}))
        .material(
            "mirror",
            Material::phong().color({0.7, 0.7, 0.7}).term("mirror", {{"kr", glm::dvec3(0.6)}}))
        .material("glass", Material::phong()
                               .color({0.9, 0.95, 1.0})
                               .ior(1.5)
                               .term("transparent", {{"filter", 0.0}, {"transmit", 0.8}}))
        .plane({0, 1, 0}, 0, "floor")
        .box({1.5, 0, -3}, {2.5, 1, -2}, "mirror")
        .sphere({-2.5, 0.6, -1.0}, 0.6, "m")
        .sphere({-0.5, 0.6, -0.5}, 0.6, "glass")
        .sphere({1.5, 0.6, 0.0}, 0.6, "b");
    return b.build();
}

Image draw(const Scene& s, ShadingPrecision p, bool specialize, RenderStats* stats = nullptr) {
    RenderOptions o;
    o.threads = 2;
    o.specialize = specialize;
    o.precision = p;
    return render(s, o, stats);
}

TEST(ReferenceRender, DoubleDiffersFromFloatByFloatsShadingErrorAlone) {
    const Scene s = scene();
    for (bool specialize : {true, false}) {
        SCOPED_TRACE(specialize ? "specialised" : "--no-specialize");
        RenderStats fs, ds;
        const Image f = draw(s, ShadingPrecision::Float, specialize, &fs);
        const Image d = draw(s, ShadingPrecision::Double, specialize, &ds);
        // The same rays: the same hits and shadow rays.
        EXPECT_EQ(fs.shadow_rays, ds.shadow_rays);
        EXPECT_EQ(fs.secondary_rays, ds.secondary_rays);
        EXPECT_NE(std::find(ds.plan.log.begin(), ds.plan.log.end(),
                            "local shading: in double, the reference (--precision double)"),
                  ds.plan.log.end());
        ASSERT_EQ(f.rgb.size(), d.rgb.size());
        // Float's error per term is a few eps of its scale (docs/precision.md); a pixel sums
        // some ten terms over four lights, a mirror's and the glass's colours and fog: 1e-5 is
        // some eighty eps, while a shadow, light or term gone astray differs by 1e-2 or more.
        double worst = 0;
        int differ = 0;
        for (std::size_t i = 0; i < f.rgb.size(); ++i) {
            const double e = std::abs(double(f.rgb[i]) - double(d.rgb[i]));
            worst = std::max(worst, e);
            differ += e > 0;
        }
        EXPECT_LT(worst, 1e-5);
        // Not the float path under another name: double's highlights and attenuations round
        // differently somewhere in 14400 channels.
        EXPECT_GT(differ, 0);
    }
}

TEST(ReferenceRender, TheScanlineRasterizerRefusesDouble) {
    RenderOptions o;
    o.renderer = RendererKind::Scanline;
    o.precision = ShadingPrecision::Double;
    try {
        render(scene(), o);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--precision double"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace specula
