// SPDX-License-Identifier: Apache-2.0
// The procedural patterns' POV-Ray side: the noise functions are declared once per scene and
// only when used (translator/declarations.h), marble and wood without turbulence stay POV-Ray
// built-ins, and, evaluated independently by POV-Ray's own function VM, the emitted SDL gives
// the native values: the scene #declares the same functions the export writes and prints each
// one at sample points with #debug while POV-Ray parses it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "materials/mapping/noise.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "translator/declarations.h"
#include "translator/pov_impl.h"
#include "translator/povray_writer.h"
#include "translator/procedural_sdl.h"
#include "translator/sdl.h"
#include "validation/povray_runner.h"

namespace specula {
namespace {

std::size_t count(const std::string& s, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t p = s.find(part); p != std::string::npos; p = s.find(part, p + 1))
        ++n;
    return n;
}

Scene two_materials(const Material& a, const Material& b) {
    return SceneBuilder()
        .image(16, 12)
        .camera(looking_at({0, 1, 5}, {0, 0, 0}, 45))
        .point_light({5, 5, 5}, {1, 1, 1})
        .material("a", a)
        .material("b", b)
        .sphere({-1, 0, 0}, 1, "a")
        .sphere({1, 0, 0}, 1, "b")
        .build();
}

TEST(PovDeclarations, OncePerKeyInFirstOrderAndConflictsRefused) {
    PovDeclarations d;
    EXPECT_TRUE(d.empty());
    EXPECT_EQ(d.text(), "");
    d.require("b", "#declare B = 2;");
    d.require("a", "#declare A = 1;\n");
    d.require("b", "#declare B = 2;");
    EXPECT_EQ(d.text(), "#declare B = 2;\n#declare A = 1;\n");
    EXPECT_THROW(d.require("a", "#declare A = 3;"), std::logic_error);
}

TEST(ProceduralExport, NoiseDeclaredOnceBeforeTheMaterialsThatUseIt) {
    const std::string sdl = export_povray(two_materials(
        Material::lambert().color(bind("noise").color_map({{0, {0, 0, 0}}, {1, {1, 1, 1}}})),
        Material::lambert().color(
            bind("granite").color_map({{0, {1, 0, 0}}, {1, {0, 0, 1}}}).scale({2, 2, 2}))));
    EXPECT_EQ(count(sdl, "#declare specula_noise = function"), 1u);
    EXPECT_LT(sdl.find("#declare specula_noise ="), sdl.find("// Atmosphere"));
    EXPECT_LT(sdl.find("#declare specula_noise ="), sdl.find("#declare M_a"));
    EXPECT_NE(
        sdl.find(
            "function { max(0, min(1, specula_freq(0.5*specula_noise(x, y, z) + 0.5, 1, 0))) }"),
        std::string::npos);
}

TEST(ProceduralExport, MarbleAndWoodWithoutTurbulenceAreBuiltinsWithoutDeclarations) {
    const std::string sdl = export_povray(two_materials(
        Material::lambert().color(
            bind("marble").param("frequency", 2.0).color_map({{0, {0, 0, 0}}, {1, {1, 1, 1}}})),
        Material::lambert().color(bind("wood")
                                      .param("phase", 0.25)
                                      .param("wave", std::string("sine"))
                                      .color_map({{0, {1, 0, 0}}, {1, {0, 0, 1}}}))));
    EXPECT_NE(sdl.find("marble frequency 2 phase 0 triangle_wave"), std::string::npos);
    EXPECT_NE(sdl.find("wood frequency 1 phase 0.25 sine_wave"), std::string::npos);
    EXPECT_EQ(sdl.find("specula_"), std::string::npos);
    EXPECT_EQ(sdl.find("Declarations"), std::string::npos);
}

TEST(ProceduralExport, PatternOutsideAWholeSceneExportIsRefusedClearly) {
    const PovImpl* impl = find_pov_impl(Registry::global(), PluginKind::Pattern, "noise");
    ASSERT_NE(impl, nullptr);
    const PatternPlugin* plugin = Registry::global().find<PatternPlugin>("noise");
    const Scene s;
    const PovContext ctx{s, {}, "here"};
    EXPECT_THROW(impl->emit(plugin->info(), validate_params(plugin->info().schema, {}, ""), ctx),
                 std::logic_error);
}

// One pattern use to compare: its parameters, and the point set it is sampled at.
struct Case {
    std::string pattern;
    std::map<std::string, ParamValue> params;
};

const std::vector<Case>& cases() {
    static const std::vector<Case> c = {
        {"noise", {{"frequency", 0.0}}},
        {"noise", {{"turbulence", 0.8}, {"octaves", 4.0}, {"omega", 0.6}, {"lambda", 2.2}}},
        {"noise", {{"frequency", 3.0}, {"phase", 0.4}, {"wave", std::string("triangle")}}},
        {"noise", {{"frequency", 2.0}, {"wave", std::string("scallop")}}},
        {"marble", {{"turbulence", 1.3}}},
        {"marble", {{"turbulence", 0.5}, {"frequency", 0.5}, {"wave", std::string("sine")}}},
        {"wood", {{"turbulence", 0.1}, {"frequency", 4.0}}},
        {"wood", {{"turbulence", 0.3}, {"octaves", 3.0}, {"wave", std::string("cubic")}}},
        {"granite", {}},
        {"granite", {{"frequency", 1.5}, {"phase", 0.3}, {"wave", std::string("ramp")}}},
    };
    return c;
}

std::vector<glm::dvec3> sample_points() {
    std::vector<glm::dvec3> pts = {{0, 0, 0}, {0.5, 0.5, 0.5}, {-1, 2, -3}, {1e-12, -1e-12, 0}};
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-6, 6);
    for (int i = 0; i < 60; ++i)
        pts.emplace_back(u(rng), u(rng), u(rng));
    return pts;
}

