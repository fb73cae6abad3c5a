// SPDX-License-Identifier: Apache-2.0
// `specula import`: a POV-Ray library becomes a Specula material library that loads and
// renders; bad input is one message with file:line:column, exit code 2, and nothing written.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

class Import : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("specula_import_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
               std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    int run(const std::string& args) {
        const specula::testing::CmdRun r =
            specula::testing::run_shell(dir, std::string(SPECULA_CLI) + " " + args, "import");
        out = r.out;
        err = r.err;
        return r.code;
    }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }

    fs::path dir;
    std::string out, err;
};

TEST_F(Import, MetalsBecomeOneHundredAndFiveMaterialsThatRender) {
    if (!fs::exists("/usr/share/povray-3.7/include/metals.inc"))
        GTEST_SKIP() << "povray-includes not installed";
    const std::string lib = (dir / "metals.json").string();
    ASSERT_EQ(run("import /usr/share/povray-3.7/include/metals.inc -o " + lib), 0) << err;
    EXPECT_EQ(out, lib + ": 105 items as 105 Specula materials\n");
    const nlohmann::json j = nlohmann::json::parse(specula::testing::slurp(lib));
    ASSERT_TRUE(j["materials"].contains("T_Chrome_4D"));
    // metals.inc's own F_MetalA..E are finishes; T_Chrome_4D reads one with metallic highlights.
    EXPECT_TRUE(j["materials"]["T_Chrome_4D"].contains("mirror"));
    // One of them, rendered from a scene that names it.
    nlohmann::json scene = j;
    scene["image"] = {{"width", 16}, {"height", 12}};
    scene["camera"] = {{"location", {0, 0, 4}}, {"look_at", {0, 0, 0}}, {"angle", 40}};
    scene["lights"] = {{{"type", "point"}, {"position", {2, 3, 4}}}};
    scene["objects"] = {{{"type", "sphere"}, {"radius", 1}, {"material", "T_Chrome_4D"}}};
    const std::string s = write("scene.json", scene.dump());
    EXPECT_EQ(run("render " + s + " -o " + (dir / "o.exr").string()), 0) << err;
}

TEST_F(Import, ErrorsNameFileLineAndColumnAndWriteNothing) {
    const std::string lib = (dir / "out.json").string();
    const auto expect_error = [&](const std::string& text, const std::string& message) {
        const std::string f = write("bad.inc", text);
        EXPECT_EQ(run("import " + f + " -o " + lib), 2) << text;
        EXPECT_EQ(err, "specula: " + f + ":" + message + "\n") << text;
        EXPECT_FALSE(fs::exists(lib)) << text;
    };
    expect_error("#include \"missing.inc\"\n",
                 "1:1: cannot find the include file \"missing.inc\" (searched beside the "
                 "including file and in /usr/share/povray-3.7/include)");
    expect_error("#declare T = texture { pigment { Undefined } }\n",
                 "1:34: undefined identifier 'Undefined' (expected a colour)");
    expect_error("#declare F = finish { phong 0.5 phong_size }\n",
                 "1:44: expected an expression, got '}'");
    expect_error("#declare P = pigment { function { x } }\n",
                 "1:24: the pigment 'function' is not supported by import");
    expect_error("#declare P = pigment { image_map { png \"a.png\" } }\n",
                 "1:40: cannot find the image file \"a.png\" (searched beside the file that "
                 "names it and on the search path)");
    EXPECT_EQ(
        run("import " + write("ok.inc", "#declare A = 1;") + " -o " + (dir / "x.txt").string()), 2);
    EXPECT_NE(err.find("expected an output name ending in .json"), std::string::npos) << err;
}

TEST_F(Import, AScenesCameraLightsAndObjectsBecomeASceneThatRenders) {
    const std::string f =
        write("scene.pov",
              "camera { location <0, 1, -4> look_at 0 right x*image_width/"
              "image_height }\n"
              "light_source { <2, 4, -3> rgb 1 }\n"
              "sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } finish { phong 0.5 } }\n"
              "plane { y, -1 pigment { checker rgb 0, rgb 1 } }\n");
    const std::string s = (dir / "scene.json").string();
    ASSERT_EQ(run("import " + f + " --width 32 --height 16 -o " + s), 0) << err;
    EXPECT_EQ(out, s + ": a scene of 2 objects, 1 light and 2 materials\n");
    const nlohmann::json j = nlohmann::json::parse(specula::testing::slurp(s));
    EXPECT_EQ(j["image"]["width"], 32);
    EXPECT_EQ(j["camera"]["right"][0], 2.0);
    EXPECT_EQ(run("render " + s + " -o " + (dir / "o.exr").string()), 0) << err;
    // A mesh2 lands beside the scene as an OBJ the scene names.
    const std::string m = write("mesh.pov",
                                "camera { location <0, 0, -3> look_at 0 }\n"
                                "light_source { <0, 2, -3> rgb 1 }\n"
                                "mesh2 { vertex_vectors { 3, <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> }\n"
                                "  face_indices { 1, <0, 1, 2> } pigment { rgb 1 } }\n");
    const std::string ms = (dir / "tri.json").string();
    ASSERT_EQ(run("import " + m + " -o " + ms), 0) << err;
    EXPECT_TRUE(fs::is_regular_file(dir / "tri-mesh0.obj"));
    EXPECT_EQ(run("render " + ms + " -o " + (dir / "tri.exr").string()), 0) << err;
    // A scene has no material items to pick.
    EXPECT_EQ(run("import --material X " + f + " -o " + s), 2);
    EXPECT_NE(err.find("is a scene"), std::string::npos) << err;
    const std::string bad = write("bad.pov", "camera { location 0 }\ntorus { 1, 0.2 }\n");
    const std::string none = (dir / "none.json").string();
    EXPECT_EQ(run("import " + bad + " -o " + none), 2);
    EXPECT_EQ(err, "specula: " + bad + ":2:1: the scene item 'torus' is not supported by import\n");
    EXPECT_FALSE(fs::exists(none));
}

TEST_F(Import, SkipUnsupportedWritesTheRestAndListsWhatItSkipped) {
    const std::string f =
        write("two.inc",
              "#declare Good = texture { pigment { rgb <1, 0, 0> } finish { phong 0.5 } }\n"
              "#declare Bad = texture { finish { specular 0.5 roughness 0 } }\n");
    const std::string lib = (dir / "out.json").string();
    EXPECT_EQ(run("import " + f + " -o " + lib), 2);
    EXPECT_FALSE(fs::exists(lib));
    ASSERT_EQ(run("import --skip-unsupported " + f + " -o " + lib), 0) << err;
    EXPECT_EQ(out, lib + ": 1 item as 1 Specula material\nskipped Bad: " + f +
                       ":2:26: 'specular' with roughness 0 is not supported by import\n");
    ASSERT_EQ(run("import --material Good " + f + " -o " + lib), 0) << err;
    EXPECT_EQ(run("import --material Nope " + f + " -o " + lib), 2);
    EXPECT_EQ(err, "specula: --material Nope: no such material item in the files read\n");
}

}  // namespace
