// SPDX-License-Identifier: Apache-2.0
// Material libraries named by a scene (sceneio/scene_libraries.h): only the materials the scene
// uses are read, layers included, each from its own file; the scene's own definition comes
// first; and every way a library can be wrong is one message naming the file.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

class SceneLibraries : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("specula_libraries_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        write(
            "metals.json",
            R"({"materials": {"gold": {"color": [1, 0.8, 0.3]}, "steel": {"color": [0.6, 0.6, 0.6]},
                  "coat": {"color": [1, 1, 1], "transparent": {"transmit": 0.5}},
                  "coated_gold": {"layers": ["gold", "coat"]}}})");
        write("more.json", R"({"materials": {"gold": {"color": [0.9, 0.7, 0.2]}}})");
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }
    // A scene naming `libraries` whose one sphere uses `material`, with `own` materials.
    std::string scene(const std::string& libraries, const std::string& material,
                      const std::string& own = "{}") {
        return write("scene.json", R"({"libraries": )" + libraries + R"(, "materials": )" + own +
                                       R"(, "objects": [{"type": "sphere", "material": ")" +
                                       material + R"("}]})");
    }
    std::string error_of(const std::string& path) {
        try {
            (void)load_scene_file(path);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir;
};

TEST_F(SceneLibraries, OnlyWhatTheSceneUsesIsRead) {
    const Scene s = load_scene_file(scene(R"(["metals.json"])", "coated_gold"));
    std::vector<std::string> names;
    for (const MaterialDesc& m : s.materials)
        names.push_back(m.name);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"coat", "coated_gold", "gold"}));
}

TEST_F(SceneLibraries, TheScenesOwnMaterialComesFirst) {
    const Scene s = load_scene_file(
        scene(R"(["metals.json", "more.json"])", "gold", R"({"gold": {"color": [0, 0, 1]}})"));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(std::get<glm::dvec3>(s.materials[0].color).z, 1.0);
}

TEST_F(SceneLibraries, EveryWrongLibraryIsOneMessageNamingItsFile) {
    const std::string lib = (dir / "metals.json").string(), more = (dir / "more.json").string();
    const std::string s = scene(R"(["metals.json", "more.json"])", "gold");
    EXPECT_EQ(error_of(s), s + ": /libraries: material \"gold\" is in both " + lib + " and " +
                               more + "; the scene cannot tell which it means");
    // A material the scene does not use may be in both.
    EXPECT_EQ(error_of(scene(R"(["metals.json", "more.json"])", "steel")), "");
    EXPECT_EQ(
        error_of(scene(R"("metals.json")", "gold")),
        (dir / "scene.json").string() + ": /libraries: expected an array of library file names");
    EXPECT_EQ(error_of(scene(R"([3])", "gold")),
              (dir / "scene.json").string() +
                  ": /libraries/0: expected the name of a library file (a string)");
    const std::string missing = (dir / "none.json").string();
    EXPECT_NE(error_of(scene(R"(["none.json"])", "gold")).find(missing), std::string::npos);
    const std::string scene_like = write("scene_like.json", R"({"materials": {}, "objects": []})");
    EXPECT_EQ(error_of(scene(R"(["scene_like.json"])", "gold")),
              scene_like +
                  ": /objects: a material library holds \"materials\" (and a \"description\") "
                  "only");
    // A library's material is judged in its own file.
    const std::string bad = write("bad.json", R"({"materials": {"gold": {"colr": [1, 1, 1]}}})");
    const std::string e = error_of(scene(R"(["bad.json"])", "gold"));
    EXPECT_EQ(e.rfind(bad + ": /materials/gold/colr: unknown key", 0), 0u) << e;
}

}  // namespace
}  // namespace specula
