// SPDX-License-Identifier: Apache-2.0
// POV-Ray's noise (materials/mapping/pov_noise.h) against the installed POV-Ray itself: the
// table measured from it (validation/pov_noise_table.h), then Noise for each generator,
// DNoise, Turbulence and DTurbulence at many points, each to 1e-12 of what POV-Ray prints.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "materials/params/format.h"
#include "validation/pov_noise_table.h"

namespace specula {
namespace {
namespace fs = std::filesystem;

// Points where noise is delicate as well as ordinary ones: cell edges from both sides, within
// POV-Ray's 1e-10 of an integer below it, large coordinates, negative ones.
std::vector<glm::dvec3> points(int n, double range) {
    std::mt19937_64 rng(20261224);
    std::uniform_real_distribution<double> u(-range, range);
    std::vector<glm::dvec3> out;
    const double nudges[] = {0, 1e-11, -1e-11, 1e-9, -1e-9, 0.5};
    for (int i = 0; i < n; ++i) {
        glm::dvec3 p(u(rng), u(rng), u(rng));
        if (i % 4 == 1)
            for (int a = 0; a < 3; ++a)
                p[a] = std::round(p[a]) + nudges[std::size_t(rng() % 6)];
        out.push_back(p);
    }
    return out;
}

// The turbulence value function: marble's value is frac(p_x + scale Turbulence(p)).
std::string turbulence_function(const std::string& name, double scale, const PovTurbulence& t,
                                int generator) {
    return "#declare " + name + " = function { pattern { marble frequency 0 ramp_wave turbulence " +
           format_number(scale) + " octaves " + std::to_string(t.octaves) + " omega " +
           format_number(t.omega) + " lambda " + format_number(t.lambda) + " noise_generator " +
           std::to_string(generator) + " } }";
}

class PovNoiseTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (PovrayRunner().version().empty()) return;
        dir = fs::temp_directory_path() / ("specula_pov_noise_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        ::setenv("SPECULA_CACHE_DIR", (dir / "cache").c_str(), 1);
        table = pov_noise_table(PovrayRunner());
    }
    static void TearDownTestSuite() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    void SetUp() override {
        if (PovrayRunner().version().empty()) GTEST_SKIP() << "povray not installed";
    }
    std::vector<double> ask(const std::vector<std::string>& prelude,
                            const std::vector<std::string>& expr) const {
        return povray_values(PovrayRunner(), prelude, expr, (dir / "work").string());
    }
    static inline fs::path dir;
    static inline PovNoiseTable table{};
};

TEST_F(PovNoiseTest, TheTableIsCachedAndReadBack) {
    EXPECT_TRUE(fs::exists(dir / "cache" / pov_noise_cache_name(PovrayRunner().version())));
    EXPECT_EQ(pov_noise_table(PovrayRunner()), table);
}

TEST_F(PovNoiseTest, NoiseMatchesPovRayForEveryGenerator) {
    const PovNoise noise(table);
    std::vector<glm::dvec3> ps = points(300, 30);
    for (const glm::dvec3& p : points(60, 5000))
        ps.push_back(p);
    std::vector<std::string> expr;
    for (int g = 1; g <= 3; ++g)
        for (const glm::dvec3& p : ps)
            expr.push_back("f_noise_generator(" + sdl_arguments(p) + ", " + std::to_string(g) +
                           ")");
    const std::vector<double> pov = ask({}, expr);
    double worst = 0;
    std::size_t i = 0;
    for (int g = 1; g <= 3; ++g)
        for (const glm::dvec3& p : ps) {
            const double d = std::abs(noise.noise(p, g) - pov[i++]);
            worst = std::max(worst, d);
            EXPECT_LE(d, 1e-12) << "generator " << g << " at (" << sdl_arguments(p) << ")";
        }
    std::printf("[pov-noise] noise, %zu points x 3 generators: max |native - POV-Ray| = %.3g\n",
                ps.size(), worst);
}

TEST_F(PovNoiseTest, DNoiseAndDTurbulenceMatchPovRay) {
    const PovNoise noise(table);
    const std::vector<glm::dvec3> ps = points(200, 20);
    // omega above 1 makes the sum large: a smaller scale keeps it within the unwrap.
    const PovTurbulence kinds[] = {{1, 0.5, 2.0}, {6, 0.5, 2.0}, {4, 1.7, 1.9}, {3, 0.3, 3.1}};
    std::vector<std::string> prelude, expr;
    for (std::size_t k = 0; k < std::size(kinds); ++k) {
        const double scale = kinds[k].omega > 1 ? 0.01 : 0.1;
        for (int c = 0; c < 3; ++c)
            prelude.push_back(dturbulence_function(
                "T" + std::to_string(k) + "_" + std::to_string(c), c, scale, kinds[k]));
        for (const glm::dvec3& p : ps)
            for (int c = 0; c < 3; ++c)
                expr.push_back("T" + std::to_string(k) + "_" + std::to_string(c) + "(" +
                               sdl_arguments(p) + ")");
    }
    const std::vector<double> pov = ask(prelude, expr);
    std::size_t i = 0;
    double worst = 0;
    for (std::size_t k = 0; k < std::size(kinds); ++k) {
        const double scale = kinds[k].omega > 1 ? 0.01 : 0.1;
        for (const glm::dvec3& p : ps) {
            const glm::dvec3 mine = noise.dturbulence(p, kinds[k]);
            for (int c = 0; c < 3; ++c) {
                const double theirs = dnoise_from(pov[i++], p[c], scale);
                // The printed value's own rounding at |p|, undone by the scale.
                const double tol = 1e-12 + 4 * std::abs(p[c]) * 2.2e-16 / scale;
                const double d = std::abs(mine[c] - theirs);
                worst = std::max(worst, d);
                EXPECT_LE(d, tol) << "octaves " << kinds[k].octaves << " omega " << kinds[k].omega
                                  << " component " << c << " at (" << sdl_arguments(p) << ")";
            }
        }
    }
    std::printf(
        "[pov-noise] DTurbulence, %zu points x %zu settings: max |native - POV-Ray| = "
        "%.3g\n",
        ps.size(), std::size(kinds), worst);
}

TEST_F(PovNoiseTest, TurbulenceMatchesPovRayForEveryGenerator) {
    const PovNoise noise(table);
    const std::vector<glm::dvec3> ps = points(150, 20);
    const PovTurbulence kinds[] = {{6, 0.5, 2.0}, {1, 0.5, 2.0}, {5, 1.4, 2.2}, {10, 0.7, 1.5}};
    std::vector<std::string> prelude, expr;
    for (std::size_t k = 0; k < std::size(kinds); ++k)
        for (int g = 1; g <= 3; ++g) {
            const std::string name = "U" + std::to_string(k) + "_" + std::to_string(g);
            prelude.push_back(
                turbulence_function(name, kinds[k].omega > 1 ? 0.01 : 0.1, kinds[k], g));
            for (const glm::dvec3& p : ps)
                expr.push_back(name + "(" + sdl_arguments(p) + ")");
        }
    const std::vector<double> pov = ask(prelude, expr);
    std::size_t i = 0;
    double worst = 0;
    for (std::size_t k = 0; k < std::size(kinds); ++k)
        for (int g = 1; g <= 3; ++g) {
            const double scale = kinds[k].omega > 1 ? 0.01 : 0.1;
            for (const glm::dvec3& p : ps) {
                const double theirs = dnoise_from(pov[i++], p.x, scale);
                const double d = std::abs(noise.turbulence(p, kinds[k], g) - theirs);
                worst = std::max(worst, d);
                EXPECT_LE(d, 1e-12 + 4 * std::abs(p.x) * 2.2e-16 / scale)
                    << "generator " << g << " octaves " << kinds[k].octaves << " at ("
                    << sdl_arguments(p) << ")";
            }
        }
    std::printf(
        "[pov-noise] Turbulence, %zu points x %zu settings x 3 generators: max |native - "
        "POV-Ray| = %.3g\n",
        ps.size(), std::size(kinds), worst);
}

}  // namespace
}  // namespace specula
