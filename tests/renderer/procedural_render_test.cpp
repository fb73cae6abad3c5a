// SPDX-License-Identifier: Apache-2.0
// Procedural materials in the native renderer: built from C++ with bind("marble")..., and
// solid: a noise texture moves with its object, so moving the object, the camera and the light
// together leaves the picture unchanged, while moving only the pattern changes it.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "materials/mapping/pattern.h"
#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

const Material kLeaves = Material::phong()
                             .color(bind("noise")
                                        .param("turbulence", 0.6)
                                        .param("octaves", 4.0)
                                        .scale({0.3, 0.3, 0.3})
                                        .color_map({{0, {0.05, 0.2, 0.05}}, {1, {0.8, 0.9, 0.3}}}))
                             .ks(0.2)
                             .ns(20);

// A unit sphere with `m`, everything shifted by `d`; the sphere sits at the origin of its own
// space and is placed by a rotation and a translation, so its solid texture must follow both.
Scene shifted(const Material& m, const glm::dvec3& d) {
    return SceneBuilder()
        .image(48, 36)
        .camera(looking_at(glm::dvec3(0, 0.5, 4) + d, d, 40))
        .point_light(glm::dvec3(3, 4, 5) + d, {1, 1, 1})
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m")
        .place(Placement().rotate({20, 35, 10}).translate(d))
        .build();
}

double max_difference(const Image& a, const Image& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        m = std::max(m, double(std::abs(a.rgb[i] - b.rgb[i])));
    return m;
}

TEST(ProceduralRender, BuilderBindsMarbleWithItsTurbulence) {
    const Scene s =
        shifted(Material::lambert().color(bind("marble")
                                              .param("turbulence", 1.2)
                                              .param("octaves", 3.0)
                                              .param("wave", std::string("sine"))
                                              .scale({0.5, 0.5, 0.5})
                                              .color_map({{0, {1, 1, 1}}, {1, {0.1, 0.1, 0.2}}})),
                {0, 0, 0});
    const BindingPtr* b = std::get_if<BindingPtr>(&s.materials.at(0).color);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ((*b)->pattern.type, "marble");
    EXPECT_EQ((*b)->pattern.params.vec("turbulence"), glm::dvec3(1.2));  // a number promoted
    EXPECT_EQ((*b)->pattern.params.number("octaves"), 3);
    EXPECT_EQ((*b)->pattern.params.number("omega"), 0.5);  // the default
    EXPECT_EQ((*b)->pattern.params.str("wave"), "sine");
    // Rendered, the sphere shows the map's range, not one colour.
    const Image img = render(s);
    float lo = 1e9f, hi = 0;
    for (int y = 12; y < 24; ++y)
        for (int x = 18; x < 30; ++x) {
            lo = std::min(lo, img.at(x, y).b);
            hi = std::max(hi, img.at(x, y).b);
        }
    EXPECT_GT(hi - lo, 0.2f);
}

TEST(ProceduralRender, SolidNoiseMovesWithItsObject) {
    const glm::dvec3 d(1.37, -0.61, 2.53);
    const Image here = render(shifted(kLeaves, {0, 0, 0}));
    const Image there = render(shifted(kLeaves, d));
    // Render space is camera-relative, so only float rounding of the shifted inputs remains.
    EXPECT_LT(max_difference(here, there), 2e-3);

    // The same shift applied to the pattern alone must show: the check can fail.
    Material moved = Material::phong()
                         .color(bind("noise")
                                    .param("turbulence", 0.6)
                                    .param("octaves", 4.0)
                                    .scale({0.3, 0.3, 0.3})
                                    .translate(d)
                                    .color_map({{0, {0.05, 0.2, 0.05}}, {1, {0.8, 0.9, 0.3}}}))
                         .ks(0.2)
                         .ns(20);
    EXPECT_GT(max_difference(here, render(shifted(moved, {0, 0, 0}))), 0.1);
}

}  // namespace
}  // namespace specula
