// SPDX-License-Identifier: Apache-2.0
// SceneBuilder and Material: the fluent API builds the scene it reads like, and rejects what
// the JSON loader rejects.
#include "materials/params/builder.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/input_error.h"

namespace specula {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using specula::testing::input_error;

// Whether `f` throws an InputError whose message contains `part`.
template <class F>
::testing::AssertionResult fails_mentioning(F f, const std::string& part) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string msg = e.what();
        if (msg.find(part) != std::string::npos) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "the message lacks \"" << part << "\": " << msg;
    }
    return ::testing::AssertionFailure() << "no InputError";
}

SceneBuilder basic() {
    SceneBuilder b;
    b.image(64, 48)
        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
        .material("red", Material::lambert().color({0.8, 0.1, 0.1}));
    return b;
}

TEST(SceneBuilder, BuildsTheSceneItDescribes) {
    const Scene s = SceneBuilder()
                        .image(320, 240)
                        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
                        .ambient_light({0.5, 0.5, 0.5})
                        .background({0.1, 0.2, 0.3})
                        .point_light({5, 5, 5}, {1, 1, 1})
                        .directional_light({0, -1, 0}, {0.5, 0.5, 0.5}, false)
                        .material("red", Material::phong().color({0.8, 0.1, 0.1}).ks(0.25).ns(7))
                        .material("grey", Material::blinn_phong().kd(0.3))
                        .sphere({0, 0, 0}, 1, "red")
                        .plane({0, 1, 0}, -1, "grey")
                        .box({-1, -1, -1}, {1, 2, 3}, "red")
                        .build();
    EXPECT_EQ(s.source, "SceneBuilder");
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 240);
    EXPECT_EQ(s.camera.location, glm::dvec3(0, 1, 5));
    EXPECT_EQ(s.camera.angle, 45);
    EXPECT_EQ(s.ambient_light, glm::dvec3(0.5));
    EXPECT_EQ(s.background, glm::dvec3(0.1, 0.2, 0.3));

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, "point");
    EXPECT_EQ(s.lights[0].params.vec("position"), glm::dvec3(5, 5, 5));
    EXPECT_TRUE(s.lights[0].params.flag("shadows"));
    EXPECT_EQ(s.lights[1].type, "directional");
    EXPECT_FALSE(s.lights[1].params.flag("shadows"));

    ASSERT_EQ(s.materials.size(), 2u);
    const MaterialDesc& red = s.materials[s.find_material("red")];
    EXPECT_EQ(std::get<glm::dvec3>(red.color), glm::dvec3(0.8, 0.1, 0.1));
    ASSERT_EQ(red.terms.size(), 3u);  // phong() = ambient + lambert + phong, in that order
    EXPECT_EQ(red.terms[0].type, "ambient");
    EXPECT_EQ(red.terms[1].type, "lambert");
    EXPECT_EQ(red.terms[2].type, "phong");
    EXPECT_EQ(red.terms[2].params.number("ks"), 0.25);
    EXPECT_EQ(red.terms[2].params.number("ns"), 7);
    EXPECT_EQ(red.terms[0].params.vec("ka"), glm::dvec3(0.1));  // defaults are filled in
    const MaterialDesc& grey = s.materials[s.find_material("grey")];
    EXPECT_EQ(grey.terms[1].params.number("kd"), 0.3);
    EXPECT_EQ(grey.terms[2].type, "blinn_phong");

    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[0].material, s.find_material("red"));
    EXPECT_EQ(s.objects[1].material, s.find_material("grey"));
    EXPECT_EQ(s.objects[0].shape.type, "sphere");
    EXPECT_EQ(s.objects[0].shape.params.number("radius"), 1);
    EXPECT_EQ(s.objects[2].shape.params.vec("max"), glm::dvec3(1, 2, 3));
}

TEST(SceneBuilder, OutOfRangeParameterNamesMaterialTermAndParameter) {
    const std::string msg =
        input_error([] { basic().material("shiny", Material::phong().ks(0.5).ns(-3)).build(); });
    EXPECT_EQ(msg, "SceneBuilder: /materials/shiny/phong/ns: expected a number >= 0, got -3");
}

