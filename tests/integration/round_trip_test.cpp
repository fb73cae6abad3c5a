// SPDX-License-Identifier: Apache-2.0
// Export, then import: every suite scene is written as POV-Ray SDL, read back by the importer
// and rendered natively beside the original. A scene import can read comes back as the same
// picture (to 1e-6 mean per channel, the SDL's numbers being the shortest that read back the
// same); the others stop at a construct import does not read, and the list below names each
// with that construct, so that the list stays exact as import grows.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "imaging/color.h"
#include "imaging/texture_cache.h"
#include "importer/pov_parser.h"
#include "importer/pov_scene_to_specula.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"
#include "validation/pov_bakes.h"
#include "validation/pov_noise_table.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

// The suite scenes import does not read back, with the construct it stops at.
const std::map<std::string, std::string>& not_round_tripped() {
    static const std::map<std::string, std::string> m = {
        {"bump_procedural", "undefined identifier"},  // Specula's own noise, as a function
        {"bump_uv", "undefined identifier"},
        {"proc_granite", "undefined identifier"},
        {"proc_marble", "undefined identifier"},
        {"proc_noise", "undefined identifier"},
        {"proc_showcase", "undefined identifier"},
        {"proc_transformed_object", "undefined identifier"},
        {"proc_turbulence", "undefined identifier"},
        {"proc_wood", "undefined identifier"},
        {"env_cube_cross", "'warp { cubic }'"},  // the cube cross's cell by a cubic warp
        {"env_glass", "'warp { cubic }'"},
        {"env_cube_faces", "undefined identifier 'cubic'"},  // six faces: the cubic pattern
        {"env_background_off", "'mesh'"},  // the map seen by mirrors only: an enclosing mesh
        {"env_filtered", "'mesh'"},
        {"env_classic", "'no_reflection'"},  // mirrors read the map at once
        {"mesh_facets", "'prism'"},
        {"mesh_far_from_origin", "texture_list"},  // Gouraud: per-vertex textures
        {"mesh_gouraud", "texture_list"},
    };
    return m;
}

// The scene at a quarter of its size (at least 8 x 6), with its aspect kept in `right`.
Scene smaller(Scene s) {
    if (!s.camera.right) s.camera.right = glm::dvec3(double(s.width) / s.height, 0, 0);
    s.width = std::max(8, s.width / 4);
    s.height = std::max(6, s.height / 4);
    return s;
}

TEST(RoundTrip, EverySuiteSceneImportReadsComesBackAsTheSamePicture) {
    if (pov::povray_include_dir().empty()) GTEST_SKIP() << "povray-includes not installed";
    TextureCache textures(ColorManager(SPECULA_DEFAULT_OCIO_CONFIG));
    PovrayNoiseSource noise;
    const fs::path work =
        fs::temp_directory_path() / ("specula_round_trip_" + std::to_string(::getpid()));
    int round_tripped = 0, listed = 0;
    double worst = 0;
    std::string worst_name = "none";
    for (const fs::directory_entry& e : fs::directory_iterator(SPECULA_SUITE_DIR)) {
        const std::string name = e.path().filename().string();
        if (!fs::exists(e.path() / "scene.json") || name.rfind("import_", 0) == 0) continue;
        const Scene original = load_scene_file((e.path() / "scene.json").string());
        // The text as `specula export` writes it, with the linear copies it bakes.
        const PovExport ex = export_povray_to(original, (work / name).string());
        fs::create_directories(work / name);
        write_pov_bakes(textures, ex.bakes);
        const std::string sdl = ex.text;
        const auto listed_it = not_round_tripped().find(name);
        nlohmann::json imported;
        std::vector<std::pair<std::string, std::string>> files;
        try {
            pov::ParseOptions po;
            po.include_path.push_back(pov::povray_include_dir());
            po.image_width = original.width;
            po.image_height = original.height;
            pov::Parser p(po);
            p.parse_text(sdl, name + ".pov");
            pov::SceneImport si;
            si.width = original.width;
            si.height = original.height;
            si.mesh_base = (work / name / name).string();
            si.files = &files;
            imported = pov::scene_to_specula(p.scene(), si);
        } catch (const InputError& err) {
            if (listed_it == not_round_tripped().end()) {
                ADD_FAILURE() << name << " does not import: " << err.what();
                continue;
            }
            EXPECT_NE(std::string(err.what()).find(listed_it->second), std::string::npos)
                << name << ": " << err.what();
            ++listed;
            continue;
        }
        EXPECT_TRUE(listed_it == not_round_tripped().end())
            << name << " imports now: take it off the list";
        for (const auto& [path, text] : files)
            std::ofstream(path) << text;
        const Scene back = load_scene_text(imported.dump(), (work / name / "back.json").string());
        RenderOptions opts;
        opts.textures = &textures;
        opts.pov_noise = &noise;
        const Image a = render(smaller(original), opts);
        const Image b = render(smaller(back), opts);
        ASSERT_EQ(a.rgb.size(), b.rgb.size()) << name;
        double sum = 0;
        for (std::size_t i = 0; i < a.rgb.size(); ++i)
            sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
        EXPECT_LE(sum / double(a.rgb.size()), 1e-6) << name << " comes back different";
        if (sum / double(a.rgb.size()) > worst) {
            worst = sum / double(a.rgb.size());
            worst_name = name;
        }
        ++round_tripped;
    }
    std::error_code ec;
    fs::remove_all(work, ec);
    EXPECT_EQ(listed, int(not_round_tripped().size()));
    std::printf(
        "round trip: %d suite scenes come back (the worst, %s, %.3g mean), %d listed "
        "as not read back\n",
        round_tripped, worst_name.c_str(), worst, listed);
}

}  // namespace
}  // namespace specula
