// SPDX-License-Identifier: Apache-2.0
// POV-Ray's finish keywords on the built-in terms, against values worked by hand: brilliance,
// albedo, the backside diffuse coefficient and crand, and the local model's treatment of a
// light behind the surface.
#include <cfloat>
#include <cmath>
#include <map>
#include <memory>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include "materials/model/local_model.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/params.h"
#include "support/expect_rgb.h"

namespace specula {
namespace {

// A term and its record, the surface point pointed at that record.
struct Bound {
    ParamSet params;
    std::unique_ptr<ShadingTerm> term;
    SurfacePoint at(glm::vec3 N, glm::vec3 P = glm::vec3(0.0f)) const {
        SurfacePoint sp{};
        sp.P = P;
        sp.N = N;
        sp.V = N;
        sp.base = {0.9f, 0.6f, 0.3f};
        sp.inputs = params.record().data();
        return sp;
    }
};

Bound make(const std::string& name, const std::map<std::string, ParamValue>& given) {
    const TermPlugin* plugin = Registry::global().find<TermPlugin>(name);
    ParamSet p = validate_params(plugin->info().schema, given, "test: ");
    auto t = plugin->create(p);
    return {std::move(p), std::move(t)};
}

LightSample light(glm::vec3 L, std::uint32_t index = 0) {
    LightSample ls;
    ls.L = L;
    ls.distance = 10.0f;
    ls.Il = {1.0f, 0.5f, 2.0f};
    ls.light = index;
    return ls;
}

using testing::expect_rgb;

const glm::vec3 kUp(0, 0, 1);
const glm::vec3 kFront(0.6f, 0, 0.8f);  // N.L = 0.8, exact in float
const glm::vec3 kBack(0.6f, 0, -0.8f);  // N.L = -0.8
const glm::dvec3 kCIl(0.9, 0.3, 0.6);   // C * Il

TEST(FinishVocabulary, BrillianceIsThePowerOfTheCosine) {
    const Bound t = make("lambert", {{"kd", 0.5}, {"brilliance", 3.0}});
    // 0.5 * 0.8^3 = 0.256
    expect_rgb(t.term->direct(t.at(kUp), light(kFront)), 0.256 * kCIl, 8);
}

TEST(FinishVocabulary, DiffuseAlbedoScalesKdByHalfBrilliancePlusOne) {
    const Bound t = make("lambert", {{"kd", 0.5}, {"brilliance", 3.0}, {"albedo", true}});
    // 0.5 * (3 + 1) / 2 * 0.8^3 = 0.512
    expect_rgb(t.term->direct(t.at(kUp), light(kFront)), 0.512 * kCIl, 8);
    // At brilliance 1 the scale is 1: albedo changes nothing (POV-Ray's (1 + 1) / 2).
    const Bound one = make("lambert", {{"kd", 0.5}, {"albedo", true}});
    expect_rgb(one.term->direct(one.at(kUp), light(kFront)), 0.4 * kCIl, 4);
}

TEST(FinishVocabulary, HighlightAlbedoIsPovRaysNormalisation) {
    // Phong: ks (ns + 1) / 2. V = N = up and L = kFront give V.R = 0.8.
    const Bound p = make("phong", {{"ks", 0.25}, {"ns", 3.0}, {"albedo", true}});
    expect_rgb(p.term->direct(p.at(kUp), light(kFront)), 0.25 * 2 * 0.512 * glm::dvec3(1, 0.5, 2),
               8);
    // Blinn: ks (ns + 2) / (4 (2 - 2^(-ns/2))); ns = 2: 4 / (4 * 1.5) = 2/3.
    const Bound b = make("blinn_phong", {{"ks", 0.75}, {"ns", 2.0}, {"albedo", true}});
    const Bound plain = make("blinn_phong", {{"ks", 0.75}, {"ns", 2.0}});
    const glm::vec3 with = b.term->direct(b.at(kUp), light(kFront));
    const glm::vec3 without = plain.term->direct(plain.at(kUp), light(kFront));
    expect_rgb(with, glm::dvec3(without) * (2.0 / 3.0), 8);
}

TEST(FinishVocabulary, KdBackLightsFromBehindOnly) {
    const Bound t = make("lambert", {{"kd", 0.5}, {"kd_back", 0.25}});
    EXPECT_TRUE(t.term->lit_from_behind());
    // Behind: 0.25 * |-0.8| = 0.2; in front the usual 0.5 * 0.8.
    expect_rgb(t.term->direct_behind(t.at(kUp), light(kBack)), 0.2 * kCIl, 4);
    expect_rgb(t.term->direct(t.at(kUp), light(kFront)), 0.4 * kCIl, 4);
    // Without kd_back the term is not lit from behind at all.
    EXPECT_FALSE(make("lambert", {{"kd", 0.5}}).term->lit_from_behind());
}

TEST(FinishVocabulary, ALightBehindReachesOnlyTheTermsLitFromBehind) {
    std::vector<std::unique_ptr<ShadingTerm>> terms;
    const Bound lambert = make("lambert", {{"kd", 0.5}, {"kd_back", 0.25}});
    const Bound phong = make("phong", {{"ks", 1.0}, {"ns", 1.0}});
    // One record for the two terms: the lambert's inputs then the phong's.
    std::vector<float> record(lambert.params.record().begin(), lambert.params.record().end());
    ParamSet pp = phong.params;
    pp.set_base(int(record.size()));
    record.insert(record.end(), pp.record().begin(), pp.record().end());
    terms.push_back(Registry::global().find<TermPlugin>("lambert")->create(lambert.params));
    terms.push_back(Registry::global().find<TermPlugin>("phong")->create(pp));
    const CompiledMaterial m = CompiledMaterial::of_terms(std::move(terms));
    EXPECT_TRUE(m.lit_from_behind);
    const auto directional = Registry::global().find<LightPlugin>("directional");
    const auto sun = directional->create(validate_params(
        directional->info().schema, {{"direction", glm::dvec3(-0.6, 0, 0.8)}}, "test: "));
    const Light* lights[] = {sun.get()};
    SurfacePoint sp = lambert.at(kUp);
    sp.inputs = record.data();
    // The light shines along (-0.6, 0, 0.8): it comes from below the surface.
    const glm::vec3 got = shade_point(m, sp, std::span<const Light* const>(lights), glm::vec3(0));
    // Only 0.25 * 0.8 of diffuse; the Phong term, which V.R = 0.8 would light, adds nothing.
    expect_rgb(got, 0.2 * glm::dvec3(0.9, 0.6, 0.3), 4);
}

TEST(FinishVocabulary, CrandDarkensByAtMostCrandAndRepeats) {
    const Bound t = make("lambert", {{"kd", 0.5}, {"crand", 0.2}});
    double sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 P(float(i) * 0.37f, float(i % 97) * 1.3f, -float(i % 13));
        const glm::vec3 got = t.term->direct(t.at(kUp, P), light(kFront, std::uint32_t(i % 3)));
        // (0.4 - 0.2 u) C Il with u in [0, 1): between 0.2 and 0.4 times C Il.
        const double k = double(got.r) / 0.9;
        ASSERT_GT(k, 0.2 - 1e-6);
        ASSERT_LE(k, 0.4 + 1e-6);
        // The same point and light draw the same number.
        EXPECT_EQ(got, t.term->direct(t.at(kUp, P), light(kFront, std::uint32_t(i % 3))));
        sum += (0.4 - k) / 0.2;
    }
    // u's mean is 1/2 to within a few standard errors (1 / sqrt(12 n) = 0.002).
    EXPECT_NEAR(sum / n, 0.5, 0.01);
    // Another light draws another number at the same point.
    const glm::vec3 P(1.5f, 2.5f, 3.5f);
    EXPECT_NE(t.term->direct(t.at(kUp, P), light(kFront, 0)),
              t.term->direct(t.at(kUp, P), light(kFront, 1)));
}

TEST(FinishVocabulary, CrandNeedsADiffuseCoefficient) {
    // POV-Ray draws the grain inside its diffuse step, which a zero coefficient skips.
    const Bound t = make("lambert", {{"kd", 0.0}, {"crand", 0.5}});
    const glm::vec3 got = t.term->direct(t.at(kUp), light(kFront));
    EXPECT_EQ(got, glm::vec3(0.0f));
}

}  // namespace
}  // namespace specula
