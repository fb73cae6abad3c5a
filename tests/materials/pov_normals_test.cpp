// SPDX-License-Identifier: Apache-2.0
// POV-Ray's dedicated normals (bumps, dents, wrinkles, ripples, waves) and its slope_map, as
// pure functions: each perturbation against its formula worked independently on a noise of a
// made-up table (the arithmetic does not depend on the table's values; POV-Ray's own table and
// renders are the pov_*_normal validation cases'), which patterns have a normal of their own,
// the bumps plugin's value against bozo's, and the slope map's Hermite pieces at their ends.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <glm/common.hpp>

#include "materials/mapping/bump.h"
#include "materials/mapping/pattern.h"
#include "materials/mapping/pov_normals.h"
#include "materials/mapping/pov_waves.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"

namespace specula {
namespace {

// A table of POV-Ray's shape (values in [-1, 1]) from its own generator, not its values.
const PovNoiseTable& made_up_table() {
    static const PovNoiseTable t = [] {
        PovNoiseTable out{};
        PovRandom r{12345u};
        for (double& v : out)
            v = r.next() / 16383.5 - 1.0;
        return out;
    }();
    return t;
}

const std::vector<glm::dvec3>& points() {
    static const std::vector<glm::dvec3> p = {
        {0.3, 0.7, -1.2}, {2.5, -0.25, 0.125}, {-3.75, 1.5, 4.2}, {10.1, -7.3, 0.05}};
    return p;
}

TEST(PovNormals, BumpsAddsTheVectorNoiseTimesTheAmount) {
    const PovNoise noise(made_up_table());
    const glm::dvec3 n(0, 1, 0);
    for (const glm::dvec3& p : points()) {
        const glm::dvec3 d = noise.dnoise(p);
        EXPECT_EQ(pov_bumps_normal(noise, p, n, 0.75), n + 0.75 * d);
        EXPECT_EQ(pov_bumps_normal(noise, p, n, 0.0), n);
    }
}

TEST(PovNormals, DentsScalesTheVectorNoiseByTheCubeOfTheNoise) {
    const PovNoise noise(made_up_table());
    const glm::dvec3 n(0.6, 0, 0.8);
    for (int g : {1, 2, 3})
        for (const glm::dvec3& p : points()) {
            const double v = noise.noise(p, g);
            const glm::dvec3 want = n + (v * v * v * 1.5) * noise.dnoise(p);
            const glm::dvec3 got = pov_dents_normal(noise, g, p, n, 1.5);
            for (int c = 0; c < 3; ++c)
                EXPECT_DOUBLE_EQ(got[c], want[c]) << "generator " << g;
        }
}

TEST(PovNormals, WrinklesSumsTheAbsoluteVectorNoiseOfTenOctaves) {
    const PovNoise noise(made_up_table());
    const glm::dvec3 n(0, 0, 1);
    for (const glm::dvec3& p : points()) {
        glm::dvec3 sum(0.0);
        for (int i = 0; i < 10; ++i)
            sum += glm::abs(noise.dnoise(p * std::ldexp(1.0, i))) * std::ldexp(1.0, -i);
        const glm::dvec3 got = pov_wrinkles_normal(noise, p, n, 0.4);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(got[c], n[c] + 0.4 * sum[c], 1e-15);
            // Every octave pushes towards (1, 1, 1).
            EXPECT_GE(got[c], n[c]);
        }
    }
}

TEST(PovNormals, RipplesAndWavesTiltAlongTheRayFromEachSourceByItsSine) {
    // One source at the origin: the tilt is along p itself, by A sin(2 pi (|p| f + phase)).
    const std::vector<PovWaveSource> one = {{{0, 0, 0}, 0.5}};
    const glm::dvec3 n(0, 1, 0);
    for (const glm::dvec3& p : points()) {
        const double len = glm::length(p);
        const glm::dvec3 u = p / len;
        const glm::dvec3 r = pov_ripples_normal(one, p, 3.0, 0.25, n, 0.8);
        const glm::dvec3 w = pov_waves_normal(one, p, 3.0, 0.25, n, 0.8);
        const double sr = 0.8 * Wave::cycloidal(len * 3.0 + 0.25);
        const double sw = 0.8 / 0.5 * Wave::cycloidal(len * 3.0 * 0.5 + 0.25);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(r[c], n[c] + sr * u[c], 1e-14);
            EXPECT_NEAR(w[c], n[c] + sw * u[c], 1e-14);
        }
    }
    // Several sources share the amount: each adds its share over their number.
    const std::vector<PovWaveSource> two = {{{1, 0, 0}, 1.0}, {{0, 0, 1}, 1.0}};
    const glm::dvec3 p(0.2, 0.4, -0.3);
    glm::dvec3 want = n;
    for (const PovWaveSource& s : two) {
        const double len = glm::length(p - s.position);
        want += 0.5 * Wave::cycloidal(len * 2.0) * (p - s.position) / (len * 2.0);
    }
    const glm::dvec3 got = pov_ripples_normal(two, p, 2.0, 0.0, n, 0.5);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 1e-15);
    // At a source POV-Ray takes the distance as 1, and p - s is zero: no tilt.
    EXPECT_EQ(pov_ripples_normal(one, {0, 0, 0}, 3.0, 0.1, n, 1.0), n);
}

