// SPDX-License-Identifier: Apache-2.0
// load_scene_text / load_scene_file: a full valid scene, and every error naming the file, the
// JSON pointer of the offending value and what was expected.
#include "sceneio/scene_json.h"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/error.h"
#include "support/load_error.h"

namespace specula {
namespace {

using json = nlohmann::json;

// A complete scene touching every section; the error tests each break one thing in it.
const char* const kScene = R"({
  "description": "every section once",
  "image": {"width": 64, "height": 48},
  "camera": {"location": [0, 1, 5], "look_at": [0, 0, 0], "sky": [0, 1, 0], "angle": 45},
  "ambient_light": [0.5, 0.5, 0.5],
  "background": [0.1, 0.2, 0.3],
  "lights": [
    {"type": "point", "position": [5, 5, 5], "color": [1, 0.9, 0.8]},
    {"type": "directional", "direction": [-1, -1, -1], "shadows": false}
  ],
  "materials": {
    "red": {"color": [0.8, 0.1, 0.1], "ambient": {"ka": 0.2}, "lambert": {},
            "phong": {"ks": 0.5, "ns": 40}},
    "floor": {"lambert": {"kd": 0.3}, "blinn_phong": {"ns": 10}}
  },
  "objects": [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "red"},
    {"type": "plane", "normal": [0, 2, 0], "offset": -2, "material": "floor"},
    {"type": "box", "min": [-1, -1, -1], "max": [1, 2, 3], "material": "red"}
  ]
})";

const auto& error_of = specula::testing::load_error;

// kScene with the value at JSON pointer `ptr` replaced (or added).
std::string with(const std::string& ptr, const json& value) {
    json j = json::parse(kScene);
    j[json::json_pointer(ptr)] = value;
    return j.dump();
}

// kScene without the value at `ptr`.
std::string without(const std::string& ptr) {
    json j = json::parse(kScene);
    const json::json_pointer p(ptr);
    j[p.parent_pointer()].erase(p.back());
    return j.dump();
}

bool starts_with(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}

TEST(LoadSceneText, FullValidScene) {
    const Scene s = load_scene_text(kScene, "t.json");
    EXPECT_EQ(s.source, "t.json");
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 48);
    EXPECT_EQ(s.camera.location, glm::dvec3(0, 1, 5));
    EXPECT_EQ(s.camera.look_at, glm::dvec3(0, 0, 0));
    EXPECT_EQ(s.camera.angle, 45);
    EXPECT_FALSE(s.camera.right.has_value());
    EXPECT_EQ(s.ambient_light, glm::dvec3(0.5));
    EXPECT_EQ(s.background, glm::dvec3(0.1, 0.2, 0.3));

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].type, "point");
    EXPECT_EQ(s.lights[0].params.vec("color"), glm::dvec3(1, 0.9, 0.8));
    EXPECT_TRUE(s.lights[0].params.flag("shadows"));  // default filled in
    EXPECT_EQ(s.lights[1].type, "directional");
    EXPECT_FALSE(s.lights[1].params.flag("shadows"));

    ASSERT_EQ(s.materials.size(), 2u);
    const int red = s.find_material("red"), floor = s.find_material("floor");
    ASSERT_GE(red, 0);
    ASSERT_GE(floor, 0);
    const MaterialDesc& r = s.materials[red];
    EXPECT_EQ(std::get<glm::dvec3>(r.color), glm::dvec3(0.8, 0.1, 0.1));
    ASSERT_EQ(r.terms.size(), 3u);
    for (const PluginUse& t : r.terms) {
        if (t.type == "ambient") {
            EXPECT_EQ(t.params.vec("ka"), glm::dvec3(0.2));  // one number: a grey
        } else if (t.type == "lambert") {
            EXPECT_EQ(t.params.number("kd"), 0.6);  // the schema default
        } else {
            EXPECT_EQ(t.type, "phong");
            EXPECT_EQ(t.params.number("ns"), 40);
        }
    }
    EXPECT_EQ(std::get<glm::dvec3>(s.materials[floor].color), glm::dvec3(1, 1, 1));  // default

    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[0].material, red);
    EXPECT_EQ(s.objects[1].material, floor);
    EXPECT_EQ(s.objects[0].shape.type, "sphere");
    EXPECT_EQ(s.objects[0].shape.params.number("radius"), 1);
    // The plane keeps its parameters as written (2y = -2, the plane y = -1).
    EXPECT_EQ(s.objects[1].shape.type, "plane");
    EXPECT_EQ(s.objects[1].shape.params.vec("normal"), glm::dvec3(0, 2, 0));
    EXPECT_EQ(s.objects[1].shape.params.number("offset"), -2);
    EXPECT_EQ(s.objects[2].shape.params.vec("max"), glm::dvec3(1, 2, 3));
}

