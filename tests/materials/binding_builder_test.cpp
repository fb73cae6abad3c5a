// SPDX-License-Identifier: Apache-2.0
// Pattern bindings from C++: bind(...) on a material's colour or on any term input builds the
// binding the JSON loader would, the helpers that bound parameters' needs and ranges rest on
// (is_zero, upper_bound) read the map, and object placements compose in the order written.
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/mapping/pattern.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "materials/params/plugin_helpers.h"
#include "support/input_error.h"

namespace specula {
namespace {

using specula::testing::input_error;

// A scene holding material "m" on a sphere, for the material under test.
Scene with_material(const Material& m) {
    return SceneBuilder()
        .image(8, 8)
        .camera(looking_at({0, 0, 5}, {0, 0, 0}))
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m")
        .build();
}

const PluginUse& term(const Scene& s, const std::string& type) {
    for (const PluginUse& t : s.materials.at(0).terms)
        if (t.type == type) return t;
    throw std::logic_error("no term " + type);
}

TEST(BindingBuilder, CheckerColourAndGradientKd) {
    const Scene s = with_material(
        Material::phong()
            .color(bind("checker").scale({0.5, 0.5, 0.5}).colors({{1, 0, 0}, {0, 0, 1}}))
            .set("kd", bind("gradient")
                           .param("direction", glm::dvec3(0, 1, 0))
                           .value_map({{0.0, 0.2}, {1.0, 0.8}})));
    const MaterialDesc& m = s.materials[0];

    const BindingPtr* cp = std::get_if<BindingPtr>(&m.color);
    ASSERT_TRUE(cp && *cp);
    const PatternBinding& c = **cp;
    EXPECT_EQ(c.pattern.type, "checker");
    EXPECT_EQ(c.style, MapStyle::List);
    EXPECT_EQ(c.yields, ParamType::Color);
    EXPECT_EQ(c.mapping, Mapping::Solid);
    ASSERT_EQ(c.map.size(), 2u);
    EXPECT_EQ(c.map[0].value, 0);
    EXPECT_EQ(c.map[0].out, glm::dvec3(1, 0, 0));
    EXPECT_EQ(c.map[1].value, 1);
    EXPECT_EQ(c.map[1].out, glm::dvec3(0, 0, 1));
    EXPECT_EQ(c.placement.point({1, 2, 3}), glm::dvec3(0.5, 1, 1.5));
    EXPECT_EQ(c.placement.inverse_point({0.5, 1, 1.5}), glm::dvec3(1, 2, 3));

    const PatternBinding* kd = term(s, "lambert").params.binding("kd");
    ASSERT_NE(kd, nullptr);
    EXPECT_EQ(kd->pattern.type, "gradient");
    EXPECT_EQ(kd->style, MapStyle::Blend);
    EXPECT_EQ(kd->yields, ParamType::Number);
    EXPECT_EQ(kd->pattern.params.vec("direction"), glm::dvec3(0, 1, 0));
    EXPECT_EQ(kd->pattern.params.str("wave"), "ramp");  // default
    ASSERT_EQ(kd->map.size(), 2u);
    EXPECT_EQ(kd->map[0].value, 0.0);
    EXPECT_EQ(kd->map[0].out, glm::dvec3(0.2, 0, 0));
    EXPECT_EQ(kd->map[1].value, 1.0);
    EXPECT_EQ(kd->map[1].out, glm::dvec3(0.8, 0, 0));
    EXPECT_TRUE(kd->placement.identity());
    // The other inputs stay constants; a bound one has no constant to read.
    EXPECT_EQ(term(s, "phong").params.binding("ks"), nullptr);
    EXPECT_THROW(term(s, "lambert").params.number("kd"), std::logic_error);
    EXPECT_TRUE(term(s, "lambert").params.any_binding());
    EXPECT_FALSE(term(s, "phong").params.any_binding());
}

TEST(BindingBuilder, UvMappingAndPlacementStepsInOrder) {
    const Scene s = with_material(Material::lambert().color(bind("checker")
                                                                .scale({2, 2, 2})
                                                                .rotate({0, 0, 90})
                                                                .translate({1, 0, 0})
                                                                .uv_mapping()
                                                                .colors({{1, 1, 1}, {0, 0, 0}})));
    const PatternBinding& b = *std::get<BindingPtr>(s.materials[0].color);
    EXPECT_EQ(b.mapping, Mapping::UV);
    // (1, 0, 0) -> scale (2, 0, 0) -> rotate about z (0, 2, 0) -> translate (1, 2, 0).
    const glm::dvec3 p = b.placement.point({1, 0, 0});
    EXPECT_NEAR(p.x, 1, 1e-15);
    EXPECT_NEAR(p.y, 2, 1e-15);
    EXPECT_NEAR(p.z, 0, 1e-15);
}

TEST(BindingBuilder, ErrorsNameMaterialTermAndParameter) {
    EXPECT_EQ(
        input_error([] {
            with_material(Material::lambert().color(bind("tartan").colors({{1, 1, 1}, {0, 0, 0}})));
        }),
        "SceneBuilder: /materials/m/color/pattern: unknown pattern \"tartan\" (known: " +
            Registry::global().names(PluginKind::Pattern) + ")");
    EXPECT_EQ(
        input_error([] {
            with_material(Material::lambert().set("kd", bind("checker").values({0.5, -1.0})));
        }),
        "SceneBuilder: /materials/m/lambert/kd/map/1: expected a number in [0, 1000], got -1");
    EXPECT_EQ(input_error([] {
                  with_material(Material::lambert().set(
                      "kd", bind("gradient").value_map({{0.5, 0.2}, {2e6, 0.8}})));
              }),
              "SceneBuilder: /materials/m/lambert/kd/map/1/0: expected a map value in [-1e6, "
              "1e6], got 2e+06");
    EXPECT_EQ(input_error([] {
                  with_material(Material::lambert().set("kd", bind("gradient").value_map({})));
              }),
              "SceneBuilder: /materials/m/lambert/kd/map: expected at least one [value, number] "
              "entry");
    // A flag cannot follow a pattern: the builder reaches resolve_binding's own refusal.
    EXPECT_EQ(input_error([] {
                  with_material(Material::lambert().term("mirror").set(
                      "fresnel", bind("checker").values({0.0, 1.0})));
              }),
              "SceneBuilder: /materials/m/mirror/fresnel: expected true or false; only numbers "
              "and colours can follow a pattern");
    EXPECT_EQ(input_error([] {
                  with_material(Material::lambert().color(
                      bind("checker").scale({1, 0, 1}).colors({{1, 1, 1}, {0, 0, 0}})));
              }),
              "SceneBuilder: /materials/m/color/transform: the transformation is singular (its "
              "determinant is 0): it flattens the object");
}

TEST(PluginHelpers, IsZeroReadsConstantsAndEveryMapEntry) {
    const Scene s = with_material(
        Material::lambert()
            .term("mirror", {{"kr", glm::dvec3(0.0)}})
            .term("transparent", {{"transmit", 0.0}})
            .set("filter", bind("checker").values({0.0, 0.0}))
            .set("kd", bind("gradient").value_map({{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.25}})));
    EXPECT_TRUE(is_zero(term(s, "mirror").params, "kr"));             // a zero colour
    EXPECT_TRUE(is_zero(term(s, "transparent").params, "transmit"));  // a zero number
    EXPECT_TRUE(is_zero(term(s, "transparent").params, "filter"));    // a map of zeros
    EXPECT_FALSE(is_zero(term(s, "lambert").params, "kd"));           // its last entry is not 0
    EXPECT_FALSE(is_zero(term(s, "ambient").params, "ka"));           // the default 0.1

    const Scene c =
        with_material(Material::lambert()
                          .term("mirror", {{"kr", glm::dvec3(0.0)}})
                          .set("kr", bind("checker").colors({{0, 0, 0}, {0, 0, 1e-6}})));
    EXPECT_FALSE(is_zero(term(c, "mirror").params, "kr"));  // one channel of one entry
}

TEST(PluginHelpers, UpperBoundIsTheLargestMapEntry) {
    const Scene s = with_material(
        Material::lambert()
            .term("transparent", {{"transmit", 0.125}})
            .set("filter", bind("gradient").value_map({{0.0, 0.1}, {0.5, 0.6}, {1.0, 0.2}}))
            .set("kd", bind("checker").values({0.75, 0.25})));
    EXPECT_EQ(upper_bound(term(s, "transparent").params, "transmit"), 0.125);  // constant
    EXPECT_EQ(upper_bound(term(s, "transparent").params, "filter"), 0.6);      // the middle one
    EXPECT_EQ(upper_bound(term(s, "lambert").params, "kd"), 0.75);             // the first one
}

TEST(BindingBuilder, FilterPlusTransmitUsesTheLargestFilterOfTheMap) {
    // Only the middle entry (0.8) breaks filter + transmit <= 1 with transmit 0.5.
    EXPECT_EQ(input_error([] {
                  with_material(
                      Material::lambert()
                          .term("transparent", {{"transmit", 0.5}})
                          .set("filter",
                               bind("gradient").value_map({{0.0, 0.1}, {0.5, 0.8}, {1.0, 0.2}})));
              }),
              "SceneBuilder: /materials/m/transparent/transmit: expected filter + transmit <= 1");
    // With the largest entry at 0.5 the sum is exactly 1, which is allowed.
    const Scene ok = with_material(
        Material::lambert()
            .term("transparent", {{"transmit", 0.5}})
            .set("filter", bind("gradient").value_map({{0.0, 0.1}, {0.5, 0.5}, {1.0, 0.2}})));
    EXPECT_NE(term(ok, "transparent").params.binding("filter"), nullptr);
    // Both bound to different patterns: the two largest entries add up.
    EXPECT_EQ(input_error([] {
                  with_material(
                      Material::lambert()
                          .term("transparent")
                          .set("filter", bind("checker").values({0.0, 0.6}))
                          .set("transmit", bind("checker").scale({2, 2, 2}).values({0.5, 0.0})));
              }),
              "SceneBuilder: /materials/m/transparent/transmit: expected filter + transmit <= 1");
    // Both bound to the same pattern at the same place (a POV-Ray rgbft colour map): each
    // point reads the same entries of both, so the bound holds entry by entry.
    const Scene parallel = with_material(Material::lambert()
                                             .term("transparent")
                                             .set("filter", bind("checker").values({0.0, 0.6}))
                                             .set("transmit", bind("checker").values({0.5, 0.0})));
    EXPECT_NE(term(parallel, "transparent").params.binding("transmit"), nullptr);
    EXPECT_EQ(input_error([] {
                  with_material(Material::lambert()
                                    .term("transparent")
                                    .set("filter", bind("checker").values({0.0, 0.6}))
                                    .set("transmit", bind("checker").values({0.5, 0.5})));
              }),
              "SceneBuilder: /materials/m/transparent/transmit: expected filter + transmit <= 1 "
              "(map entry 1)");
}

TEST(SceneBuilderPlace, StepsComposeInTheOrderWritten) {
    const Scene s = SceneBuilder()
                        .image(8, 8)
                        .camera(looking_at({0, 0, 10}, {0, 0, 0}))
                        .material("m", Material::lambert())
                        .sphere({0, 0, 0}, 1, "m")
                        .place(Placement().scale({2, 1, 1}).rotate({0, 0, 90}).translate({1, 0, 0}))
                        .box({0, 0, 0}, {1, 1, 1}, "m")
                        .place(Placement().translate({1, 0, 0}))
                        .place(Placement().scale(2))
                        .build();
    ASSERT_EQ(s.objects.size(), 2u);
    // (1, 0, 0) -> scale (2, 0, 0) -> rotate 90 about z (0, 2, 0) -> translate (1, 2, 0); the
    // reverse order would give (0, 4, 0) ... not this.
    const glm::dvec3 a = s.objects[0].transform.point({1, 0, 0});
    EXPECT_NEAR(a.x, 1, 1e-15);
    EXPECT_NEAR(a.y, 2, 1e-15);
    EXPECT_NEAR(a.z, 0, 1e-15);
    ASSERT_EQ(s.objects[0].transform.steps().size(), 3u);
    EXPECT_EQ(s.objects[0].transform.steps()[1].kind, TransformStep::Kind::Rotate);
    // Two place() calls append: translate first, then scale: (1, 1, 1) -> (2, 1, 1) -> (4, 2, 2).
    EXPECT_EQ(s.objects[1].transform.point({1, 1, 1}), glm::dvec3(4, 2, 2));
    EXPECT_EQ(s.objects[1].transform.inverse_point({4, 2, 2}), glm::dvec3(1, 1, 1));
    ASSERT_EQ(s.objects[1].transform.steps().size(), 2u);
    EXPECT_EQ(s.objects[1].transform.steps()[0].kind, TransformStep::Kind::Translate);
    EXPECT_EQ(s.objects[1].transform.steps()[1].kind, TransformStep::Kind::Scale);
}

TEST(SceneBuilderPlace, MatrixStepAndSingularPlacement) {
    // POV-Ray's layout: x -> (0, 1, 0), y -> (-1, 0, 0), z -> z, then translate (5, 6, 7).
    const Scene s = SceneBuilder()
                        .camera(looking_at({0, 0, 10}, {0, 0, 0}))
                        .material("m", Material::lambert())
                        .sphere({0, 0, 0}, 1, "m")
                        .place(Placement().matrix({0, 1, 0, -1, 0, 0, 0, 0, 1, 5, 6, 7}))
                        .build();
    EXPECT_EQ(s.objects[0].transform.point({1, 2, 3}), glm::dvec3(3, 7, 10));
    EXPECT_EQ(input_error([] {
                  SceneBuilder()
                      .camera(looking_at({0, 0, 10}, {0, 0, 0}))
                      .material("m", Material::lambert())
                      .sphere({0, 0, 0}, 1, "m")
                      .place(Placement().matrix({1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}))
                      .build();
              }),
              "SceneBuilder: object 0/transform: the transformation is singular (its "
              "determinant is 0): it flattens the object");
    EXPECT_EQ(input_error([] { SceneBuilder().place(Placement().scale(2)); }),
              "SceneBuilder: place() before any object");
}

}  // namespace
}  // namespace specula
