// SPDX-License-Identifier: Apache-2.0
// POV-Ray's built-in colour maps as measured from POV-Ray: each map, looked up by Specula, gives
// the colour POV-Ray prints for the same pattern's pigment at values (a list pattern's: at
// points) the measurement never read; the cache holds them across runs; an import without them
// refuses the pigment.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "importer/pov_keywords.h"
#include "importer/pov_parser.h"
#include "importer/pov_scene_to_specula.h"
#include "importer/pov_to_specula.h"
#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/format.h"
#include "translator/conventions.h"
#include "validation/pov_default_maps.h"
#include "validation/pov_noise_table.h"

namespace specula {
namespace {
namespace fs = std::filesystem;

class PovDefaultMapsTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (PovrayRunner().version().empty()) return;
        dir = fs::temp_directory_path() / ("specula_pov_maps_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        ::setenv("SPECULA_CACHE_DIR", (dir / "cache").c_str(), 1);
        maps = measure_pov_default_maps(PovrayRunner(), (dir / "measure").string());
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    void SetUp() override {
        if (PovrayRunner().version().empty()) GTEST_SKIP() << "povray not installed";
    }
    static inline fs::path dir;
    static inline std::vector<std::vector<pov::MapEntry>> maps;
};

TEST_F(PovDefaultMapsTest, EachMapGivesPovRaysColoursBetweenTheMeasuredValues) {
    const std::vector<std::string>& patterns = pov_default_map_patterns();
    ASSERT_EQ(maps.size(), patterns.size());
    std::mt19937 rng(20261224);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::string> prelude, expr;
    std::vector<std::pair<std::size_t, double>> at;
    for (std::size_t p = 0; p < patterns.size(); ++p)
        for (int i = 0; i < (pov::list_entries(patterns[p]) > 0 ? 0 : 40); ++i) {
            const double v = double(float(u(rng)));
            const std::string n = std::to_string(at.size());
            prelude.push_back("#declare F" + n + " = function { pigment { " + patterns[p] +
                              " frequency 1e-30 phase " + format_number(v) + " ramp_wave } }");
            prelude.push_back("#declare C" + n + " = F" + n + "(0.3, 0.2, 0.1);");
            for (const char* c : {"red", "green", "blue"})
                expr.push_back("C" + n + "." + c);
            at.emplace_back(p, v);
        }
    const std::vector<double> got =
        povray_values(PovrayRunner(), prelude, expr, (dir / "check").string());
    for (std::size_t i = 0; i < at.size(); ++i) {
        const auto [p, v] = at[i];
        std::vector<MapEntry> m;
        for (const pov::MapEntry& e : maps[p])
            m.push_back({e.value, {e.colour[0], e.colour[1], e.colour[2]}});
        const glm::dvec3 mine = lookup(m, MapStyle::Blend, v);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(mine[c], got[3 * i + std::size_t(c)], 1e-6)
                << patterns[p] << " at " << format_number(v) << ", component " << c;
    }
}

TEST_F(PovDefaultMapsTest, TheMapsAreCachedAndReadBack) {
    const pov::DefaultMaps first = povray_default_maps();
    const std::vector<pov::MapEntry> wood = first("wood");
    ASSERT_FALSE(wood.empty());
    EXPECT_TRUE(fs::exists(dir / "cache" / pov_default_maps_cache_name(PovrayRunner().version())));
    const std::vector<pov::MapEntry> again = povray_default_maps()("wood");
    ASSERT_EQ(again.size(), wood.size());
    for (std::size_t i = 0; i < wood.size(); ++i) {
        EXPECT_EQ(again[i].value, wood[i].value);
        EXPECT_EQ(again[i].colour, wood[i].colour);
    }
    EXPECT_EQ(first("checker").size(), 2u);
    EXPECT_EQ(first("hexagon").size(), 3u);
    EXPECT_TRUE(first("gradient").empty());  // a grey ramp of its own: nothing to measure
}

// Each list pattern's colours, at random points the measurement never read, are the colour
// POV-Ray prints there: Specula's cell of the point picks the entry.
TEST_F(PovDefaultMapsTest, EachListColourIsPovRaysInsideSpeculasCells) {
    const std::vector<std::string>& patterns = pov_default_map_patterns();
    ASSERT_EQ(maps.size(), patterns.size());
    std::mt19937 rng(20261225);
    std::uniform_real_distribution<double> u(-3.0, 9.0);
    std::vector<std::string> prelude, expr;
    std::vector<std::pair<std::size_t, int>> at;  // pattern, Specula's cell
    for (std::size_t p = 0; p < patterns.size(); ++p) {
        if (pov::list_entries(patterns[p]) == 0) continue;
        const PatternPlugin* plugin = Registry::global().find<PatternPlugin>(patterns[p]);
        ASSERT_NE(plugin, nullptr) << patterns[p];
        const auto pattern = plugin->create(validate_params(plugin->info().schema, {}, ""));
        const auto cell = [&](const glm::dvec3& q) {
            return int(std::floor(pattern->value(from_pov(q), SurfaceInteraction{})));
        };
        for (int i = 0; i < 60;) {
            const glm::dvec3 q(u(rng), u(rng), u(rng));
            const int c = cell(q);
            bool inside = true;  // not within 1e-3 of an edge, where rounding may differ
            for (int a = 0; a < 3; ++a)
                for (const double d : {-1e-3, 1e-3}) {
                    glm::dvec3 r = q;
                    r[a] += d;
                    inside = inside && cell(r) == c;
                }
            if (!inside) continue;
            const std::string n = std::to_string(at.size());
            prelude.push_back("#declare F" + n + " = function { pigment { " + patterns[p] + " } }");
            prelude.push_back("#declare C" + n + " = F" + n + "(" + format_number(q.x) + ", " +
                              format_number(q.y) + ", " + format_number(q.z) + ");");
            for (const char* k : {"red", "green", "blue"})
                expr.push_back("C" + n + "." + k);
            at.emplace_back(p, c);
            ++i;
        }
    }
    const std::vector<double> got =
        povray_values(PovrayRunner(), prelude, expr, (dir / "check_list").string());
    for (std::size_t i = 0; i < at.size(); ++i) {
        const auto [p, c] = at[i];
        ASSERT_LT(std::size_t(c), maps[p].size()) << patterns[p];
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(maps[p][std::size_t(c)].colour[std::size_t(k)], got[3 * i + std::size_t(k)],
                        1e-6)
                << patterns[p] << " cell " << c << ", component " << k;
    }
}

// The suite's case of patterns naming no colours holds what import, with the colours measured
// from this POV-Ray, makes of its file now.
TEST_F(PovDefaultMapsTest, TheDefaultColoursCaseIsCurrent) {
    const fs::path dir =
        fs::path(SPECULA_SOURCE_DIR) / "validation" / "suite" / "import_default_colours";
    pov::ParseOptions o;
    if (const std::string inc = pov::povray_include_dir(); !inc.empty())
        o.include_path.push_back(inc);
    pov::Parser p(o);
    p.parse_file((dir / "import_default_colours.pov").string());
    pov::SceneImport si;
    si.default_maps = povray_default_maps();
    const nlohmann::json mine = pov::scene_to_specula(p.scene(), si);
    std::ifstream in(dir / "scene.json");
    EXPECT_EQ(mine, nlohmann::json::parse(in))
        << "re-run specula import on import_default_colours.pov";
}

TEST(PovDefaultMaps, APigmentWithoutItsMapNeedsTheMeasuredOne) {
    pov::Parser parser;
    parser.parse_text("#declare P = pigment { wood scale 0.1 }\n", "test.inc");
    const pov::Value& v = parser.globals().at("P");
    try {
        (void)pov::to_specula("P", v);
        FAIL() << "imported without a default map";
    } catch (const pov::SyntaxError& e) {
        EXPECT_NE(std::string(e.what()).find("default colour map of 'wood'"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("test.inc:1:"), std::string::npos) << e.what();
    }
    const pov::DefaultMaps two = [](const std::string&) {
        return std::vector<pov::MapEntry>{{0.25, {1, 0, 0, 0, 0}}, {0.75, {0, 0, 1, 0, 0}}};
    };
    const auto m = pov::to_specula("P", v, Registry::global(), two).at("P");
    EXPECT_EQ(m.at("color").at("map").dump(), "[[0.25,[1.0,0.0,0.0]],[0.75,[0.0,0.0,1.0]]]");
}

}  // namespace
}  // namespace specula