TEST(LoadSceneText, EmptyObjectIsTheDefaultScene) {
    const Scene s = load_scene_text("{}", "t.json");
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 240);
    EXPECT_TRUE(s.objects.empty());
}

TEST(LoadSceneText, MalformedJsonGivesLineAndColumn) {
    // The stray comma is on line 2, column 12.
    const std::string msg = error_of("{\n  \"image\": ,\n}");
    EXPECT_TRUE(starts_with(msg, "t.json: line 2, column 12: malformed JSON: ")) << msg;
    // A comma is missing before "b" (line 3, columns 5-7). Like nlohmann's own message, the
    // position is the last character of the offending token: its closing quote, column 7.
    const std::string msg2 = error_of("{\n  \"a\": 1\n    \"b\": 2\n}");
    EXPECT_TRUE(starts_with(msg2, "t.json: line 3, column 7: malformed JSON: ")) << msg2;
    // nlohmann's own "[json.exception...] parse error at ..." prefix is not repeated.
    EXPECT_EQ(msg.find("json.exception"), std::string::npos) << msg;
}

TEST(LoadSceneText, UnknownTopLevelKey) {
    EXPECT_EQ(error_of(with("/camra", json::object())),
              "t.json: /camra: unknown key (expected one of: description, image, camera, "
              "ambient_light, background, environment, lights, materials, libraries, objects, "
              "atmosphere, max_trace_level, adc_bailout, irid_wavelength, noise_generator) (did "
              "you mean "
              "\"camera\"?)");
    // Nothing near: the list alone.
    EXPECT_EQ(error_of(with("/zzzzzz", 1)).find("did you mean"), std::string::npos);
}

TEST(LoadSceneText, UnknownKeyInCamera) {
    EXPECT_EQ(error_of(with("/camera/fov", 45)),
              "t.json: /camera/fov: unknown key (expected one of: location, look_at, sky, angle, "
              "right, up)");
}

TEST(LoadSceneText, UnknownTermPluginInAMaterial) {
    const std::string msg = error_of(with("/materials/red/phnog", json::object()));
    EXPECT_TRUE(
        starts_with(msg,
                    "t.json: /materials/red/phnog: unknown key: expected \"color\", "
                    "\"ior\", \"fade_distance\", \"fade_power\", \"fade_color\", \"caustics\", "
                    "\"dispersion\", \"dispersion_samples\", \"irid\", \"irid_thickness\", "
                    "\"irid_turbulence\", \"normal\", \"layers\" or a term plugin ("))
        << msg;
    EXPECT_NE(msg.find("phong"), std::string::npos) << msg;  // the known ones are listed
}

TEST(LoadSceneText, UnknownLightType) {
    const std::string msg = error_of(with("/lights/1/type", "laser"));
    EXPECT_TRUE(starts_with(msg, "t.json: /lights/1/type: unknown light plugin \"laser\" (known: "))
        << msg;
    EXPECT_NE(msg.find("directional"), std::string::npos) << msg;
}

