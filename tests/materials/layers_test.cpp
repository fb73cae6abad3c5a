// SPDX-License-Identifier: Apache-2.0
// Layered materials (materials/model/layers.h): the stack's order and flattening, and every
// refusal with its JSON path, from the C++ builder and from a JSON scene; their POV-Ray export.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/model/layers.h"
#include "materials/params/binding.h"
#include "materials/params/builder.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

Material plain(double kd) {
    return Material::none().color({0.5, 0.5, 0.5}).term("lambert", {{"kd", kd}});
}

SceneBuilder base() {
    SceneBuilder b;
    b.material("a", plain(0.1)).material("b", plain(0.2)).material("c", plain(0.3));
    return b;
}

std::string error_of(SceneBuilder b) {
    try {
        b.build();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Layers, TheStackIsTopFirstWithNestedStacksFlattened) {
    const Scene s = base()
                        .material("ab", Material::none().layers({"a", "b"}))
                        .material("abc", Material::none().layers({"ab", "c"}))
                        .sphere({0, 0, -5}, 1, "abc")
                        .build();
    EXPECT_EQ(layer_stack(s, s.find_material("abc")),
              (std::vector<int>{s.find_material("c"), s.find_material("b"), s.find_material("a")}));
    EXPECT_EQ(layer_stack(s, s.find_material("a")), std::vector<int>{s.find_material("a")});
}

TEST(Layers, RefusesWhatALayeredMaterialCannotBe) {
    EXPECT_EQ(error_of(base().material("x", Material::none().layers({"a", "nope"}))),
              "SceneBuilder: /materials/x/layers/1: refers to no material ('nope')");
    EXPECT_EQ(error_of(base()
                           .material("x", Material::none().layers({"a", "y"}))
                           .material("y", Material::none().layers({"x"}))),
              "SceneBuilder: /materials/x: material 'x' contains itself through its layers; "
              "expected a stack of materials without cycles");
    std::vector<std::string> nine(9, "a");
    EXPECT_EQ(error_of(base().material("x", Material::none().layers(nine))),
              "SceneBuilder: /materials/x/layers: 9 layers after nested layered materials are "
              "expanded; at most 8");
    EXPECT_NE(error_of(base().material("x", plain(0.5).layers({"a"})))
                  .find("/materials/x/layers: a layered material is shaded by its layers alone"),
              std::string::npos);
    EXPECT_NE(error_of(base()
                           .material("g", plain(0.5).ior(1.5))
                           .material("x", Material::none().layers({"a", "g"})))
                  .find("layer 'g' has an interior of its own"),
              std::string::npos);
}

TEST(Layers, JsonNamesTheLayersBottomFirst) {
    const std::string text = R"({
      "materials": {
        "a": {"color": [1, 0, 0], "lambert": {"kd": 0.5}},
        "b": {"color": [0, 0, 1], "lambert": {"kd": 0.5},
              "transparent": {"filter": 0.5, "transmit": 0}},
        "ab": {"layers": ["a", "b"], "ior": 1.2}
      },
      "objects": [{"type": "sphere", "center": [0, 0, -5], "radius": 1, "material": "ab"}]
    })";
    const Scene s = load_scene_text(text, "t.json");
    const MaterialDesc& ab = s.materials[std::size_t(s.find_material("ab"))];
    EXPECT_EQ(ab.layers, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(ab.ior, 1.2);
    try {
        load_scene_text(R"({"materials": {"ab": {"layers": []}}})", "t.json");
        ADD_FAILURE() << "empty layers accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/ab/layers: expected a non-empty array of material names, "
                  "bottom layer first");
    }
}

TEST(Layers, ExportIsPovRaysLayeredTextureAfterItsLayers) {
    const Scene s = base()
                        .material("ab", Material::none().layers({"a", "b"}))
                        .sphere({0, 0, -5}, 1, "ab")
                        .build();
    const std::string sdl = export_povray(s);
    const std::size_t layered = sdl.find("#declare M_ab = texture { M_a }\n  texture { M_b }");
    ASSERT_NE(layered, std::string::npos) << sdl;
    EXPECT_LT(sdl.find("#declare M_b ="), layered);
    EXPECT_NE(sdl.find("texture { M_ab }"), std::string::npos);
}

TEST(Layers, ExportRefusesALayerWithPatternedTermInputs) {
    // POV-Ray writes such a layer as a patterned texture, which it cannot layer.
    const Scene s =
        base()
            .material("p", Material::lambert().set("kd", bind("checker").values({0.2, 0.8})))
            .material("ap", Material::none().layers({"a", "p"}))
            .sphere({0, 0, -5}, 1, "ap")
            .build();
    try {
        export_povray(s);
        ADD_FAILURE() << "exported";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/ap/layers: layer 'p' has 'lambert' inputs "
                                             "that follow a pattern"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Layers, ExportWritesFilterAndTransmitOnTheColoursMapAsOneLayerablePigment) {
    // POV-Ray content writes a layer's transparency in its colour map (rgbt entries); import
    // binds transmit to the colour's pattern with the same values, and the export writes the
    // map back as one pigment, which POV-Ray layers.
    const auto grad = [] { return bind("gradient").param("direction", glm::dvec3(0, 1, 0)); };
    const Scene s =
        base()
            .material("t", Material::lambert()
                               .color(grad().color_map({{0, {1, 0, 0}}, {1, {0, 0, 1}}}))
                               .term("transparent")
                               .set("filter", 0.0)
                               .set("transmit", grad().value_map({{0, 0.0}, {1, 0.8}})))
            .material("at", Material::none().layers({"a", "t"}))
            .sphere({0, 0, -5}, 1, "at")
            .build();
    const std::string sdl = export_povray(s);
    EXPECT_NE(sdl.find("color_map { [0 rgb <1, 0, 0> filter 0 transmit 0] [1 rgb <0, 0, 1> "
                       "filter 0 transmit 0.8] }"),
              std::string::npos)
        << sdl;
    EXPECT_EQ(sdl.find("texture_map"), std::string::npos) << sdl;
    // Another pattern (here the same one placed elsewhere) is a patterned texture again.
    const Scene other =
        base()
            .material("t",
                      Material::lambert()
                          .color(grad().color_map({{0, {1, 0, 0}}, {1, {0, 0, 1}}}))
                          .term("transparent")
                          .set("filter", 0.0)
                          .set("transmit", grad().scale({2, 2, 2}).value_map({{0, 0.0}, {1, 0.8}})))
            .material("at", Material::none().layers({"a", "t"}))
            .sphere({0, 0, -5}, 1, "at")
            .build();
    EXPECT_THROW(export_povray(other), InputError);
}

}  // namespace
}  // namespace specula
