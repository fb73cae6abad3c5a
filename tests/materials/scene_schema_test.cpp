// SPDX-License-Identifier: Apache-2.0
// The scene's own keys (materials/model/scene_schema.h): declared once, checked by one path, so
// that a JSON scene and the C++ builder refuse the same value with the same words, and the
// schemas' defaults are the descriptions' defaults.
#include "materials/model/scene_schema.h"

#include <string>

#include <gtest/gtest.h>

#include "materials/mapping/bump.h"
#include "materials/params/builder.h"
#include "sceneio/scene_json.h"
#include "support/input_error.h"

namespace specula {
namespace {

using specula::testing::input_error;

// The message after its source ("t.json: " or the builder's "<scene>: ").
std::string after_source(const std::string& msg) {
    const std::size_t at = msg.find(": /");
    return at == std::string::npos ? msg : msg.substr(at + 2);
}

std::string json_error(const std::string& top, const std::string& camera,
                       const std::string& material) {
    return after_source(input_error([&] {
        load_scene_text(
            R"({"image": {"width": 64, "height": 48}, "camera": {"location": [0, 1, 5], )"
            R"("look_at": [0, 0, 0])" +
                camera + "}, " + top + R"("materials": {"m": {"lambert": {})" + material + "}}}",
            "t.json");
    }));
}

SceneBuilder basic(double angle = 45, double ior = 1) {
    SceneBuilder b;
    b.image(64, 48)
        .camera(looking_at({0, 1, 5}, {0, 0, 0}, angle))
        .material("m", Material::lambert().ior(ior));
    return b;
}

std::string builder_error(SceneBuilder b) {
    return after_source(input_error([&] { b.build(); }));
}

TEST(SceneSchema, JsonAndBuilderRefuseAlike) {
    EXPECT_EQ(json_error("", R"(, "angle": 180)", ""), builder_error(basic(180)));
    EXPECT_EQ(builder_error(basic(180)),
              "/camera/angle: expected a number in (0, 180) degrees, got 180");
    EXPECT_EQ(json_error("", "", R"(, "ior": 0)"), builder_error(basic(45, 0)));
    EXPECT_EQ(builder_error(basic(45, 0)),
              "/materials/m/ior: expected a number in [0.001, 1000], got 0");
    EXPECT_EQ(json_error(R"("max_trace_level": 0, )", "", ""),
              builder_error(basic().trace_limits(0, 0.1)));
    EXPECT_EQ(json_error(R"("adc_bailout": 1, )", "", ""),
              builder_error(basic().trace_limits(5, 1)));
    EXPECT_EQ(builder_error(basic().trace_limits(5, 1)),
              "/adc_bailout: expected a number in [0, 1), got 1");
    EXPECT_EQ(json_error(R"("background": [0, -1, 0], )", "", ""),
              builder_error(basic().background({0, -1, 0})));
}

TEST(SceneSchema, BumpKeysAreCheckedWhereverTheBumpComesFrom) {
    BumpRequest req;
    req.height.pattern = "gradient";
    req.step = 0;
    const std::string cxx =
        input_error([&] { resolve_bump(Registry::global(), req, "s: /materials/m/normal"); });
    EXPECT_EQ(cxx, "s: /materials/m/normal/step: expected a number in (0, 1e+06], got 0");
    EXPECT_EQ(json_error("", "", R"(, "normal": {"pattern": "gradient", "step": 0})"),
              after_source(cxx));
}

TEST(SceneSchema, DefaultsAreTheDescriptionsDefaults) {
    const Scene s;
    EXPECT_EQ(validate_params(camera_schema(), {}, "").values(),
              validate_params(camera_schema(), values_of(s.camera), "").values());
    EXPECT_EQ(validate_params(image_schema(), {}, "").values(),
              validate_params(image_schema(), image_values(s), "").values());
    EXPECT_EQ(validate_params(settings_schema(), {}, "").values(),
              validate_params(settings_schema(), settings_values(s), "").values());
    EXPECT_EQ(validate_params(material_schema(), {}, "").values(),
              validate_params(material_schema(), material_values(MaterialDesc{}), "").values());
    const BumpRequest bump;
    const ParamSet b = validate_params(bump_schema(), {}, "");
    EXPECT_EQ(b.number("bump_size"), bump.size);
    EXPECT_EQ(b.number("step"), bump.step);
    EXPECT_EQ(b.str("method"), to_string(bump.method));
}

TEST(SceneSchema, OptionalKeysStayAbsentAndRequiredOnesAreAsked) {
    const ParamSet camera = validate_params(camera_schema(), {}, "");
    EXPECT_FALSE(camera.has("right"));
    EXPECT_FALSE(camera_of(camera).up);
    EXPECT_TRUE(camera_of(validate_params(camera_schema(), {{"up", glm::dvec3(0, 2, 0)}}, ""))
                    .up.has_value());
    EXPECT_EQ(input_error([] { validate_params(environment_schema(), {}, "e: /environment/"); }),
              "e: /environment/type: missing (expected one of \"sphere\", \"cylinder\", "
              "\"cube\")");
}

TEST(SceneSchema, UnknownKeysOfAGroupListTheKnownOnes) {
    EXPECT_EQ(json_error("", R"(, "fov": 45)", ""),
              "/camera/fov: unknown key (expected one of: location, look_at, sky, angle, right, "
              "up)");
}

}  // namespace
}  // namespace specula