TEST(LoadSceneText, ParameterOutOfRange) {
    EXPECT_EQ(error_of(with("/materials/red/phong/ns", -3)),
              "t.json: /materials/red/phong/ns: expected a number >= 0, got -3");
    EXPECT_EQ(error_of(with("/lights/0/color", {1, -1, 1})),
              "t.json: /lights/0/color: expected an RGB colour [r, g, b] of finite numbers >= 0, "
              "got [1, -1, 1]");
}

TEST(LoadSceneText, UnknownParameterOfATerm) {
    EXPECT_EQ(
        error_of(with("/materials/red/phong/nss", 3)),
        "t.json: /materials/red/phong/nss: unknown parameter (known: ks, ns, metallic, albedo) "
        "(did you mean \"ns\"?)");
    EXPECT_EQ(error_of(with("/lights/0/intensity", 3)),
              "t.json: /lights/0/intensity: unknown parameter (known: position, color, shadows, "
              "fade_distance, fade_power, atten_a0, atten_a1, atten_a2)");
}

TEST(LoadSceneText, ParameterOfTheWrongType) {
    EXPECT_EQ(
        error_of(with("/materials/red/phong/ks", "high")),
        "t.json: /materials/red/phong/ks: expected a number in [0, 1000] or a pattern object, got "
        "\"high\"");
    EXPECT_EQ(error_of(with("/lights/0/shadows", 1)),
              "t.json: /lights/0/shadows: expected true or false, got 1");
}

// 1e999 overflows a double. nlohmann reports that as json::out_of_range, not as a
// parse_error, and it must still reach the user as an InputError naming the file.
TEST(LoadSceneText, NumberTooLargeForADoubleIsAnInputError) {
    std::string text = kScene;
    text.replace(text.find("\"ns\": 40"), 8, "\"ns\": 1e999");
    try {
        load_scene_text(text, "t.json");
        ADD_FAILURE() << "1e999 was accepted";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(starts_with(msg, "t.json: ")) << msg;
        EXPECT_NE(msg.find("1e999"), std::string::npos) << msg;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected an InputError, got another exception: " << e.what();
    }
}

TEST(LoadSceneText, VectorOfTheWrongLength) {
    EXPECT_EQ(error_of(with("/camera/location", {0, 1})),
              "t.json: /camera/location: expected a vector [x, y, z] of finite numbers, got [0,1]");
    EXPECT_EQ(error_of(with("/objects/0/center", {0, 0, 0, 1})),
              "t.json: /objects/0/center: expected a vector [x, y, z] of finite numbers, got "
              "[0,0,0,1]");
    EXPECT_EQ(error_of(with("/lights/0/position", {5, 5})),
              "t.json: /lights/0/position: expected a vector [x, y, z] of finite numbers, got "
              "[5,5]");
}

// Shape parameters have schema defaults like every plugin's: a sphere's radius is 1.
TEST(LoadSceneText, MissingRadiusIsTheDefault) {
    const Scene s = load_scene_text(without("/objects/0/radius"), "t.json");
    EXPECT_EQ(s.objects[0].shape.params.number("radius"), 1);
}

TEST(LoadSceneText, BadShapes) {
    EXPECT_EQ(error_of(with("/objects/0/radius", 0)),
              "t.json: /objects/0/radius: expected a number > 0, got 0");
    EXPECT_EQ(error_of(with("/objects/1/normal", {0, 0, 0})),
              "t.json: /objects/1/normal: expected a non-zero vector [x, y, z] of finite numbers, "
              "got [0, 0, 0]");
    EXPECT_EQ(error_of(with("/objects/2/max", {1, -1, 3})),
              "t.json: /objects/2/max: expected max > min on every axis");
    EXPECT_EQ(error_of(with("/objects/0/type", "cone")),
              "t.json: /objects/0/type: unknown object type \"cone\" (known: " +
                  Registry::global().names(PluginKind::Shape) +
                  "); an external plugin's library must be in a directory of "
                  "SPECULA_PLUGIN_PATH (docs/plugins-external.md)");
    EXPECT_EQ(error_of(with("/objects/0/type", "spere")),
              "t.json: /objects/0/type: unknown object type \"spere\" (known: " +
                  Registry::global().names(PluginKind::Shape) + ") (did you mean \"sphere\"?)");
    EXPECT_EQ(
        error_of(with("/objects/0/height", 2)),
        "t.json: /objects/0/height: unknown key (expected type, material, transform, facets or a "
        "parameter of sphere: center, radius)");
}

