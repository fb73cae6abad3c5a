// SPDX-License-Identifier: Apache-2.0
// export_povray: the mapped keywords, determinism, a golden file, and the scenes it must refuse
// rather than translate wrongly.
#include "translator/povray_writer.h"

#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/params/builder.h"
#include "support/registry.h"
#include "translator/conventions.h"
#include "translator/sdl.h"

namespace specula {
namespace {

Scene basic_scene() {
    CameraDesc cam;
    cam.location = {0, 1, 5};
    cam.look_at = {0, 0, 0};
    cam.angle = 45;
    return SceneBuilder()
        .image(64, 48)
        .camera(cam)
        .ambient_light({1, 1, 1})
        .background({0.1, 0.2, 0.3})
        .point_light({5, 5, 5}, {1, 1, 1}, false)
        .directional_light({-1, -1, -1}, {0.5, 0.5, 0.5})
        .material("red", Material::phong().color({0.8, 0.1, 0.1}))
        .material("floor-tile", Material::blinn_phong().color({0.5, 0.5, 0.5}).ks(0.4))
        .sphere({0, 0, -1}, 1, "red")
        .plane({0, 1, 0}, -1, "floor-tile")
        .box({-2, -1, -3}, {-1, 0, -2}, "red")
        .build();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

// The `light_source { ... }` blocks, in order.
std::vector<std::string> light_blocks(const std::string& sdl) {
    std::vector<std::string> out;
    for (std::size_t p = sdl.find("light_source {"); p != std::string::npos;
         p = sdl.find("light_source {", p + 1))
        out.push_back(sdl.substr(p, sdl.find("\n}", p) - p));
    return out;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(ExportPovray, StartsWithACommentThenVersionAndGamma) {
    const std::string sdl = export_povray(basic_scene());
    ASSERT_EQ(sdl.rfind("//", 0), 0u);
    // #version must come before any SDL statement, or POV-Ray parses in legacy mode.
    for (const std::string& l : lines(sdl)) {
        if (l == "#version 3.7;") break;
        ASSERT_TRUE(l.empty() || l.rfind("//", 0) == 0) << "before #version: " << l;
    }
    EXPECT_TRUE(contains(sdl, "\n#version 3.7;\n"));
    EXPECT_TRUE(contains(sdl, "assumed_gamma 1.0"));
    EXPECT_TRUE(contains(sdl, "ambient_light rgb <1, 1, 1>"));
    EXPECT_TRUE(contains(sdl, "background { rgb <0.1, 0.2, 0.3> }"));
    EXPECT_EQ(sdl.back(), '\n');
}

TEST(ExportPovray, CameraIsMirroredInZ) {
    const std::string sdl = export_povray(basic_scene());
    EXPECT_TRUE(contains(sdl, "location <0, 1, -5>")) << sdl;
    EXPECT_TRUE(contains(sdl, "look_at <0, 0, 0>"));
    EXPECT_TRUE(contains(sdl, "right <1.3333333333333333, 0, 0>"));  // W/H, never POV's 1.33
    EXPECT_TRUE(contains(sdl, "angle 45"));
    // Objects are mirrored the same way.
    EXPECT_TRUE(contains(sdl, "sphere { <0, 0, 1>, 1 texture { M_red } }")) << sdl;
    // A box keeps a min and a max corner: the mirror swaps which z is lower.
    EXPECT_TRUE(contains(sdl, "box { <-2, -1, 2>, <-1, 0, 3> texture { M_red } }")) << sdl;
    EXPECT_TRUE(contains(sdl, "plane { <0, 1, 0>, -1 texture { M_floor_tile } }")) << sdl;
}

TEST(ExportPovray, TermsMapToFinishKeywords) {
    const std::string sdl = export_povray(basic_scene());
    EXPECT_TRUE(contains(sdl, "phong 0.5 phong_size 40")) << sdl;
    EXPECT_TRUE(contains(sdl, "specular 0.4 roughness 0.025")) << sdl;
    EXPECT_TRUE(contains(sdl, "ambient 0.1"));
    EXPECT_TRUE(contains(sdl, "diffuse 0.6"));
    EXPECT_TRUE(contains(sdl, "pigment { rgb <0.8, 0.1, 0.1> }"));
}

// Each finish keyword once: "ambient 0" and "diffuse 0" (POV-Ray's defaults switched off)
// only where no term sets the keyword, never followed by the real value.
TEST(ExportPovray, AFinishStatesAmbientAndDiffuseOnce) {
    const std::string sdl = export_povray(basic_scene());
    EXPECT_FALSE(contains(sdl, "ambient 0\n")) << sdl;
    EXPECT_FALSE(contains(sdl, "diffuse 0\n")) << sdl;
    const Scene glow = SceneBuilder()
                           .image(8, 6)
                           .camera(looking_at({0, 0, 5}, {0, 0, 0}, 45))
                           .material("glow", Material::none().term("ambient", {{"ka", 0.5}}))
                           .sphere({0, 0, 0}, 1, "glow")
                           .build();
    const std::string g = export_povray(glow);
    EXPECT_TRUE(contains(g, "finish {\n    diffuse 0\n    ambient 0.5\n  }")) << g;
    EXPECT_EQ(g.find("ambient 0\n"), std::string::npos) << g;
}

TEST(ExportPovray, LightsShadowlessAndParallel) {
    const Scene s = basic_scene();
    const std::vector<std::string> blocks = light_blocks(export_povray(s));
    ASSERT_EQ(blocks.size(), 2u);
    // The point light has shadows=false.
    EXPECT_TRUE(contains(blocks[0], "<5, 5, -5>")) << blocks[0];
    EXPECT_TRUE(contains(blocks[0], "shadowless")) << blocks[0];
    EXPECT_FALSE(contains(blocks[0], "parallel")) << blocks[0];
    // The directional light casts shadows, from a centre beyond the scene.
    EXPECT_TRUE(contains(blocks[1], "parallel")) << blocks[1];
    EXPECT_FALSE(contains(blocks[1], "shadowless")) << blocks[1];
    EXPECT_TRUE(contains(blocks[1], "color rgb <0.5, 0.5, 0.5>")) << blocks[1];
    const glm::dvec3 dir(-1, -1, -1);
    const glm::dvec3 center = parallel_light_center(finite_bounds(s), dir);
    EXPECT_TRUE(contains(blocks[1], "  " + sdl_vector(to_pov(center)) + "\n")) << blocks[1];
    EXPECT_TRUE(contains(blocks[1], "point_at " + sdl_vector(to_pov(center + glm::normalize(dir)))))
        << blocks[1];
}

TEST(ExportPovray, IsDeterministic) {
    const std::string a = export_povray(basic_scene());
    const std::string b = export_povray(basic_scene());
    EXPECT_EQ(a, b);
    const Scene s = basic_scene();
    EXPECT_EQ(export_povray(s), export_povray(s));
}

// Replaces the version in "// Exported by Specula <version> from ...", so that a release does
// not invalidate every golden file; everything else is compared byte for byte.
std::string without_version(std::string sdl) {
    const std::string head = "// Exported by Specula ";
    if (sdl.rfind(head, 0) == 0) {
        const std::size_t end = sdl.find(" from ", head.size());
        if (end != std::string::npos) sdl.replace(head.size(), end - head.size(), "<version>");
    }
    return sdl;
}

TEST(ExportPovray, MatchesTheGoldenFile) {
    const std::string golden_path = std::string(SPECULA_TEST_DIR) + "/translator/golden/basic.pov";
    std::ifstream in(golden_path, std::ios::binary);
    ASSERT_TRUE(in) << "cannot read " << golden_path;
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string want = ss.str();
    const std::string got = without_version(export_povray(basic_scene()));
    if (got == want) return;

    const std::string actual_path = ::testing::TempDir() + "basic.pov";
    std::ofstream(actual_path, std::ios::binary) << got;
    const std::vector<std::string> g = lines(got), w = lines(want);
    std::size_t i = 0;
    while (i < g.size() && i < w.size() && g[i] == w[i])
        ++i;
    ADD_FAILURE() << "export differs from the golden file, first at line " << i + 1 << ":\n"
                  << "  golden: " << (i < w.size() ? w[i] : "<end of file>") << "\n"
                  << "  actual: " << (i < g.size() ? g[i] : "<end of file>") << "\n"
                  << "See everything with:  diff -u " << golden_path << " " << actual_path
                  << "\nIf the change is intended, copy the actual file over the golden one.";
}

std::string input_error(const Scene& s) {
    try {
        export_povray(s);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "exported without error";
    return "";
}

TEST(ExportPovray, RefusesATermUsedTwice) {
    // One finish holds `phong` once: the second term would silently replace the first.
    const Scene s = SceneBuilder()
                        .material("twice", Material::none().term("phong").term("phong"))
                        .sphere({0, 0, -3}, 1, "twice")
                        .build();
    const std::string msg = input_error(s);
    EXPECT_TRUE(contains(msg, "material 'twice'")) << msg;
    EXPECT_TRUE(contains(msg, "phong")) << msg;
}

// A term without a POV-Ray implementation must stop the export, never vanish from it.
class GlowTerm final : public TermPlugin {
  public:
    const PluginInfo& info() const override {
        static const PluginInfo i{
            .kind = PluginKind::Term, .name = "glow", .summary = "test-only term"};
        return i;
    }
    std::unique_ptr<ShadingTerm> create(const ParamSet&) const override {
        return std::make_unique<ShadingTerm>();
    }
};

TEST(ExportPovray, RefusesATermWithoutAPovrayImplementation) {
    const Registry reg = testing::builtins_with({std::make_shared<GlowTerm>()});
    const Scene s = SceneBuilder(reg)
                        .material("lamp", Material::none().term("ambient").term("glow"))
                        .sphere({0, 0, -3}, 1, "lamp")
                        .build();
    try {
        export_povray(s, reg);
        ADD_FAILURE() << "exported without error";
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(contains(msg, "material 'lamp'")) << msg;
        EXPECT_TRUE(contains(msg, "'glow'")) << msg;
    }
}

// Names that differ only in '-' versus '_' map to one SDL identifier; the writer must still
// give every material its own #declare, in any order of definition.
TEST(ExportPovray, MaterialIdentifiersAreUnique) {
    const Scene s = SceneBuilder()
                        .material("a_b_2", Material::lambert().color({1, 0, 0}))
                        .material("a_b", Material::lambert().color({0, 1, 0}))
                        .material("a-b", Material::lambert().color({0, 0, 1}))
                        .sphere({0, 0, -3}, 1, "a_b_2")
                        .sphere({2, 0, -3}, 1, "a_b")
                        .sphere({-2, 0, -3}, 1, "a-b")
                        .build();
    const std::string sdl = export_povray(s);
    std::set<std::string> declared;
    for (const std::string& l : lines(sdl)) {
        if (l.rfind("#declare ", 0) != 0) continue;
        const std::string id = l.substr(9, l.find(' ', 9) - 9);
        EXPECT_TRUE(declared.insert(id).second) << "declared twice: " << id;
    }
    EXPECT_EQ(declared.size(), 3u);
}

}  // namespace
}  // namespace specula