TEST(SceneBuilder, UnknownMaterialReference) {
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().sphere({0, 0, 0}, 1, "blue").build();
        },
        "unknown material 'blue'"));
}

TEST(SceneBuilder, MaterialDefinedTwice) {
    EXPECT_TRUE(fails_mentioning([] { basic().material("red", Material::lambert()).build(); },
                                 "'red' defined twice"));
}

TEST(SceneBuilder, InvalidMaterialName) {
    EXPECT_TRUE(fails_mentioning(
        [] { basic().material("x\" } #include \"evil", Material::lambert()).build(); },
        "invalid name"));
}

TEST(SceneBuilder, UnknownTermAndLight) {
    EXPECT_TRUE(fails_mentioning(
        [] { basic().material("m", Material::none().term("phnog")).build(); },
        "unknown term plugin 'phnog' (known: " + Registry::global().names(PluginKind::Term) + ")"));
    EXPECT_TRUE(fails_mentioning([] { basic().light("laser", {}).build(); },
                                 "SceneBuilder: light 0/type: unknown light plugin 'laser'"));
}

TEST(SceneBuilder, LightParametersAreValidated) {
    EXPECT_EQ(input_error([] {
                  basic().point_light({0, 5, 0}, {1, -1, 1}).build();
              }),
              "SceneBuilder: light 0/color: expected an RGB colour [r, g, b] of finite numbers "
              ">= 0, got [1, -1, 1]");
    EXPECT_EQ(input_error([] {
                  basic().directional_light({0, 0, 0}, {1, 1, 1}).build();
              }),
              "SceneBuilder: light 0/direction: expected a non-zero vector [x, y, z] of finite "
              "numbers, got [0, 0, 0]");
}

// A plane is normal . P = offset for the normal as written: 2y = 4 is the plane y = 2, and
// 3x + 4z = 10 lies 2 from the origin. The shape divides both by the normal's length.
TEST(SceneBuilder, PlaneIsNormalDotPEqualsOffsetForTheNormalAsWritten) {
    const Scene s = basic().plane({0, 2, 0}, 4, "red").plane({3, 0, 4}, 10, "red").build();
    const ShapePlugin* plane = Registry::global().find<ShapePlugin>("plane");
    ASSERT_NE(plane, nullptr);
    const auto a = plane->create(s.objects[0].shape.params, Transform(), RenderFrame{});
    EXPECT_TRUE(a->inside({0, 1.999, 0}));
    EXPECT_FALSE(a->inside({0, 2.001, 0}));
    const auto b = plane->create(s.objects[1].shape.params, Transform(), RenderFrame{});
    EXPECT_TRUE(b->inside(glm::dvec3(0.6, 0, 0.8) * 1.999));
    EXPECT_FALSE(b->inside(glm::dvec3(0.6, 0, 0.8) * 2.001));
}

TEST(SceneBuilder, GeometryAndImageAreChecked) {
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().sphere({0, 0, 0}, 0, "red").build();
        },
        "radius: expected a number > 0"));
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().plane({0, 0, 0}, 1, "red").build();
        },
        "normal: expected a non-zero vector"));
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().box({0, 0, 0}, {1, 0, 1}, "red").build();
        },
        "max: expected max > min on every axis"));
    EXPECT_TRUE(fails_mentioning([] { basic().image(0, 10).build(); }, "/image"));
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().camera(looking_at({1, 1, 1}, {1, 1, 1})).build();
        },
        "/camera/look_at"));
}

TEST(Material, SetNeedsExactlyOneTermDeclaringTheParameter) {
    // Checked when the scene is built, against the builder's registry.
    // No term of a Lambert material has a Phong exponent.
    EXPECT_TRUE(fails_mentioning([] { basic().material("l", Material::lambert().ns(10)).build(); },
                                 "'ns'"));
    // Two highlight terms both declare ks: set() cannot know which one is meant.
    EXPECT_TRUE(fails_mentioning(
        [] { basic().material("p", Material::phong().term("blinn_phong").ks(0.3)).build(); },
        "several"));
    // term() with explicit parameters is the way round that.
    const Scene s =
        basic()
            .material(
                "two",
                Material::none().term("phong", {{"ks", 0.3}}).term("blinn_phong", {{"ks", 0.7}}))
            .build();
    const MaterialDesc& m = s.materials[s.find_material("two")];
    EXPECT_EQ(m.terms[0].params.number("ks"), 0.3);
    EXPECT_EQ(m.terms[1].params.number("ks"), 0.7);
}