TEST(LoadSceneText, UnknownMaterialReference) {
    EXPECT_EQ(error_of(with("/objects/2/material", "blue")),
              "t.json: /objects/2/material: unknown material \"blue\"");
}

TEST(LoadSceneText, BadMaterialColourAndName) {
    EXPECT_EQ(error_of(with("/materials/red/color", {-1, 0, 0})),
              "t.json: /materials/red/color: expected an RGB colour [r, g, b] of finite numbers >= "
              "0, got [-1, 0, 0]");
    const std::string msg = error_of(with("/materials/9lives", json::object()));
    EXPECT_TRUE(starts_with(msg, "t.json: /materials/9lives: invalid material name")) << msg;
}

TEST(LoadSceneText, ImageSize) {
    EXPECT_EQ(error_of(with("/image/width", 0)),
              "t.json: /image/width: expected an integer in [1, 16384], got 0");
    EXPECT_EQ(error_of(with("/image/height", 16385)),
              "t.json: /image/height: expected an integer in [1, 16384], got 16385");
    EXPECT_EQ(error_of(with("/image/width", 64.5)),
              "t.json: /image/width: expected an integer in [1, 16384], got 64.5");
}

TEST(LoadSceneText, CameraAngle180) {
    EXPECT_EQ(error_of(with("/camera/angle", 180)),
              "t.json: /camera/angle: expected a number in (0, 180) degrees, got 180");
    EXPECT_EQ(error_of(with("/camera/angle", 0)),
              "t.json: /camera/angle: expected a number in (0, 180) degrees, got 0");
}

TEST(LoadSceneText, CameraLookAtEqualsLocation) {
    EXPECT_EQ(error_of(with("/camera/look_at", {0, 1, 5})),
              "t.json: /camera/look_at: expected a point at least 1e-5 from location (POV-Ray "
              "refuses nearer ones), got 0 away");
}

TEST(LoadSceneText, CameraSkyParallelToTheView) {
    const std::string msg = error_of(with("/camera/sky", {0, -1, -5}));
    EXPECT_TRUE(starts_with(msg, "t.json: /camera/sky: ")) << msg;
}

// RFC 6901: inside a JSON pointer, '~' is written "~0" and '/' is written "~1", or the
// pointer names a different (nested) location than the key the user wrote.
TEST(LoadSceneText, PointersEscapeSlashAndTilde) {
    const std::string slash = error_of(with("/a~1b", 1));  // the key "a/b"
    EXPECT_TRUE(starts_with(slash, "t.json: /a~1b: unknown key")) << slash;
    const std::string tilde = error_of(with("/camera/x~0", 1));  // the key "x~"
    EXPECT_TRUE(starts_with(tilde, "t.json: /camera/x~0: unknown key")) << tilde;
}

TEST(LoadSceneFile, MissingFileNamesThePath) {
    const std::string path = ::testing::TempDir() + "specula_no_such_dir/scene.json";
    try {
        load_scene_file(path);
        ADD_FAILURE() << "a missing file loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ": cannot open scene file: No such file or directory");
    }
}

TEST(LoadSceneFile, ErrorsNameThePath) {
    const std::string path = ::testing::TempDir() + "specula_scene_json_test.json";
    {
        std::ofstream out(path, std::ios::binary);
        out << with("/materials/red/phong/ns", -3);
    }
    try {
        load_scene_file(path);
        ADD_FAILURE() << "an invalid file loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ": /materials/red/phong/ns: expected a number >= 0, got -3");
    }
    {
        std::ofstream out(path, std::ios::binary);
        out << kScene;
    }
    EXPECT_EQ(load_scene_file(path).source, path);
    std::remove(path.c_str());
}

}  // namespace
}  // namespace specula
