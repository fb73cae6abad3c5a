// SPDX-License-Identifier: Apache-2.0
// Map entries that are patterns of their own (POV-Ray's pigment_map): read from scene files and
// from the C++ builder with their messages, blended by the native renderer as POV-Ray blends
// pigments, and written back as pigment_map, a list of pigments, or nested texture maps.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/model/scene_schema.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/input_error.h"
#include "support/load_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using json = nlohmann::json;
using specula::testing::input_error;

// A gradient whose middle entry is a checker of its own, on material "m" of a plane.
const char* const kScene = R"({
  "materials": {
    "m": {
      "color": {"pattern": "gradient", "direction": [0, 1, 0],
                "map": [[0, [1, 0, 0]],
                        [0.5, {"pattern": "checker", "map": [[0, 0, 1], [1, 1, 1]],
                               "transform": [{"scale": 0.25}]}],
                        [1, [0, 1, 0]]],
                "transform": [{"scale": 2}]},
      "lambert": {"kd": 0.8}
    }
  },
  "objects": [{"type": "plane", "material": "m"}]
})";

std::string with(const std::string& ptr, const json& value) {
    json j = json::parse(kScene);
    j[json::json_pointer(ptr)] = value;
    return j.dump();
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(PatternMap, AnEntryThatIsAPatternObjectLoadsAsItsOwnBinding) {
    const Scene s = load_scene_text(kScene, "t.json");
    const PatternBinding& b = **std::get_if<BindingPtr>(&s.materials[0].color);
    ASSERT_EQ(b.map.size(), 3u);
    EXPECT_TRUE(nested(b));
    EXPECT_EQ(b.map[0].sub, nullptr);
    EXPECT_EQ(b.map[0].out, glm::dvec3(1, 0, 0));
    ASSERT_NE(b.map[1].sub, nullptr);
    EXPECT_EQ(b.map[1].value, 0.5);
    const PatternBinding& sub = *b.map[1].sub;
    EXPECT_EQ(sub.pattern.type, "checker");
    EXPECT_EQ(sub.style, MapStyle::List);
    EXPECT_EQ(sub.yields, ParamType::Color);
    // Its placement is its own, in object space: the gradient's scale does not enter it.
    EXPECT_EQ(sub.placement.matrix()[0][0], 0.25);
    EXPECT_FALSE(nested(sub));
}

// Where a sub-pattern is written wrong, the message names its own place in the file.
TEST(PatternMap, ASubPatternsErrorsNameItsPlace) {
    EXPECT_EQ(specula::testing::load_error(with("/materials/m/color/map/1/1/pattern", "chekcer")),
              "t.json: /materials/m/color/map/1/1/pattern: unknown pattern \"chekcer\" "
              "(known: " +
                  Registry::global().names(PluginKind::Pattern) + ")");
    EXPECT_EQ(specula::testing::load_error(with("/materials/m/color/map/1/1/map/0", json(2))),
              "t.json: /materials/m/color/map/1/1/map/0: expected an array of 3 numbers, got 2");
    // A number input's sub-pattern must give numbers: an image gives colours only.
    const json image = {{"pattern", "image"}, {"file", "a.png"}, {"colorspace", "srgb_texture"}};
    json j = json::parse(kScene);
    j["materials"]["m"]["lambert"]["kd"] = {{"pattern", "checker"},
                                            {"map", json::array({0.5, image})}};
    EXPECT_EQ(specula::testing::load_error(j.dump()),
              "t.json: /materials/m/lambert/kd/map/1: pattern \"image\" gives a colour of its "
              "own; it can drive colour inputs only");
}

TEST(PatternMap, TheBuilderWritesTheSameEntries) {
    const PatternRef ref =
        bind("gradient")
            .param("direction", glm::dvec3(0, 1, 0))
            .scale({2, 2, 2})
            .entry(0, glm::dvec3(1, 0, 0))
            .entry(0.5, bind("checker").scale({0.25, 0.25, 0.25}).colors({{0, 0, 1}, {1, 1, 1}}))
            .entry(1, glm::dvec3(0, 1, 0));
    const BindingPtr b =
        resolve_binding(Registry::global(), *material_schema().find("color"), ref.request(), "c++");
    const Scene s = load_scene_text(kScene, "t.json");
    const PatternBinding& from_json = **std::get_if<BindingPtr>(&s.materials[0].color);
    EXPECT_TRUE(parallel(*b, from_json));
    ASSERT_NE(b->map[1].sub, nullptr);
    EXPECT_EQ(b->map[1].sub->map[1].out, glm::dvec3(1, 1, 1));
    EXPECT_EQ(b->map[2].out, glm::dvec3(0, 1, 0));
}

// A sub-pattern whose entries are one colour gives that colour everywhere, so the nested map
// must render bit for bit as the flat colour map it stands for; a sub-pattern that varies
// must change the picture.
TEST(PatternMap, RendersAsTheColourMapItStandsFor) {
    const auto scene = [](const PatternRef& colour) {
        return SceneBuilder()
            .image(40, 30)
            .camera(looking_at({0, 2, 5}, {0, 0.5, 0}, 45))
            .point_light({4, 6, 5}, {1, 1, 1})
            .material("m", Material::lambert().color(colour).kd(0.8))
            .sphere({0, 0.5, 0}, 1, "m")
            .build();
    };
    const PatternRef flat =
        bind("gradient")
            .param("direction", glm::dvec3(0, 1, 0))
            .scale({1.5, 1.5, 1.5})
            .color_map({{0, {1, 0, 0}}, {0.5, {0.2, 0.3, 0.9}}, {1, {0, 1, 0}}});
    const auto with_sub = [](const glm::dvec3& a, const glm::dvec3& b) {
        return bind("gradient")
            .param("direction", glm::dvec3(0, 1, 0))
            .scale({1.5, 1.5, 1.5})
            .entry(0, glm::dvec3(1, 0, 0))
            .entry(0.5, bind("checker").scale({0.2, 0.2, 0.2}).colors({a, b}))
            .entry(1, glm::dvec3(0, 1, 0));
    };
    const Image want = render(scene(flat));
    const Image same = render(scene(with_sub({0.2, 0.3, 0.9}, {0.2, 0.3, 0.9})));
    ASSERT_EQ(want.rgb.size(), same.rgb.size());
    EXPECT_EQ(want.rgb, same.rgb);
    const Image other = render(scene(with_sub({0.2, 0.3, 0.9}, {1, 1, 1})));
    EXPECT_NE(want.rgb, other.rgb);
}

Scene sphere_with(const Material& m) {
    return SceneBuilder()
        .image(16, 12)
        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
        .point_light({5, 5, 5}, {1, 1, 1})
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m")
        .build();
}

TEST(PatternMap, ExportsAsPigmentMapOrAListOfPigments) {
    const std::string blend = export_povray(sphere_with(Material::lambert().color(
        bind("gradient")
            .scale({2, 2, 2})
            .entry(0, glm::dvec3(1, 0, 0))
            .entry(1, bind("checker").scale({0.25, 0.25, 0.25}).colors({{0, 0, 1}, {1, 1, 1}})))));
    EXPECT_TRUE(contains(blend,
                         "pigment_map { [0 rgb <1, 0, 0>] [1 checker rgb <0, 0, 1>, "
                         "rgb <1, 1, 1> scale <0.25, 0.25, 0.25> transform { scale "
                         "<2, 2, 2> inverse }] } scale <2, 2, 2>"))
        << blend;
    const std::string list = export_povray(sphere_with(Material::lambert().color(
        bind("checker")
            .entry(0, glm::dvec3(1, 0, 0))
            .entry(1, bind("gradient").color_map({{0, {0, 0, 0}}, {1, {1, 1, 1}}})))));
    EXPECT_TRUE(contains(list, "checker pigment { rgb <1, 0, 0> }, pigment { gradient")) << list;
}

// POV-Ray reads a map's entries at the point its pattern saw after its turbulence, which no
// placement undoes: refused, but for marble and wood, whose turbulence is their own.
TEST(PatternMap, APatternWithinATurbulentPatternsMapHasNoPovRayForm) {
    const auto colour = [](const std::string& outer) {
        return Material::lambert().color(
            bind(outer)
                .param("turbulence", 0.5)
                .entry(0, glm::dvec3(1, 0, 0))
                .entry(1, bind("checker").colors({{0, 0, 1}, {1, 1, 1}})));
    };
    EXPECT_TRUE(contains(input_error([&] { export_povray(sphere_with(colour("gradient"))); }),
                         "POV-Ray reads the entries of a turbulent pattern's map at its "
                         "turbulent point"));
    EXPECT_TRUE(contains(export_povray(sphere_with(colour("wood"))), "pigment_map {"));
    // A uv-mapped pattern hands its entries (u, v, 0): a solid entry has no POV-Ray form.
    const Material uv =
        Material::lambert().color(bind("gradient")
                                      .uv_mapping()
                                      .entry(0, glm::dvec3(1, 0, 0))
                                      .entry(1, bind("checker").colors({{0, 0, 1}, {1, 1, 1}})));
    EXPECT_TRUE(contains(input_error([&] { export_povray(sphere_with(uv)); }),
                         "POV-Ray reads the entries of a uv-mapped pattern's map at (u, v, 0)"));
}

// A term input whose map holds a pattern becomes a texture_map holding a patterned texture.
TEST(PatternMap, ATermInputsNestedMapExportsAsNestedTextures) {
    const std::string sdl = export_povray(
        sphere_with(Material::lambert()
                        .color({0.8, 0.8, 0.8})
                        .set("kd", bind("checker").entry(0, 0.2).entry(
                                       1, bind("gradient").value_map({{0, 0.3}, {1, 0.9}})))));
    EXPECT_TRUE(contains(sdl, "checker")) << sdl;
    EXPECT_TRUE(contains(sdl, "texture_map {")) << sdl;
}

// POV-Ray's average: the weighted mean of its entries, whatever the point.
TEST(PatternMap, AnAverageIsTheWeightedMeanOfItsEntries) {
    const auto scene = [](const Material& m) {
        return SceneBuilder()
            .image(24, 18)
            .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
            .point_light({4, 6, 5}, {1, 1, 1})
            .material("m", m)
            .sphere({0, 0, 0}, 1, "m")
            .build();
    };
    const Image mean = render(scene(Material::lambert().color(
        bind("average").entry(1, glm::dvec3(0.9, 0.2, 0.1)).entry(3, glm::dvec3(0.1, 0.6, 0.5)))));
    const Image plain = render(scene(Material::lambert().color({0.3, 0.5, 0.4})));
    ASSERT_EQ(mean.rgb.size(), plain.rgb.size());
    float worst = 0;
    for (std::size_t i = 0; i < mean.rgb.size(); ++i)
        worst = std::max(worst, std::abs(mean.rgb[i] - plain.rgb[i]));
    EXPECT_LT(worst, 1e-6f);  // float shading of (0.9 + 0.3, ...) / 4 against 0.3, ...
    EXPECT_GT(*std::max_element(plain.rgb.begin(), plain.rgb.end()), 0.1f);

    const std::string sdl = export_povray(scene(Material::lambert().color(
        bind("average")
            .entry(1, glm::dvec3(0.9, 0.2, 0.1))
            .entry(2, bind("gradient").color_map({{0, {0, 0, 0}}, {1, {1, 1, 1}}})))));
    EXPECT_TRUE(
        contains(sdl, "pigment { average pigment_map { [1 rgb <0.9, 0.2, 0.1>] [2 gradient"))
        << sdl;
    json j = json::parse(kScene);
    j["materials"]["m"]["color"] =
        json::parse(R"({"pattern": "average", "map": [[1, [1, 0, 0]], [-1, [0, 1, 0]]]})");
    EXPECT_EQ(specula::testing::load_error(j.dump()),
              "t.json: /materials/m/color/map/1/0: expected an average's weight >= 0, got -1");
    j["materials"]["m"]["color"]["map"] = json::parse("[[0, [1, 0, 0]], [0, [0, 1, 0]]]");
    EXPECT_EQ(specula::testing::load_error(j.dump()),
              "t.json: /materials/m/color/map: the weights (entry values) of an average sum to 0");
}

// POV-Ray's normal_map: a normal whose entries are normals of their own, on POV-Ray's method.
const char* const kNormalScene = R"({
  "materials": {
    "m": {
      "color": [0.8, 0.8, 0.8],
      "lambert": {"kd": 0.8},
      "normal": {"pattern": "gradient", "method": "povray",
                 "normal_map": [[0.2, {"pattern": "bumps", "method": "povray", "bump_size": 0.8}],
                                [0.8, {"pattern": "ripples", "method": "povray",
                                       "transform": [{"scale": 0.5}]}]],
                 "transform": [{"scale": 2}]}
    }
  },
  "objects": [{"type": "sphere", "material": "m"}]
})";

