// SPDX-License-Identifier: Apache-2.0
// POV-Ray scenes into Specula scenes (importer/pov_scene_to_specula.h): the camera, lights,
// objects, unions and settings each as POV-Ray reads them, the texture-placement rule, the
// messages for what has no counterpart, and the suite's imported scenes still what import makes
// of their POV-Ray files.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "importer/pov_parser.h"
#include "importer/pov_scene_to_specula.h"
#include "materials/model/transform.h"

namespace specula::pov {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json scene_of(const std::string& text) {
    ParseOptions o;
    o.image_width = 400;
    o.image_height = 200;
    Parser p(o);
    p.parse_text(text, "s.pov");
    SceneImport si;
    si.width = 400;
    si.height = 200;
    return scene_to_specula(p.scene(), si);
}

std::string error_of(const std::string& text) {
    try {
        (void)scene_of(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(PovScene, TheCameraTakesPovRaysDefaultsAndItsMirroredAxes) {
    // No right, no angle: POV-Ray's right <1.33, 0, 0> and the angle direction and right span.
    const json c = scene_of("camera { location <1, 2, -3> }\n")["camera"];
    EXPECT_EQ(c["location"], json::array({1.0, 2.0, 3.0}));
    EXPECT_EQ(c["look_at"], json::array({1.0, 2.0, 2.0}));  // location + direction <0, 0, 1>
    EXPECT_EQ(c["right"], json::array({1.33, 0.0, 0.0}));
    EXPECT_NEAR(c["angle"].get<double>(), 2 * std::atan(1.33 / 2) * 180 / M_PI, 1e-12);
    const json d = scene_of(
        "camera { location 0 look_at z right x*image_width/image_height "
        "angle 40 translate <0, 1, 0> }\n")["camera"];
    EXPECT_EQ(d["right"], json::array({2.0, 0.0, 0.0}));
    EXPECT_EQ(d["angle"], 40.0);
    EXPECT_EQ(d["location"], json::array({0.0, 1.0, 0.0}));
    EXPECT_EQ(d["look_at"], json::array({0.0, 1.0, -1.0}));
}

TEST(PovScene, LightsReadTheirKeywordsInPovRaysOrder) {
    const json l = scene_of(
        "light_source { <1, 2, 3> rgb <1, 0.5, 0.25> radius 5 spotlight point_at 0 falloff 20 }\n"
        "light_source { <0, 10, 0>, 1 parallel point_at <0, 0, 1> shadowless }\n"
        "light_source { 0 rgb 1 area_light x, z, 3, 2 jitter fade_distance 2 fade_power 1 }\n"
        "light_source { 0 rgb 1 fade_distance 2 }\n")["lights"];
    ASSERT_EQ(l.size(), 4u);
    // A radius before `spotlight` is lost: the keyword sets the spot's defaults.
    EXPECT_EQ(l[0]["type"], "spot");
    EXPECT_EQ(l[0]["radius"], 30.0);
    EXPECT_EQ(l[0]["falloff"], 20.0);
    EXPECT_EQ(l[0]["position"], json::array({1.0, 2.0, -3.0}));
    EXPECT_EQ(l[0]["color"], json::array({1.0, 0.5, 0.25}));
    EXPECT_EQ(l[1]["type"], "directional");
    EXPECT_EQ(l[1]["direction"], json::array({0.0, -10.0, -1.0}));
    EXPECT_EQ(l[1]["shadows"], false);
    EXPECT_EQ(l[2]["type"], "area");
    EXPECT_EQ(l[2]["axis2"], json::array({0.0, 0.0, -1.0}));
    EXPECT_EQ(l[2]["samples1"], 3);
    EXPECT_EQ(l[2]["jitter"], true);
    EXPECT_EQ(l[2]["fade_power"], 1.0);
    EXPECT_FALSE(l[3].contains("fade_distance"));  // POV-Ray fades only with both set
}

TEST(PovScene, ATextureStaysWhereTheStepsBeforeItLeftIt) {
    const json s = scene_of(
        "sphere { 0, 1 translate <2, 0, 0> pigment { checker rgb 0, rgb 1 } }\n"
        "sphere { 0, 1 pigment { checker rgb 0, rgb 1 } translate <2, 0, 0> }\n");
    const json& m = s["materials"];
    ASSERT_EQ(s["objects"].size(), 2u);
    const std::string a = s["objects"][0]["material"], b = s["objects"][1]["material"];
    ASSERT_NE(a, b);
    // The first checker is placed back by the object's translation, the second moves with it.
    const json t = m[a]["color"]["transform"];
    ASSERT_EQ(t.size(), 1u);
    const std::vector<double> mat = t[0]["matrix"];
    EXPECT_EQ(mat[9], -2.0);
    EXPECT_FALSE(m[b]["color"].contains("transform"));
}

TEST(PovScene, UnionsFlattenWithTheirTextureForChildrenWithoutOne) {
    const json s = scene_of(
        "#declare Post = box { <-1, 0, -1>, <1, 2, 1> pigment { rgb <1, 0, 0> } }\n"
        "union { object { Post } sphere { <0, 3, 0>, 1 } pigment { rgb <0, 0, 1> }\n"
        "        rotate y*90 translate <0, 0, 5> }\n"
        "plane { y, -1 pigment { rgb <0, 0, 1> } }\n");
    const json& o = s["objects"];
    ASSERT_EQ(o.size(), 3u);
    EXPECT_EQ(o[0]["type"], "box");
    EXPECT_EQ(o[0]["min"], json::array({-1.0, 0.0, -1.0}));
    EXPECT_EQ(o[0]["transform"].size(), 2u);
    EXPECT_EQ(o[0]["transform"][1]["translate"], json::array({0.0, 0.0, -5.0}));
    EXPECT_EQ(s["materials"][o[0]["material"].get<std::string>()]["color"],
              json::array({1.0, 0.0, 0.0}));
    EXPECT_EQ(s["materials"][o[1]["material"].get<std::string>()]["color"],
              json::array({0.0, 0.0, 1.0}));
    // The same material twice is one material.
    EXPECT_EQ(o[2]["material"], o[1]["material"]);
    EXPECT_EQ(o[2]["normal"], json::array({0.0, 1.0, 0.0}));
    EXPECT_EQ(o[2]["offset"], -1.0);
}

TEST(PovScene, GlobalSettingsBackgroundFogAndTheSceneNoiseGenerator) {
    const json s = scene_of(
        "global_settings { assumed_gamma 1 ambient_light rgb 0.5 max_trace_level 9 "
        "adc_bailout 0.01 noise_generator 3 }\n"
        "background { rgb <0.1, 0.2, 0.3> }\n"
        "fog { fog_type 2 distance 5 fog_offset 1 fog_alt 0.5 rgbf <1, 1, 1, 0.3> }\n"
        "sphere { 0, 1 pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } } }\n");
    EXPECT_EQ(s["ambient_light"], json::array({0.5, 0.5, 0.5}));
    EXPECT_EQ(s["max_trace_level"], 9);
    EXPECT_EQ(s["adc_bailout"], 0.01);
    EXPECT_EQ(s["noise_generator"], 3);
    EXPECT_EQ(s["background"], json::array({0.1, 0.2, 0.3}));
    EXPECT_EQ(s["atmosphere"][0]["type"], "ground_fog");
    EXPECT_EQ(s["atmosphere"][0]["filter"], 0.3);
    // A pattern that names no generator takes the scene's, as in POV-Ray.
    const json& m = s["materials"][s["objects"][0]["material"].get<std::string>()];
    EXPECT_EQ(m["color"]["noise_generator"], 3.0);
}

TEST(PovScene, WhatSpeculaCannotExpressIsNamedWhereItStands) {
    EXPECT_EQ(error_of("cylinder { 0, y, 1 }\n"),
              "s.pov:1:1: the scene item 'cylinder' is not supported by import");
    EXPECT_EQ(error_of("global_settings { assumed_gamma 2.2 }\n"),
              "s.pov:1:19: assumed_gamma other than 1 is not supported by import (Specula "
              "shades in linear light, as POV-Ray does at 1)");
    EXPECT_EQ(error_of("camera { orthographic }\n"),
              "s.pov:1:10: the camera's 'orthographic' is not supported by import");
    EXPECT_EQ(error_of("light_source { 0 rgb 1 area_light x, z, 2, 2 adaptive 1 }\n"),
              "s.pov:1:46: the light's 'adaptive' is not supported by import");
    EXPECT_EQ(error_of("sphere { 0, 1 no_shadow }\n"),
              "s.pov:1:15: 'no_shadow' on an object is not supported by import");
    EXPECT_EQ(error_of("box { 0, <1, 0, 1> }\n"),
              "s.pov:1:1: a box with two corners level on an axis has no inside");
    EXPECT_EQ(error_of("#declare A = 1;\nobject { A }\n"),
              "s.pov:2:10: expected an object identifier, not a float, got 'A'");
}

TEST(PovScene, ImagesBecomeSpeculasImagePatternAndTheSkyItsEnvironment) {
    const fs::path dir =
        fs::temp_directory_path() / ("specula_pov_images_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "a.png") << "not read by import";
    const std::string f = (dir / "a.png").string();
    const json s = scene_of("sphere { 0, 1 pigment { uv_mapping image_map { png \"" + f +
                            "\" gamma srgb map_type 1 interpolate 2 once } scale 2 }\n"
                            "  normal { bump_map { png \"" +
                            f +
                            "\" gamma 1.0 interpolate 3 bump_size 3 } } }\n"
                            "sky_sphere { pigment { image_map { png \"" +
                            f + "\" map_type 2 } } rotate y*30 }\n");
    const json& m = s["materials"][s["objects"][0]["material"].get<std::string>()];
    EXPECT_EQ(m["color"]["pattern"], "image");
    EXPECT_EQ(m["color"]["file"], f);
    EXPECT_EQ(m["color"]["colorspace"], "sRGB");
    EXPECT_EQ(m["color"]["map_type"], "spherical");
    EXPECT_EQ(m["color"]["filter"], "bilinear");
    EXPECT_EQ(m["color"]["once"], true);
    EXPECT_EQ(m["color"]["mapping"], "uv");
    EXPECT_EQ(m["normal"]["colorspace"], "raw");  // a height is data
    EXPECT_EQ(m["normal"]["filter"], "bicubic");
    EXPECT_EQ(m["normal"]["bump_size"], 3.0);
    EXPECT_EQ(m["normal"]["method"], "povray");
    // The cylinder's layout undone, then the sky's steps.
    const json& env = s["environment"];
    EXPECT_EQ(env["type"], "cylinder");
    ASSERT_EQ(env["transform"].size(), 3u);
    EXPECT_EQ(env["transform"][1]["scale"], json::array({1.0, 0.5, 1.0}));
    EXPECT_EQ(env["transform"][2]["rotate"], json::array({0.0, -30.0, 0.0}));
    const std::string img = "sphere { 0, 1 pigment { image_map { png \"" + f + "\" ";
    EXPECT_NE(error_of(img + "gamma 2.2 } } }").find("an image gamma other than srgb or 1.0"),
              std::string::npos);
    EXPECT_NE(error_of(img + "map_type 5 } } }").find("map_type 5 is not supported"),
              std::string::npos);
    EXPECT_EQ(error_of("sphere { 0, 1 pigment { image_map { png \"nowhere.png\" } } }"),
              "s.pov:1:41: cannot find the image file \"nowhere.png\" (searched beside the "
              "file that names it and on the search path)");
    fs::remove_all(dir);
}

TEST(PovScene, AMesh2BecomesAnObjBesideTheScene) {
    Parser p;
    p.parse_text(
        "mesh2 { vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 2> }\n"
        "  normal_vectors { 1, <0, 0, -1> } uv_vectors { 2, <0, 0>, <1, 1> }\n"
        "  face_indices { 1, <0, 1, 2> } normal_indices { 1, <0, 0, 0> }\n"
        "  uv_indices { 1, <0, 1, 1> } pigment { rgb 1 } translate x }\n",
        "m.pov");
    std::vector<std::pair<std::string, std::string>> files;
    SceneImport si;
    si.mesh_base = "/out/room";
    si.files = &files;
    const json s = scene_to_specula(p.scene(), si);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].first, "/out/room-mesh0.obj");
    EXPECT_EQ(files[0].second,
              "# Imported from a POV-Ray mesh2 by specula import\n"
              "v 0 0 -0\nv 1 0 -0\nv 0 1 -2\nvt 0 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/2/1\n");
    const json& o = s["objects"][0];
    EXPECT_EQ(o["type"], "mesh");
    EXPECT_EQ(o["file"], "room-mesh0.obj");
    EXPECT_EQ(o["shading"], "phong");
    EXPECT_EQ(o["normals"], "file");
    EXPECT_EQ(o["transform"][0]["translate"], json::array({1.0, 0.0, 0.0}));
    const std::string tri = "mesh2 { vertex_vectors { 3, 0, x, y } ";
    EXPECT_EQ(error_of(tri + "face_indices { 1, <0, 1, 3> } }"),
              "s.pov:1:39: a mesh2's vertex index 3 is past its 3 entries");
    EXPECT_EQ(error_of(tri + "}"), "s.pov:1:39: a mesh2 needs face_indices");
    EXPECT_EQ(error_of("mesh2 { vertex_vectors { 1e8, 0 } }"),
              "s.pov:1:26: a vertex_vectors count must be a whole number in [0, 10^7]");
    EXPECT_EQ(error_of(tri + "texture_list { 1, texture { } } }"),
              "s.pov:1:39: a mesh2's texture_list (per-vertex textures) is not supported by "
              "import");
}

TEST(PovScene, PatternedTexturesBindWhatTheirTexturesDifferIn) {
    const json s = scene_of(
        "sphere { 0, 1 texture { checker\n"
        "  texture { pigment { rgb 1 } finish { phong 0.5 } }\n"
        "  texture { pigment { rgb <1, 0, 0> } }\n"
        "  scale 2 } }\n"
        "sphere { 0, 1 texture { gradient x texture_map {\n"
        "  [0 pigment { rgb 1 } finish { diffuse 0.2 }] [1 pigment { rgb 1 } finish { diffuse 0.8 "
        "}]\n"
        "  } } }\n");
    const json& a = s["materials"][s["objects"][0]["material"].get<std::string>()];
    EXPECT_EQ(a["color"]["pattern"], "checker");
    EXPECT_EQ(a["color"]["map"], json::parse("[[1.0, 1.0, 1.0], [1.0, 0.0, 0.0]]"));
    EXPECT_EQ(a["color"]["transform"][0]["scale"], json::array({2.0, 2.0, 2.0}));
    // The texture without a highlight has the same highlight at zero.
    EXPECT_EQ(a["phong"]["ks"]["map"], json::parse("[0.5, 0.0]"));
    EXPECT_EQ(a["phong"]["ns"], 40.0);
    EXPECT_EQ(a["lambert"]["kd"], 0.6);
    const json& b = s["materials"][s["objects"][1]["material"].get<std::string>()];
    EXPECT_EQ(b["lambert"]["kd"]["pattern"], "gradient");
    EXPECT_EQ(b["lambert"]["kd"]["map"], json::parse("[[0.0, 0.2], [1.0, 0.8]]"));
    EXPECT_EQ(b["color"], json::array({1.0, 1.0, 1.0}));
    // POV-Ray blends colours, Specula inputs: an exponent does not blend alike.
    EXPECT_NE(error_of("sphere { 0, 1 texture { gradient x texture_map {\n"
                       "  [0 finish { phong 1 phong_size 10 }] [1 finish { phong 1 phong_size "
                       "90 }] } } }\n")
                  .find("a texture_map whose textures differ in /phong/ns is not supported"),
              std::string::npos);
    EXPECT_EQ(error_of("sphere { 0, 1 texture { checker texture { } texture { } texture { } } "
                       "}\n"),
              "s.pov:1:57: expected no more than 2 textures after checker, got 'texture'");
    EXPECT_EQ(error_of("sphere { 0, 1 texture { checker } }\n"),
              "s.pov:1:25: a patterned texture needs its textures (a list or a texture_map)");
}

// The matrix of a material colour's "transform" steps in the scene s.
glm::dmat4 colour_matrix(const json& s) {
    const json t =
        s["materials"][s["objects"][0]["material"].get<std::string>()]["color"]["transform"];
    std::vector<TransformStep> steps;
    for (const json& j : t) {
        TransformStep st;
        if (j.contains("rotate")) {
            st.kind = TransformStep::Kind::Rotate;
            st.v = {j["rotate"][0], j["rotate"][1], j["rotate"][2]};
        } else if (j.contains("scale")) {
            st.kind = TransformStep::Kind::Scale;
            st.v = {j["scale"][0], j["scale"][1], j["scale"][2]};
        } else if (j.contains("translate")) {
            st.kind = TransformStep::Kind::Translate;
            st.v = {j["translate"][0], j["translate"][1], j["translate"][2]};
        } else {
            st.kind = TransformStep::Kind::Matrix;
            for (int i = 0; i < 12; ++i)
                st.m[std::size_t(i)] = j["matrix"][std::size_t(i)];
        }
        steps.push_back(st);
    }
    return Transform(steps).matrix();
}

void expect_identity(const glm::dmat4& m) {
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(m[i][k], i == k ? 1.0 : 0.0, 1e-12) << i << "," << k;
}

TEST(PovScene, ATransformBlockAndItsInverseUndoEachOther) {
    expect_identity(colour_matrix(scene_of(
        "sphere { 0, 1 pigment { checker rgb 0, rgb 1 rotate <10, 20, 30> scale <1, 2, 3> "
        "translate <1, 2, 3> matrix <1, 0.5, 0, 0, 1, 0, 0.25, 0, 1, 4, 5, 6>\n"
        "  transform { rotate <10, 20, 30> scale <1, 2, 3> translate <1, 2, 3>\n"
        "              matrix <1, 0.5, 0, 0, 1, 0, 0.25, 0, 1, 4, 5, 6> inverse } } }\n")));
    // A declared transform, named alone, inside a block with more steps, and inverted.
    const std::string declared =
        "#declare T = transform { rotate <10, 20, 30> scale <1, 2, 3> translate <1, 2, 3> }\n";
    expect_identity(colour_matrix(
        scene_of(declared + "sphere { 0, 1 pigment { checker rgb 0, rgb 1 transform T translate x\n"
                            "  transform { translate -x } transform { T inverse } } }\n")));
    const glm::dmat4 once = colour_matrix(
        scene_of(declared + "sphere { 0, 1 pigment { checker rgb 0, rgb 1 transform T } }\n"));
    const glm::dmat4 block = colour_matrix(
        scene_of(declared + "sphere { 0, 1 pigment { checker rgb 0, rgb 1 transform { T } } }\n"));
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(once[i][k], block[i][k]);
    EXPECT_NE(once[3][0], 0.0);
}

// Each suite case imported from a POV-Ray file holds what import makes of that file now.
TEST(PovScene, TheSuitesImportedScenesAreCurrent) {
    const fs::path suite = fs::path(SPECULA_TEST_DIR) / ".." / "validation" / "suite";
    int n = 0;
    for (const char* name :
         {"import_still_life", "import_lights_union_fog", "import_sun_ground_fog",
          "import_patterned_textures", "import_pigment_map", "import_normal_map", "import_average",
          "import_modified_texture", "import_waves"}) {
        const fs::path dir = suite / name;
        ParseOptions o;
        if (const std::string inc = povray_include_dir(); !inc.empty())
            o.include_path.push_back(inc);
        else
            GTEST_SKIP() << "povray-includes not installed";
        Parser p(o);
        p.parse_file((dir / (std::string(name) + ".pov")).string());
        const json mine = scene_to_specula(p.scene(), SceneImport{});
        std::ifstream in(dir / "scene.json");
        const json stored = json::parse(in);
        EXPECT_EQ(mine, stored) << name << ": re-run specula import on " << name << ".pov";
        ++n;
    }
    EXPECT_EQ(n, 9);
}

}  // namespace
}  // namespace specula::pov
