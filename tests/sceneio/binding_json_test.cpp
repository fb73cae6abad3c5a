// SPDX-License-Identifier: Apache-2.0
// Pattern bindings in scene files: a number or colour input given as {"pattern": ...} loads
// into a PatternBinding with its map, placement and mapping, and every malformed binding is
// refused with the file, the JSON pointer of the offending value and what was expected.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "materials/mapping/pattern.h"
#include "materials/model/registry.h"
#include "sceneio/scene_json.h"
#include "support/load_error.h"

namespace specula {
namespace {

using json = nlohmann::json;

// One material "m" with a checker on its colour and another on lambert's kd, and a plane
// using it; the error tests replace one value in it.
const char* const kScene = R"({
  "materials": {
    "m": {
      "color": {"pattern": "checker", "map": [[0.25, 0.5, 0.75], [1, 0.5, 0]],
                "transform": [{"scale": 0.5}, {"translate": [1, 2, 3]}]},
      "ambient": {"ka": 0.1},
      "lambert": {"kd": {"pattern": "checker", "map": [0.2, 0.8], "mapping": "uv"}},
      "mirror": {"kr": [0.1, 0.1, 0.1]}
    }
  },
  "objects": [{"type": "plane", "material": "m"}]
})";

const auto& error_of = specula::testing::load_error;

// kScene with the value at JSON pointer `ptr` replaced (or added).
std::string with(const std::string& ptr, const json& value) {
    json j = json::parse(kScene);
    j[json::json_pointer(ptr)] = value;
    return j.dump();
}

const PluginUse& term(const MaterialDesc& m, const std::string& type) {
    for (const PluginUse& t : m.terms)
        if (t.type == type) return t;
    throw std::logic_error("no term " + type);
}

// A gradient on kd with a blend map, to break one thing in.
json gradient_kd() {
    return json::parse(R"({"pattern": "gradient", "direction": [0, 1, 0], "frequency": 2,
                           "wave": "triangle",
                           "map": [[0, 0.1], [0.5, 0.4], [0.5, 0.6], [1, 0.9]]})");
}

TEST(BindingJson, CheckerOnColourAndOnKdLoads) {
    const Scene s = load_scene_text(kScene, "t.json");
    ASSERT_EQ(s.materials.size(), 1u);
    const MaterialDesc& m = s.materials[0];

    const BindingPtr* cp = std::get_if<BindingPtr>(&m.color);
    ASSERT_TRUE(cp && *cp);
    const PatternBinding& c = **cp;
    EXPECT_EQ(c.pattern.type, "checker");
    EXPECT_EQ(c.style, MapStyle::List);
    EXPECT_EQ(c.yields, ParamType::Color);
    EXPECT_EQ(c.mapping, Mapping::Solid);  // the default
    ASSERT_EQ(c.map.size(), 2u);
    // List entries are numbered by their index, whatever was written.
    EXPECT_EQ(c.map[0].value, 0);
    EXPECT_EQ(c.map[0].out, glm::dvec3(0.25, 0.5, 0.75));
    EXPECT_EQ(c.map[1].value, 1);
    EXPECT_EQ(c.map[1].out, glm::dvec3(1, 0.5, 0));
    // Scale 0.5 first, then translate: (1, 1, 1) -> (0.5, 0.5, 0.5) -> (1.5, 2.5, 3.5).
    ASSERT_EQ(c.placement.steps().size(), 2u);
    EXPECT_EQ(c.placement.steps()[0].kind, TransformStep::Kind::Scale);
    EXPECT_EQ(c.placement.steps()[0].v, glm::dvec3(0.5));
    EXPECT_EQ(c.placement.steps()[1].kind, TransformStep::Kind::Translate);
    EXPECT_EQ(c.placement.point({1, 1, 1}), glm::dvec3(1.5, 2.5, 3.5));
    EXPECT_EQ(c.placement.matrix()[3][0], 1);  // translation column
    EXPECT_EQ(c.placement.matrix()[0][0], 0.5);
    EXPECT_EQ(c.placement.inverse_point({1.5, 2.5, 3.5}), glm::dvec3(1, 1, 1));
    EXPECT_FALSE(c.placement.identity());

    const PatternBinding* kd = term(m, "lambert").params.binding("kd");
    ASSERT_NE(kd, nullptr);
    EXPECT_EQ(kd->pattern.type, "checker");
    EXPECT_EQ(kd->style, MapStyle::List);
    EXPECT_EQ(kd->yields, ParamType::Number);
    EXPECT_EQ(kd->mapping, Mapping::UV);
    ASSERT_EQ(kd->map.size(), 2u);
    EXPECT_EQ(kd->map[0].out, glm::dvec3(0.2, 0, 0));  // numbers live in out.x
    EXPECT_EQ(kd->map[1].out, glm::dvec3(0.8, 0, 0));
    EXPECT_TRUE(kd->placement.identity());
    // The constant inputs beside it stay constants.
    EXPECT_EQ(term(m, "ambient").params.binding("ka"), nullptr);
    EXPECT_EQ(term(m, "ambient").params.vec("ka"), glm::dvec3(0.1));
}