std::string normal_with(const std::string& ptr, const json& value) {
    json j = json::parse(kNormalScene);
    j[json::json_pointer(ptr)] = value;
    return j.dump();
}

TEST(PatternMap, ANormalMapLoadsItsEntriesAsNormals) {
    const Scene s = load_scene_text(kNormalScene, "t.json");
    const BumpDesc& n = *s.materials[0].normal;
    ASSERT_EQ(n.normal_map.size(), 2u);
    EXPECT_EQ(n.normal_map[0].value, 0.2);
    EXPECT_EQ(n.normal_map[0].normal->height.pattern.type, "bumps");
    EXPECT_EQ(n.normal_map[0].normal->size, 0.8);
    EXPECT_EQ(n.normal_map[1].normal->height.placement.matrix()[0][0], 0.5);
    const std::string sdl = export_povray(s);
    EXPECT_TRUE(contains(sdl,
                         "normal_map { [0.2 bumps noise_generator 2 frequency 1 phase 0 "
                         "ramp_wave bump_size 0.8 accuracy 0.02 transform { scale <2, 2, 2> "
                         "inverse }] [0.8 ripples"))
        << sdl;
}

TEST(PatternMap, ANormalMapsMistakesAreNamed) {
    const std::string at = "t.json: /materials/m/normal";
    EXPECT_EQ(specula::testing::load_error(normal_with("/materials/m/normal/method", "blinn")),
              at + "/method: a normal_map blends POV-Ray's normals; expected \"povray\"");
    EXPECT_EQ(specula::testing::load_error(normal_with("/materials/m/normal/bump_size", 0.3)),
              at + "/bump_size: a normal with a normal_map takes its perturbation from its "
                   "entries, each with its own; this key has no meaning here");
    EXPECT_EQ(specula::testing::load_error(
                  normal_with("/materials/m/normal/normal_map/1/1/pattern", "rippels")),
              at + "/normal_map/1/1/pattern: unknown pattern \"rippels\" (known: " +
                  Registry::global().names(PluginKind::Pattern) + ")");
    EXPECT_EQ(specula::testing::load_error(normal_with("/materials/m/normal/normal_map/0", 0.5)),
              at + "/normal_map/0: expected [value, normal object], got 0.5");
    json checker = json::parse(kNormalScene);
    checker["materials"]["m"]["normal"]["pattern"] = "checker";
    EXPECT_EQ(specula::testing::load_error(checker.dump()),
              at + "/normal_map/0: expected an object, got [0.2,{\"bump_size\":0.8,\"method\":"
                   "\"povray\",\"pattern\":\"bumps\"}]");
}

}  // namespace
}  // namespace specula