// A POV-Ray scene that evaluates every case's exported function at every point (given in
// POV-Ray's axes, as the function pattern would see them) and prints "V <case> <point> <v>".
std::string evaluation_scene(const std::vector<glm::dvec3>& pts) {
    const Scene scene;
    PovDeclarations decls;
    const PovContext ctx{scene, {}, "test", &decls};
    std::string body;
    for (std::size_t c = 0; c < cases().size(); ++c) {
        const Case& k = cases()[c];
        const PatternPlugin* plugin = Registry::global().find<PatternPlugin>(k.pattern);
        const PovImpl* impl = find_pov_impl(Registry::global(), PluginKind::Pattern, k.pattern);
        const std::string text =
            impl->emit(plugin->info(), validate_params(plugin->info().schema, k.params, ""), ctx);
        // The template's comment lines are not emitted; what remains is "function { ... }".
        body += "#declare F" + std::to_string(c) + " = " + text + "\n";
        for (std::size_t i = 0; i < pts.size(); ++i) {
            std::ostringstream p;
            p.precision(17);
            p << pts[i].x << ", " << pts[i].y << ", " << -pts[i].z;
            body += "#debug concat(\"V " + std::to_string(c) + " " + std::to_string(i) +
                    " \", str(F" + std::to_string(c) + "(" + p.str() + "), 0, 18), \"\\n\")\n";
        }
    }
    return "#version 3.7;\n" + decls.text() + body +
           "camera { location <0, 0, -1> look_at <0, 0, 0> }\nbackground { rgb 0 }\n";
}

TEST(ProceduralExport, PovRayEvaluatesTheEmittedFunctionsToTheNativeValues) {
    const PovrayRunner runner;
    if (runner.binary().empty()) GTEST_SKIP() << "povray not installed";
    const std::vector<glm::dvec3> pts = sample_points();
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("specula-proc-" + std::to_string(::getpid()));
    const PovrayResult r = runner.render(evaluation_scene(pts), 1, 1, dir.string());
    ASSERT_TRUE(r.ok) << r.error;
    std::ifstream log(r.log_path);
    std::map<std::pair<int, int>, double> pov;
    for (std::string line; std::getline(log, line);) {
        std::istringstream in(line);
        std::string tag;
        int c = 0, i = 0;
        double v = 0;
        if (in >> tag >> c >> i >> v && tag == "V") pov[{c, i}] = v;
    }
    ASSERT_EQ(pov.size(), cases().size() * pts.size());
    const SurfaceInteraction si;
    double worst = 0;
    for (std::size_t c = 0; c < cases().size(); ++c) {
        const Case& k = cases()[c];
        const PatternPlugin* plugin = Registry::global().find<PatternPlugin>(k.pattern);
        const auto native =
            plugin->create(validate_params(plugin->info().schema, k.params, k.pattern + ": "));
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double want = native->value(pts[i], si);
            const double got = pov.at({int(c), int(i)});
            worst = std::max(worst, std::abs(want - got));
            // %.18f prints to 1e-18; beyond that only the last bits of the double may differ.
            EXPECT_NEAR(got, want, 1e-12) << k.pattern << " case " << c << " at point " << i;
        }
    }
    std::ostringstream w;
    w << worst;
    RecordProperty("worst_abs_difference", w.str());
    std::filesystem::remove_all(dir);
}

// Why the export clamps: a function pattern in a pigment wraps values above 1 with fmod(v, 1)
// and values below 0 by the frequency step (POV-Ray's function_pattern and Evaluate_TPat),
// where Specula's map lookup holds the end entries. A 5 x 2 render reads the colour_map
// [0 rgb 0] [1 rgb 1] at five values (one per pixel column), raw in the top row and through
// pov_function_pattern in the bottom one.
TEST(ProceduralExport, PovRayWrapsFunctionPatternValuesSoTheExportClamps) {
    const PovrayRunner runner;
    if (runner.binary().empty()) GTEST_SKIP() << "povray not installed";
    const double values[5] = {1.25, -0.25, 1.0, 2.0, 1.000005};
    // Pixel centres lie at x = -2..2 and y = +-0.5.
    std::string v = sdl_number(values[4]);
    for (int i = 3; i >= 0; --i)
        v = "select(x - (" + sdl_number(i - 1.5) + "), " + sdl_number(values[i]) + ", " + v + ")";
    // The export's body without its "function { " and " }", to sit beside the raw one.
    const std::string clamped = pov_function_pattern(v);
    ASSERT_EQ(clamped.rfind("function { ", 0), 0u);
    const std::string fn =
        "function { select(y, " + clamped.substr(11, clamped.size() - 13) + ", " + v + ") }";
    const std::string scene =
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
        "camera { orthographic location <0, 0, -1> look_at <0, 0, 0> right <5, 0, 0> "
        "up <0, 2, 0> }\n"
        "plane { z, 0 pigment { " +
        fn + " color_map { [0 rgb 0] [1 rgb 1] } } finish { ambient 1 diffuse 0 } }\n";
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("specula-wrap-" + std::to_string(::getpid()));
    const PovrayResult r = runner.render(scene, 5, 2, dir.string());
    ASSERT_TRUE(r.ok) << r.error;
    const double raw[5] = {0.25, 0.75, 1.0, 0.0, 5e-6};  // what POV-Ray makes of them
    const double held[5] = {1.0, 0.0, 1.0, 1.0, 1.0};    // Specula's lookup, and the export's
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(r.image.at(i, 0).r, raw[i], 1e-3) << values[i];  // half-float output
        EXPECT_NEAR(r.image.at(i, 1).r, held[i], 1e-3) << values[i];
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace specula