TEST(BindingJson, GradientBlendMapKeepsItsValuesAndParameters) {
    const Scene s = load_scene_text(with("/materials/m/lambert/kd", gradient_kd()), "t.json");
    const PatternBinding* b = term(s.materials[0], "lambert").params.binding("kd");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->pattern.type, "gradient");
    EXPECT_EQ(b->style, MapStyle::Blend);
    EXPECT_EQ(b->mapping, Mapping::Solid);
    ASSERT_EQ(b->map.size(), 4u);
    const double values[] = {0, 0.5, 0.5, 1}, outs[] = {0.1, 0.4, 0.6, 0.9};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(b->map[i].value, values[i]) << i;
        EXPECT_EQ(b->map[i].out.x, outs[i]) << i;
    }
    const ParamSet& p = b->pattern.params;
    EXPECT_EQ(p.vec("direction"), glm::dvec3(0, 1, 0));
    EXPECT_EQ(p.number("frequency"), 2);
    EXPECT_EQ(p.number("phase"), 0);  // default filled in
    EXPECT_EQ(p.str("wave"), "triangle");
}

TEST(BindingJson, UnknownPatternListsTheKnownOnes) {
    EXPECT_EQ(error_of(with("/materials/m/color/pattern", "tartan")),
              "t.json: /materials/m/color/pattern: unknown pattern \"tartan\" (known: " +
                  Registry::global().names(PluginKind::Pattern) + ")");
}

TEST(BindingJson, PatternObjectWithoutPattern) {
    EXPECT_EQ(error_of(with("/materials/m/color", json::parse(R"({"map": [0, 1]})"))),
              "t.json: /materials/m/color: a pattern object needs \"pattern\" (known: " +
                  Registry::global().names(PluginKind::Pattern) + ")");
}

TEST(BindingJson, CheckerTakesExactlyTwoEntries) {
    EXPECT_EQ(error_of(with("/materials/m/color/map",
                            json::parse("[[1, 1, 1], [0, 0, 0], [0.5, 0.5, 0.5]]"))),
              "t.json: /materials/m/color/map: pattern \"checker\" takes a list of 2 colours, "
              "got 3 entries");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd/map", json::parse("[0.5]"))),
              "t.json: /materials/m/lambert/kd/map: pattern \"checker\" takes a list of 2 "
              "numbers, got 1 entries");
}

TEST(BindingJson, BlendMapValuesLieWithinAMillion) {
    json g = gradient_kd();
    g["map"] = json::parse("[[0, 0.1], [1.001, 0.9]]");  // as stones1.inc writes, accepted
    EXPECT_NO_THROW(load_scene_text(with("/materials/m/lambert/kd", g), "t.json"));
    g["map"] = json::parse("[[0, 0.1], [2e6, 0.9]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/map/1/0: expected a map value in [-1e6, 1e6], got "
              "2e+06");
    g["map"] = json::parse("[[-1.5e6, 0.1], [1, 0.9]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/map/0/0: expected a map value in [-1e6, 1e6], "
              "got -1500000");
}

TEST(BindingJson, RangeEntriesAreTwoEntriesAndTheirErrorsNameTheirPlace) {
    json g = gradient_kd();
    g["map"] = json::parse("[[0, 0.5, 0.1, 0.4], [0.5, 1, 0.6, 0.9]]");
    const Scene s = load_scene_text(with("/materials/m/lambert/kd", g), "t.json");
    const PatternBinding* b = term(s.materials[0], "lambert").params.binding("kd");
    ASSERT_NE(b, nullptr);
    ASSERT_EQ(b->map.size(), 4u);
    EXPECT_EQ(b->map[1].value, 0.5);
    EXPECT_EQ(b->map[1].out.x, 0.4);
    EXPECT_EQ(b->map[2].out.x, 0.6);
    g["map"] = json::parse("[[0, 0.5, 0.1, 0.4], [0.75, 2e6, 0.6, 0.9]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/map/1/1: expected a map value in [-1e6, 1e6], got "
              "2e+06");
    g["map"] = json::parse("[[0, 0.5, 0.1, 0.4], [0.5, 1, 0.6, -2]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g))
                  .rfind("t.json: /materials/m/lambert/kd/map/1/3: expected ", 0),
              0u);
    g["map"] = json::parse("[[0, 0.5, 0.1]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/map/0: expected [value, number] or a range [from, "
              "to, number, number] (an output may be a pattern object), got [0,0.5,0.1]");
}

