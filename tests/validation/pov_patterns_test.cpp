// SPDX-License-Identifier: Apache-2.0
// The pattern plugins on POV-Ray's noise against POV-Ray's own patterns: each plugin's value at
// a few hundred points equals, to 1e-12, what POV-Ray prints for the same built-in pattern with
// the same keywords (a `function { pattern { ... } }` of it), so the images of the suite's
// pov_* cases agree for the right reason and not only to half precision. Also how a pattern
// that reads POV-Ray's noise fails without a source of it.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "materials/mapping/pattern.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "validation/pov_noise_table.h"

namespace specula {
namespace {
namespace fs = std::filesystem;

struct Case {
    std::string plugin;
    std::map<std::string, ParamValue> params;
    std::string pov;  // the same pattern in POV-Ray's keywords
    // The half-width of the cube the points fill: the patterns that fall to 0 beyond a unit
    // distance are read near the origin.
    double extent = 40;
};

const std::vector<Case>& cases() {
    using V = glm::dvec3;
    static const std::vector<Case> c = {
        {"noise", {{"noise", "povray"}}, "bozo"},
        {"noise", {{"noise", "povray"}, {"noise_generator", 1.0}}, "bozo noise_generator 1"},
        {"noise", {{"noise", "povray"}, {"noise_generator", 3.0}}, "bozo noise_generator 3"},
        {"noise",
         {{"noise", "povray"}, {"turbulence", V(0.5, 0.2, 0.8)}, {"octaves", 4.0}},
         "bozo turbulence <0.5, 0.2, 0.8> octaves 4"},
        {"granite", {{"noise", "povray"}}, "granite"},
        {"granite", {{"noise", "povray"}, {"noise_generator", 1.0}}, "granite noise_generator 1"},
        {"granite",
         {{"noise", "povray"}, {"noise_generator", 3.0}, {"turbulence", 0.3}},
         "granite noise_generator 3 turbulence 0.3"},
        {"marble",
         {{"noise", "povray"}, {"turbulence", 1.8}, {"wave", "ramp"}},
         "marble turbulence 1.8 ramp_wave"},
        {"marble",
         {{"noise", "povray"},
          {"turbulence", V(0.9, 0, 0)},
          {"octaves", 3.0},
          {"omega", 1.25},
          {"lambda", 2.5},
          {"noise_generator", 1.0}},
         "marble turbulence <0.9, 0, 0> octaves 3 omega 1.25 lambda 2.5 noise_generator 1"},
        {"wood", {{"noise", "povray"}, {"turbulence", 0.0425}}, "wood turbulence 0.0425"},
        {"wood",
         {{"noise", "povray"}, {"turbulence", V(0.3, 0.05, 0)}, {"wave", "sine"}},
         "wood turbulence <0.3, 0.05, 0> sine_wave"},
        {"gradient",
         {{"direction", V(0, 1, 0)}, {"turbulence", V(0.5, 0.1, 0.3)}, {"omega", 0.6}},
         "gradient y turbulence <0.5, 0.1, 0.3> omega 0.6"},
        // POV-Ray holds the frequency and phase in single precision.
        {"gradient",
         {{"direction", V(1, 0, 0)}, {"frequency", 1.7}, {"phase", 0.3}},
         "gradient x frequency 1.7 phase 0.3"},
        {"marble", {{"frequency", 0.7}, {"phase", 0.1}}, "marble frequency 0.7 phase 0.1"},
        {"wood",
         {{"noise", "povray"}, {"turbulence", 0.1}, {"frequency", 1.3}, {"phase", 0.7}},
         "wood turbulence 0.1 frequency 1.3 phase 0.7"},
        // The geometric patterns, each plain and with a turbulence warp and a wave.
        {"onion", {}, "onion"},
        {"onion",
         {{"turbulence", 0.4}, {"frequency", 2.0}, {"phase", 0.3}, {"wave", "sine"}},
         "onion turbulence 0.4 frequency 2 phase 0.3 sine_wave"},
        {"leopard", {}, "leopard"},
        {"leopard",
         {{"turbulence", V(0.3, 0.6, 0.2)},
          {"octaves", 3.0},
          {"frequency", -1.5},
          {"wave", "triangle"}},
         "leopard turbulence <0.3, 0.6, 0.2> octaves 3 frequency -1.5 triangle_wave"},
        {"spherical", {}, "spherical", 1.5},
        {"spherical",
         {{"turbulence", 0.25}, {"octaves", 2.0}, {"phase", 0.5}, {"wave", "sine"}},
         "spherical turbulence 0.25 octaves 2 phase 0.5 sine_wave",
         1.5},
        {"cylindrical", {}, "cylindrical", 1.5},
        {"cylindrical",
         {{"turbulence", 0.3}, {"frequency", 2.0}, {"wave", "triangle"}},
         "cylindrical turbulence 0.3 frequency 2 triangle_wave",
         1.5},
        {"planar", {}, "planar", 1.5},
        {"planar",
         {{"turbulence", V(0, 0.3, 0)}, {"omega", 0.7}, {"lambda", 2.5}, {"phase", 0.25}},
         "planar turbulence <0, 0.3, 0> omega 0.7 lambda 2.5 phase 0.25",
         1.5},
        {"boxed", {}, "boxed", 1.5},
        {"boxed",
         {{"turbulence", 0.2}, {"frequency", 0.5}, {"wave", "cubic"}},
         "boxed turbulence 0.2 frequency 0.5 cubic_wave",
         1.5},
        {"radial", {}, "radial"},
        {"radial", {}, "radial", 0.002},  // the band round the axis, where the value is 1/4
        {"radial",
         {{"turbulence", 0.5}, {"frequency", 3.0}, {"phase", 0.1}, {"wave", "scallop"}},
         "radial turbulence 0.5 frequency 3 phase 0.1 scallop_wave"},
        // The spirals add the turbulence inside as well as warping the point.
        {"spiral1", {{"arms", 5.0}}, "spiral1 5"},
        {"spiral1",
         {{"arms", 3.0},
          {"turbulence", 0.6},
          {"noise_generator", 1.0},
          {"frequency", 0.5},
          {"wave", "ramp"}},
         "spiral1 3 turbulence 0.6 noise_generator 1 frequency 0.5 ramp_wave"},
        {"spiral2", {{"arms", -4.0}}, "spiral2 -4", 3},
        {"spiral2",
         {{"arms", 5.0},
          {"turbulence", V(0.4, 0.2, 0.1)},
          {"omega", 1.3},
          {"noise_generator", 3.0},
          {"wave", "sine"}},
         "spiral2 5 turbulence <0.4, 0.2, 0.1> omega 1.3 noise_generator 3 sine_wave"},
        {"agate", {}, "agate"},
        {"agate",
         {{"agate_turb", 0.3},
          {"turbulence", 0.5},
          {"octaves", 4.0},
          {"noise_generator", 1.0},
          {"frequency", 2.0},
          {"wave", "triangle"}},
         "agate agate_turb 0.3 turbulence 0.5 octaves 4 noise_generator 1 frequency 2 "
         "triangle_wave"},
        {"agate",
         {{"noise_generator", 3.0}, {"lambda", 3.0}, {"omega", 0.65}},
         "agate noise_generator 3 lambda 3 omega 0.65"},
        // The list patterns: POV-Ray's function of them is the entry's index.
        {"hexagon", {}, "hexagon"},
        {"hexagon", {}, "hexagon", 3},
        {"hexagon", {{"turbulence", 0.4}}, "hexagon turbulence 0.4", 3},
        {"brick", {}, "brick"},
        {"brick",
         {{"brick_size", V(1, 0.4, 0.7)}, {"mortar", 0.05}, {"turbulence", 0.1}},
         "brick brick_size <1, 0.4, 0.7> mortar 0.05 turbulence 0.1",
         5},
        // POV-Ray's bumps and spotted are bozo's value: the noise plugin, unchanged, and bumps.
        {"noise", {{"noise", "povray"}}, "bumps"},
        {"bumps",
         {{"turbulence", 0.3}, {"noise_generator", 1.0}},
         "bumps turbulence 0.3 noise_generator 1"},
        {"noise", {{"noise", "povray"}, {"noise_generator", 1.0}}, "spotted noise_generator 1"},
        // Cell and noise-based patterns (materials/mapping/pov_crackle.h, pov_waves.h).
        {"crackle", {}, "crackle"},
        {"crackle", {{"metric", 1.0}}, "crackle metric 1"},
        {"crackle",
         {{"metric", 3.0}, {"form", V(1, 0, 0)}, {"offset", 0.2}},
         "crackle metric 3 form <1, 0, 0> offset 0.2"},
        {"crackle",
         {{"form", V(0.6, -0.3, 0.5)}, {"offset", 0.4}, {"wave", "sine"}, {"frequency", 1.5}},
         "crackle form <0.6, -0.3, 0.5> offset 0.4 sine_wave frequency 1.5"},
        {"crackle",
         {{"metric", 1.5}, {"form", V(-0.7, 0.9, 0.25)}, {"offset", 0.1}, {"phase", 0.3}},
         "crackle metric 1.5 form <-0.7, 0.9, 0.25> offset 0.1 phase 0.3"},
        {"crackle", {{"solid", true}}, "crackle solid"},
        {"crackle",
         {{"solid", true}, {"metric", 1.0}, {"noise_generator", 3.0}},
         "crackle solid metric 1 noise_generator 3"},
        {"crackle",
         {{"turbulence", V(0.3, 0.6, 0.2)}, {"octaves", 5.0}, {"omega", 0.75}, {"lambda", 2.5}},
         "crackle turbulence <0.3, 0.6, 0.2> octaves 5 omega 0.75 lambda 2.5"},
        {"crackle",
         {{"solid", true}, {"turbulence", 0.5}, {"noise_generator", 1.0}},
         "crackle solid turbulence 0.5 noise_generator 1"},
        {"cells", {}, "cells"},
        {"cells",
         {{"turbulence", 0.7}, {"wave", "triangle"}},
         "cells turbulence 0.7 triangle_wave"},
        {"wrinkles", {}, "wrinkles"},
        {"wrinkles", {{"noise_generator", 1.0}}, "wrinkles noise_generator 1"},
        {"wrinkles",
         {{"noise_generator", 3.0}, {"turbulence", 0.65}, {"omega", 0.7}},
         "wrinkles noise_generator 3 turbulence 0.65 omega 0.7"},
        {"dents", {}, "dents"},
        {"dents",
         {{"noise_generator", 1.0}, {"turbulence", V(0.2, 0.4, 0)}, {"frequency", 3.0}},
         "dents noise_generator 1 turbulence <0.2, 0.4, 0> frequency 3"},
        {"ripples", {}, "ripples"},
        {"ripples", {{"frequency", 2.5}, {"phase", 0.35}}, "ripples frequency 2.5 phase 0.35"},
        {"ripples",
         {{"frequency", -0.7}, {"turbulence", 0.4}, {"wave", "cubic"}},
         "ripples frequency -0.7 turbulence 0.4 cubic_wave"},
        {"waves", {}, "waves"},
        {"waves", {{"frequency", 3.0}, {"phase", 0.6}}, "waves frequency 3 phase 0.6"},
        {"waves",
         {{"frequency", 0.8}, {"turbulence", V(0.5, 0.1, 0.3)}, {"wave", "scallop"}},
         "waves frequency 0.8 turbulence <0.5, 0.1, 0.3> scallop_wave"},
    };
    return c;
}

std::unique_ptr<Pattern> make(const Case& c, PovNoiseSource* noise) {
    const PatternPlugin* p = Registry::global().find<PatternPlugin>(c.plugin);
    if (!p) throw std::logic_error("no pattern " + c.plugin);
    std::unique_ptr<Pattern> pat = p->create(validate_params(p->info().schema, c.params, "t: "));
    pat->prepare({nullptr, "t.json: /materials/m/color", noise});
    return pat;
}

class PovPatternsTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (PovrayRunner().version().empty()) return;
        dir = fs::temp_directory_path() / ("specula_pov_patterns_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        ::setenv("SPECULA_CACHE_DIR", (dir / "cache").c_str(), 1);
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    void SetUp() override {
        if (PovrayRunner().version().empty()) GTEST_SKIP() << "povray not installed";
    }
    static inline fs::path dir;
};

TEST_F(PovPatternsTest, EachPatternEqualsPovRaysOwnAtManyPoints) {
    PovrayNoiseSource noise;
    std::mt19937_64 rng(24122026);
    std::uniform_real_distribution<double> u(-40, 40);
    std::vector<glm::dvec3> points;
    for (int i = 0; i < 150; ++i)
        points.emplace_back(u(rng), u(rng), u(rng));
    std::vector<std::string> prelude, expr;
    for (std::size_t k = 0; k < cases().size(); ++k) {
        prelude.push_back("#declare F" + std::to_string(k) + " = function { pattern { " +
                          cases()[k].pov + " } }");
        for (const glm::dvec3& p : points)
            expr.push_back("F" + std::to_string(k) + "(" +
                           sdl_arguments(p * (cases()[k].extent / 40)) + ")");
    }
    const std::vector<double> pov =
        povray_values(PovrayRunner(), prelude, expr, (dir / "work").string());
    ASSERT_EQ(pov.size(), expr.size());
    std::size_t i = 0;
    for (const Case& c : cases()) {
        const std::unique_ptr<Pattern> pat = make(c, &noise);
        double worst = 0, lo = 1e300, hi = -1e300;
        for (glm::dvec3 p : points) {
            p *= c.extent / 40;
            // The plugins read Specula's axes: POV-Ray's point with z mirrored.
            const double v = pat->value({p.x, p.y, -p.z}, SurfaceInteraction{});
            worst = std::max(worst, std::abs(v - pov[i]));
            lo = std::min(lo, pov[i]);
            hi = std::max(hi, pov[i++]);
        }
        EXPECT_LT(worst, 1e-12) << c.pov;
        std::cout << "worst " << worst << ": " << c.pov << "\n";
        // A row whose values barely vary (a pattern clamped flat) could not tell a wrong
        // parameter from the right one.
        EXPECT_GT(hi - lo, 0.25) << c.pov;
    }
}

TEST_F(PovPatternsTest, TheCacheFileNamesThePovRayVersion) {
    EXPECT_EQ(pov_noise_cache_name("POV-Ray 3.7.0.10.unofficial"),
              "povray-3.7.0.10.unofficial-noise-table.txt");
    EXPECT_EQ(pov_noise_cache_name("POV-Ray 3.8.0-beta/2"), "povray-3.8.0-beta_2-noise-table.txt");
    EXPECT_EQ(pov_noise_cache_name("POV-Ray"), "povray-unknown-noise-table.txt");
}

TEST(PovPatterns, ARenderWithoutASourceNamesThePatternAndWhere) {
    try {
        make(cases()[4], nullptr);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("t.json: /materials/m/color: pattern 'granite' "
                                              "reads POV-Ray's noise, and this render was given "
                                              "no source of it",
                                              0),
                  0u)
            << e.what();
    }
}

TEST(PovPatterns, AMissingPovRayIsAToolErrorNamingThePattern) {
    PovrayOptions o;
    o.binary = "/nonexistent/povray";
    PovrayNoiseSource noise(o);
    try {
        make(cases()[0], &noise);
        FAIL() << "no error";
    } catch (const ToolError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.json: /materials/m/color: pattern 'noise' reads POV-Ray's noise: POV-Ray's "
                  "noise table is measured from POV-Ray, which was not found");
    }
}

TEST(PovPatterns, SpeculasOwnNoiseNeedsNoSource) {
    Case c{"granite", {{"turbulence", 0.4}}, ""};
    EXPECT_NO_THROW(make(c, nullptr));
    Case w{"wood", {{"noise", "povray"}}, ""};  // no turbulence: no noise read
    EXPECT_NO_THROW(make(w, nullptr));
}

}  // namespace
}  // namespace specula