std::unique_ptr<Pattern> make(const std::string& name, std::map<std::string, ParamValue> params,
                              PovNoiseSource* noise) {
    const PatternPlugin& p = Registry::global().require<PatternPlugin>(name, "t");
    std::unique_ptr<Pattern> pat = p.create(validate_params(p.info().schema, params, "t: "));
    pat->prepare({nullptr, "t.json: /materials/m/normal", noise});
    return pat;
}

TEST(PovNormals, ExactlyTheFivePatternsHaveANormalOfTheirOwn) {
    FixedPovNoise noise(made_up_table());
    for (const char* name : {"bumps", "dents", "wrinkles", "ripples", "waves"})
        EXPECT_NE(make(name, {}, &noise)->pov_normal(), nullptr) << name;
    for (const char* name : {"granite", "crackle", "cells", "onion", "checker"})
        EXPECT_EQ(make(name, {}, &noise)->pov_normal(), nullptr) << name;
    EXPECT_EQ(make("noise", {{"noise", std::string("povray")}}, &noise)->pov_normal(), nullptr);
}

TEST(PovNormals, ThePluginsPerturbAtTheirWarpedPointInPovRaysAxes) {
    FixedPovNoise source(made_up_table());
    const PovNoise& noise = source.pov_noise();
    const glm::dvec3 n(0, 1, 0);
    const auto bumps = make("bumps", {}, &source);
    const auto dents = make("dents", {{"noise_generator", 1.0}}, &source);
    for (const glm::dvec3& q : points()) {
        // Specula's pattern space has z mirrored against POV-Ray's.
        const glm::dvec3 p(q.x, q.y, -q.z);
        EXPECT_EQ(bumps->pov_normal()->perturb(q, n, 0.5), pov_bumps_normal(noise, p, n, 0.5));
        EXPECT_EQ(dents->pov_normal()->perturb(q, n, 0.5), pov_dents_normal(noise, 1, p, n, 0.5));
    }
}

TEST(PovNormals, TheBumpsPatternsValueIsBozos) {
    FixedPovNoise noise(made_up_table());
    const std::map<std::string, ParamValue> turb = {{"turbulence", 0.4}, {"noise_generator", 3.0}};
    std::map<std::string, ParamValue> bozo = turb;
    bozo["noise"] = std::string("povray");
    const auto a = make("bumps", turb, &noise);
    const auto b = make("noise", bozo, &noise);
    for (const glm::dvec3& q : points())
        EXPECT_EQ(a->value(q, SurfaceInteraction{}), b->value(q, SurfaceInteraction{}));
}

TEST(PovSlopeMap, HermitePiecesMeetTheirEntriesHeightsAndSlopes) {
    const std::vector<SlopeEntry> m = {{0.0, 0.0, 1.0}, {0.5, 1.0, 0.0}, {1.0, 0.25, -2.0}};
    // At and beyond the entries, their heights.
    EXPECT_EQ(povray_slope_map_height(m, -0.3), 0.0);
    EXPECT_EQ(povray_slope_map_height(m, 0.0), 0.0);
    EXPECT_EQ(povray_slope_map_height(m, 0.5), 1.0);
    EXPECT_EQ(povray_slope_map_height(m, 1.0), 0.25);
    EXPECT_EQ(povray_slope_map_height(m, 7.0), 0.25);
    // Inside a piece: the cubic with the entries' slopes per unit of t at its ends.
    const double h = 1e-6;
    const auto slope_t = [&](double v, double width) {
        return (povray_slope_map_height(m, v + h) - povray_slope_map_height(m, v - h)) / (2 * h) *
               width;
    };
    EXPECT_NEAR(povray_slope_map_height(m, 1e-12), 0.0, 1e-11);
    EXPECT_NEAR(slope_t(0.0 + 2 * h, 0.5), 1.0, 1e-4);
    EXPECT_NEAR(slope_t(0.5 - 2 * h, 0.5), 0.0, 1e-4);
    EXPECT_NEAR(slope_t(1.0 - 2 * h, 0.5), -2.0, 1e-4);
    // The middle of the first piece: h0 + (s0 + (h1 - h0) * 3 - ...) by the closed form.
    const double t = 0.5;
    const double want = (2 * t * t * t - 3 * t * t + 1) * 0.0 + (t * t * t - 2 * t * t + t) * 1.0 +
                        (-2 * t * t * t + 3 * t * t) * 1.0 + (t * t * t - t * t) * 0.0;
    EXPECT_NEAR(povray_slope_map_height(m, 0.25), want, 1e-15);
}

TEST(PovSlopeMap, EqualValuesMakeASteps) {
    // POV-Ray's search: a value equal to an entry's takes the first such entry.
    const std::vector<SlopeEntry> m = {
        {0.0, 0.0, 0.0}, {0.3, 0.0, 0.0}, {0.3, 1.0, 0.0}, {1.0, 1.0, 0.0}};
    EXPECT_EQ(povray_slope_map_height(m, 0.3), 0.0);
    EXPECT_EQ(povray_slope_map_height(m, 0.2), 0.0);
    EXPECT_EQ(povray_slope_map_height(m, 0.31), 1.0);
}

}  // namespace
}  // namespace specula