TEST(BindingJson, BlendMapValuesMayDecreaseAsInPovRay) {
    // woods.inc writes maps whose values step back; POV-Ray looks them up as written.
    json g = gradient_kd();
    g["map"] = json::parse("[[0, 0.1], [0.75, 0.5], [0.25, 0.9]]");
    const Scene s = load_scene_text(with("/materials/m/lambert/kd", g), "t.json");
    const PatternBinding* b = term(s.materials[0], "lambert").params.binding("kd");
    ASSERT_NE(b, nullptr);
    ASSERT_EQ(b->map.size(), 3u);
    EXPECT_EQ(b->map[2].value, 0.25);
}

TEST(BindingJson, MapOutputMustSuitTheInputItFeeds) {
    // kd >= 0: the second checker entry is out of range.
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd/map", json::parse("[0.5, -1]"))),
              "t.json: /materials/m/lambert/kd/map/1: expected a number in [0, 1000], got -1");
    // In a blend map the output is the entry's second element.
    json g = gradient_kd();
    g["map"] = json::parse("[[0, 0.1], [1, -1]]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/map/1/1: expected a number in [0, 1000], got -1");
    // A colour entry with a negative channel.
    EXPECT_EQ(error_of(with("/materials/m/color/map", json::parse("[[1, 1, 1], [0, -0.5, 0]]"))),
              "t.json: /materials/m/color/map/1: expected an RGB colour [r, g, b] of finite "
              "numbers >= 0, got [0, -0.5, 0]");
    // A number where a colour is expected.
    EXPECT_EQ(error_of(with("/materials/m/color/map", json::parse("[[1, 1, 1], 0.5]"))),
              "t.json: /materials/m/color/map/1: expected an array of 3 numbers, got 0.5");
}

TEST(BindingJson, BoolParameterCannotFollowAPattern) {
    const json p = json::parse(R"({"pattern": "checker", "map": [0, 1]})");
    EXPECT_EQ(error_of(with("/materials/m/mirror/fresnel", p)),
              "t.json: /materials/m/mirror/fresnel: expected true or false, got "
              "{\"map\":[0,1],\"pattern\":\"checker\"} (only numbers and colours can "
              "follow a pattern)");
}

TEST(BindingJson, MappingIsSolidOrUv) {
    EXPECT_EQ(error_of(with("/materials/m/color/mapping", "planar")),
              "t.json: /materials/m/color/mapping: expected \"solid\" or \"uv\", got \"planar\"");
    EXPECT_EQ(error_of(with("/materials/m/color/mapping", 1)),
              "t.json: /materials/m/color/mapping: expected a string, got 1");
}

TEST(BindingJson, MapIsRequired) {
    json j = json::parse(kScene);
    j["materials"]["m"]["color"].erase("map");
    EXPECT_EQ(error_of(j.dump()), "t.json: /materials/m/color: missing key \"map\"");
    EXPECT_EQ(error_of(with("/materials/m/color/map", json::array())),
              "t.json: /materials/m/color/map: expected a non-empty array");
}

TEST(BindingJson, UnknownParameterOfThePattern) {
    // checker has no parameters at all; gradient lists its own.
    EXPECT_EQ(error_of(with("/materials/m/color/frequency", 2)),
              "t.json: /materials/m/color/frequency: unknown parameter (known: none)");
    json g = gradient_kd();
    g["freq"] = 2;
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/freq: unknown parameter (known: direction, "
              "turbulence, octaves, omega, lambda, frequency, phase, wave, exponent)");
}

TEST(BindingJson, PatternParameterOutOfRange) {
    json g = gradient_kd();
    g["direction"] = json::parse("[0, 0, 0]");
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/direction: expected a non-zero vector [x, y, z] of "
              "finite numbers, got [0, 0, 0]");
    g = gradient_kd();
    g["wave"] = "square";
    EXPECT_EQ(error_of(with("/materials/m/lambert/kd", g)),
              "t.json: /materials/m/lambert/kd/wave: expected one of \"ramp\", \"triangle\", "
              "\"sine\", \"scallop\", \"cubic\", \"poly\", got \"square\"");
}

