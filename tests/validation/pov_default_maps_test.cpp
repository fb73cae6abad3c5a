// SPDX-License-Identifier: Apache-2.0
// POV-Ray's built-in colour maps as measured from POV-Ray: each map, looked up by Specula, gives
// the colour POV-Ray prints for the same pattern's pigment at values the measurement never
// read; the cache holds them across runs; an import without them refuses the pigment.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"
#include "materials/mapping/pattern.h"
#include "materials/params/format.h"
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
        for (int i = 0; i < 40; ++i) {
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
    EXPECT_TRUE(first("checker").empty());  // a list pattern: not measured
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