// The JSON loader rejects a negative or non-finite material colour (scene_json_test); the
// builder promises the same checks, and NaN would otherwise reach the .pov text as "NaN". The
// message must name the material and the field.
TEST(SceneBuilder, MaterialColourIsValidatedLikeJson) {
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().material("neg", Material::lambert().color({-0.5, 0, 0})).build();
        },
        "/materials/neg/color"));
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().material("nan", Material::lambert().color({kNaN, 0, 0})).build();
        },
        "/materials/nan/color"));
}

// ambient_light and background end up in the SDL as numbers; they must be finite.
TEST(SceneBuilder, AmbientLightAndBackgroundMustBeFinite) {
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().ambient_light({kNaN, 1, 1}).build();
        },
        "ambient_light"));
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().background({0, std::numeric_limits<double>::infinity(), 0}).build();
        },
        "background"));
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// Material::set finds its term when the scene is built, with the builder's registry.
TEST(SceneBuilder, SetNamesTheMaterialWhenNoTermHasTheParameter) {
    try {
        SceneBuilder()
            .material("m", Material::lambert().ks(0.5))
            .sphere({0, 0, -5}, 1, "m")
            .build();
        ADD_FAILURE() << "built";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "/materials/m: no term of this material has a parameter 'ks'"),
                  std::string::npos)
            << e.what();
    }
    const Scene s = SceneBuilder()
                        .material("m", Material::phong().ks(0.25).ns(7))
                        .sphere({0, 0, -5}, 1, "m")
                        .build();
    EXPECT_EQ(s.materials[0].terms[2].params.number("ks"), 0.25);
    EXPECT_EQ(s.materials[0].terms[2].params.number("ns"), 7);
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// Values as a user types them: an int where a number goes, three ints for a colour, a bool,
// a string literal; each lands as the type the schema declares.
TEST(SceneBuilder, ParameterValuesTakeIntsDoublesAndNaturalLiterals) {
    const Scene s =
        basic()
            .material("glass", Material::lambert()
                                   .ior(1.5)
                                   .term("phong", {{"ks", 0.9}, {"ns", 300}})
                                   .term("transparent", {{"filter", 0}, {"transmit", 0.8f}})
                                   .term("mirror", {{"kr", {1, 1, 1}}, {"fresnel", true}}))
            .light("point", {{"position", {5, 5, 5}}, {"color", {1, 1, 1}}})
            .object("sphere", {{"center", {0, 0, 0}}, {"radius", 2}}, "glass")
            .build();
    const MaterialDesc& glass = s.materials[s.find_material("glass")];
    EXPECT_EQ(glass.ior, 1.5);
    ASSERT_EQ(glass.terms.size(), 5u);
    EXPECT_EQ(glass.terms[2].params.number("ns"), 300);
    EXPECT_EQ(glass.terms[3].params.number("filter"), 0);
    EXPECT_FLOAT_EQ(float(glass.terms[3].params.number("transmit")), 0.8f);
    EXPECT_EQ(glass.terms[4].params.vec("kr"), glm::dvec3(1));
    EXPECT_TRUE(glass.terms[4].params.flag("fresnel"));
    EXPECT_EQ(s.lights[0].params.vec("position"), glm::dvec3(5));
    EXPECT_EQ(s.objects[0].shape.params.number("radius"), 2);
    // An int is range-checked like the double it becomes.
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().material("m", Material::lambert().term("phong", {{"ns", -3}})).build();
        },
        "ns: expected a number >= 0, got -3"));
    // A bool where a number goes is still refused by the schema, not silently converted.
    EXPECT_TRUE(fails_mentioning(
        [] {
            basic().material("m", Material::lambert().term("phong", {{"ks", true}})).build();
        },
        "ks"));
}

}  // namespace
}  // namespace specula