TEST(BindingJson, BrickRefusesAFlatBrickNegativeMortarAndAWave) {
    const json brick = json::parse(R"({"pattern": "brick", "map": [[1, 1, 1], [0.6, 0.2, 0.1]]})");
    json b = brick;
    b["brick_size"] = json::parse("[8, 0, 4.5]");
    EXPECT_EQ(error_of(with("/materials/m/color", b)),
              "t.json: /materials/m/color/brick_size: expected a vector [x, y, z] of numbers > 0, "
              "got [8, 0, 4.5]");
    b = brick;
    b["mortar"] = -0.1;
    EXPECT_EQ(error_of(with("/materials/m/color", b)),
              "t.json: /materials/m/color/mortar: expected a number >= 0, got -0.1");
    // A list pattern has no wave: POV-Ray would blend its entries.
    b = brick;
    b["frequency"] = 2;
    EXPECT_EQ(error_of(with("/materials/m/color", b))
                  .rfind("t.json: /materials/m/color/frequency: unknown parameter", 0),
              0u);
}

TEST(BindingJson, ZeroScaleIsRefusedByTheReader) {
    EXPECT_EQ(error_of(with("/materials/m/color/transform/0/scale", json::parse("[1, 0, 1]"))),
              "t.json: /materials/m/color/transform/0/scale: expected non-zero scale factors, "
              "got [1,0,1]");
    EXPECT_EQ(error_of(with("/materials/m/color/transform/0/scale", 0)),
              "t.json: /materials/m/color/transform/0/scale: expected non-zero scale factors, "
              "got 0");
}

TEST(BindingJson, SingularMatrixIsRefused) {
    // POV-Ray's layout: rows are the images of x, y, z, then the translation. Column 1 is
    // zero, so every point lands on y = 2: the placement flattens space.
    const json m = json::parse("[2, 0, 0,  0, 0, 3,  0, 0, 4,  1, 2, 3]");
    EXPECT_EQ(error_of(with("/materials/m/color/transform", json::array({json{{"matrix", m}}}))),
              "t.json: /materials/m/color/transform: the transformation is singular (its "
              "determinant is 0): it flattens the object");
    // The same rule holds for an object's own placement.
    EXPECT_EQ(error_of(with("/objects/0/transform", json::array({json{{"matrix", m}}}))),
              "t.json: /objects/0/transform: the transformation is singular (its determinant "
              "is 0): it flattens the object");
}

TEST(BindingJson, MalformedTransformSteps) {
    EXPECT_EQ(
        error_of(with("/materials/m/color/transform/0", json::parse(R"({"shear": [1, 0, 0]})"))),
        "t.json: /materials/m/color/transform/0/shear: unknown step (expected translate, "
        "rotate, scale, matrix or warp)");
    EXPECT_EQ(error_of(with("/materials/m/color/transform/1",
                            json::parse(R"({"scale": 2, "rotate": [0, 1, 0]})"))),
              "t.json: /materials/m/color/transform/1: expected one key: translate, rotate, "
              "scale, matrix or warp");
    EXPECT_EQ(
        error_of(with("/materials/m/color/transform/0", json::parse(R"({"matrix": [1, 0, 0]})"))),
        "t.json: /materials/m/color/transform/0/matrix: expected 12 numbers (POV-Ray's "
        "matrix layout), got [1,0,0]");
    EXPECT_EQ(error_of(with("/materials/m/color/transform", json::parse(R"({"scale": 2})"))),
              "t.json: /materials/m/color/transform: expected an array of steps like "
              "{\"translate\": [x, y, z]}, got {\"scale\":2}");
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// Only a material's inputs are evaluated per hit: a pattern on a light's, a shape's or a
// fog's parameter is bad input (exit 2), never an internal error at render time.
TEST(BindingJson, OnlyMaterialInputsFollowPatterns) {
    const json p = json::parse(R"({"pattern": "checker", "map": [[1, 1, 1], [0, 0, 0]]})");
    json light = {{"type", "point"}, {"color", p}};
    EXPECT_EQ(error_of(with("/lights", json::array({light}))),
              "t.json: /lights/0/color: a light's parameters cannot follow a pattern (only a "
              "material's colour and its terms' numbers and colours can)");
    const json n = json::parse(R"({"pattern": "checker", "map": [1, 2]})");
    json sphere = {{"type", "sphere"}, {"material", "m"}, {"radius", n}};
    EXPECT_EQ(error_of(with("/objects/0", sphere)),
              "t.json: /objects/0/radius: a shape's parameters cannot follow a pattern (only a "
              "material's colour and its terms' numbers and colours can)");
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

// A map output float shading cannot carry is refused like a constant colour beyond 1e15.
TEST(BindingJson, MapOutputsStayWithinFloatsReach) {
    const json p = json::parse(R"({"pattern": "checker", "map": [[0, 0, 0], [1e300, 0, 0]]})");
    EXPECT_EQ(error_of(with("/materials/m/color", p)),
              "t.json: /materials/m/color/map/1: expected map outputs within +-1e15 (what float "
              "shading can carry), got 1e+300");
}

}  // namespace
}  // namespace specula
