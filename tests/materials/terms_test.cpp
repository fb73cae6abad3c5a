// SPDX-License-Identifier: Apache-2.0
// The built-in terms and lights against values worked by hand from the formulas in their doc
// blocks, including every clamp and the shadowless-light rule.
#include <cfloat>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/params.h"
#include "support/expect_rgb.h"

namespace specula {
namespace {

// A term with its own record of inputs (materials/params/params.h): each call points the surface
// point at that record, as the renderer points it at the material's.
class BoundTerm {
  public:
    BoundTerm(ParamSet p, std::unique_ptr<ShadingTerm> t) : m_p(std::move(p)), m_t(std::move(t)) {}
    const BoundTerm* operator->() const { return this; }
    glm::vec3 ambient(SurfacePoint sp, const glm::vec3& Ia) const {
        return m_t->ambient(bind(sp), Ia);
    }
    glm::vec3 direct(SurfacePoint sp, const LightSample& ls) const {
        return m_t->direct(bind(sp), ls);
    }
    glm::vec3 reflectivity(SurfacePoint sp) const { return m_t->reflectivity(bind(sp)); }
    void prepare(SurfacePoint& sp) const { m_t->prepare(bind(sp)); }
    const ShadingTerm& term() const { return *m_t; }
    SurfacePoint bound(SurfacePoint sp) const { return bind(sp); }

  private:
    SurfacePoint& bind(SurfacePoint& sp) const {
        sp.inputs = m_p.record().data();
        return sp;
    }
    ParamSet m_p;
    std::unique_ptr<ShadingTerm> m_t;
};

BoundTerm make_term(const std::string& name, const std::map<std::string, ParamValue>& given) {
    const TermPlugin* plugin = Registry::global().find<TermPlugin>(name);
    if (!plugin) throw std::logic_error("no built-in term " + name);
    ParamSet p = validate_params(plugin->info().schema, given, "test: ");
    auto t = plugin->create(p);
    return BoundTerm(std::move(p), std::move(t));
}

std::unique_ptr<Light> make_light(const std::string& name,
                                  const std::map<std::string, ParamValue>& given) {
    const LightPlugin* plugin = Registry::global().find<LightPlugin>(name);
    if (!plugin) throw std::logic_error("no built-in light " + name);
    return plugin->create(validate_params(plugin->info().schema, given, "test: "));
}

SurfacePoint surface(glm::vec3 N, glm::vec3 V, glm::vec3 base = {0.9f, 0.6f, 0.3f}) {
    SurfacePoint sp{};
    sp.P = glm::vec3(0.0f);
    sp.N = N;
    sp.V = V;
    sp.base = base;
    return sp;
}

LightSample light(glm::vec3 L, glm::vec3 Il = {1.0f, 0.5f, 2.0f}, bool highlights = true) {
    LightSample ls;
    ls.L = L;
    ls.distance = 10.0f;
    ls.Il = Il;
    ls.highlights = highlights;
    return ls;
}

using testing::expect_rgb;

void expect_zero(const glm::vec3& got) {
    EXPECT_EQ(got.r, 0.0f);
    EXPECT_EQ(got.g, 0.0f);
    EXPECT_EQ(got.b, 0.0f);
}

// The 3-4-5 triangle keeps the products below exact in float: N.L = 0.8 for this pair.
const glm::vec3 kUp(0, 0, 1);
const glm::vec3 kL(0.6f, 0, 0.8f);

// c = 1 - 2^-10 is exact in float, so c^ns is the only rounding before ks and Il.
// ln c = -9.77040e-4, c^ns = exp(ns ln c):
//   ns=1: 0.9990234375   ns=10: exp(-0.00977040) = 0.990277179
//   ns=100: exp(-0.0977040) = 0.906917343   ns=1000: exp(-0.977040) = 0.376423798
constexpr float kC = 1.0f - 1.0f / 1024.0f;
const std::pair<double, double> kPowers[] = {{1, 0.9990234375},
                                             {10, 0.9902771787762996},
                                             {100, 0.9069173434910411},
                                             {1000, 0.37642379805672405}};

TEST(AmbientTerm, IsKaTimesIaTimesColour) {
    const auto t = make_term("ambient", {{"ka", 0.1}});
    // 0.1 * (1, 0.5, 2) * (0.9, 0.6, 0.3) = (0.09, 0.03, 0.06)
    expect_rgb(t->ambient(surface(kUp, kUp), {1.0f, 0.5f, 2.0f}), {0.09, 0.03, 0.06}, 4);
    // Ambient does not depend on any light.
    expect_zero(t->direct(surface(kUp, kUp), light(kL)));
}

TEST(AmbientTerm, DefaultKaIsPointOne) {
    const auto t = make_term("ambient", {});
    // 0.1 * 1 * (0.9, 0.6, 0.3)
    expect_rgb(t->ambient(surface(kUp, kUp), glm::vec3(1.0f)), {0.09, 0.06, 0.03}, 4);
}

TEST(LambertTerm, IsKdTimesIlTimesColourTimesNdotL) {
    const auto t = make_term("lambert", {{"kd", 0.7}});
    // N.L = 0.8; 0.7 * 0.8 * (0.9*1, 0.6*0.5, 0.3*2) = 0.56 * (0.9, 0.3, 0.6)
    //     = (0.504, 0.168, 0.336)
    expect_rgb(t->direct(surface(kUp, kUp), light(kL)), {0.504, 0.168, 0.336}, 4);
    expect_zero(t->ambient(surface(kUp, kUp), glm::vec3(1.0f)));
}

TEST(LambertTerm, ClampsWhenTheLightIsBehindTheSurface) {
    const auto t = make_term("lambert", {{"kd", 0.7}});
    // N.L = -0.8: max(N.L, 0) = 0, never a negative contribution.
    expect_zero(t->direct(surface(kUp, kUp), light({0.6f, 0, -0.8f})));
    // Grazing: N.L = 0.
    expect_zero(t->direct(surface(kUp, kUp), light({1, 0, 0})));
}

TEST(LambertTerm, ShadowlessLightsStillGiveDiffuse) {
    const auto t = make_term("lambert", {{"kd", 0.7}});
    expect_rgb(t->direct(surface(kUp, kUp), light(kL, {1.0f, 0.5f, 2.0f}, false)),
               {0.504, 0.168, 0.336}, 4);
}

TEST(PhongTerm, IsKsTimesIlTimesVdotRToTheNs) {
    const auto t = make_term("phong", {{"ks", 0.5}, {"ns", 10.0}});
    // R = 2 (N.L) N - L = 1.6 (0,0,1) - (0.6,0,0.8) = (-0.6, 0, 0.8); V = N gives V.R = 0.8.
    // 0.5 * 0.8^10 = 0.5 * 0.1073741824 = 0.0536870912; times Il = (1, 0.5, 2).
    // Not tinted by the colour C: the highlight is the light's colour.
    // V.R is exactly the float 0.8f, whose 10th power is 1.25 ulps from 0.8^10.
    expect_rgb(t->direct(surface(kUp, kUp), light(kL)), {0.0536870912, 0.0268435456, 0.1073741824},
               4);
    expect_zero(t->ambient(surface(kUp, kUp), glm::vec3(1.0f)));
}

TEST(PhongTerm, MirrorDirectionGivesKsTimesIl) {
    const auto t = make_term("phong", {{"ks", 0.5}, {"ns", 10.0}});
    // V = R = (-0.6, 0, 0.8): V.R = 0.36 + 0.64 = 1, so the result is 0.5 * Il.
    expect_rgb(t->direct(surface(kUp, {-0.6f, 0, 0.8f}), light(kL)), {0.5, 0.25, 1.0}, 2);
}

TEST(PhongTerm, ClampsWhenVdotRIsNegative) {
    // An even exponent makes a missing clamp visible: (-0.352)^2 > 0.
    const auto t = make_term("phong", {{"ks", 0.5}, {"ns", 2.0}});
    // V = (0.96, 0, 0.28) is unit; V.R = -0.576 + 0.224 = -0.352 < 0.
    expect_zero(t->direct(surface(kUp, {0.96f, 0, 0.28f}), light(kL)));
}

TEST(PhongTerm, ShadowlessLightGivesNoHighlight) {
    const auto t = make_term("phong", {{"ks", 0.5}, {"ns", 10.0}});
    expect_zero(t->direct(surface(kUp, {-0.6f, 0, 0.8f}), light(kL, {1, 1, 1}, false)));
}

TEST(PhongTerm, Exponents) {
    // N = L = (0,1,0) gives R = (0,1,0) exactly; V = (sqrt(1-c^2), c, 0) gives V.R = c.
    const glm::vec3 N(0, 1, 0);
    const glm::vec3 V(std::sqrt(1.0f - kC * kC), kC, 0);
    for (const auto& [ns, cn] : kPowers) {
        const auto t = make_term("phong", {{"ks", 0.5}, {"ns", ns}});
        SCOPED_TRACE("ns = " + std::to_string(ns));
        // 0.5 * c^ns * (1, 0.5, 2); powf within 1 ulp, then two products.
        expect_rgb(t->direct(surface(N, V), light(N)), {0.5 * cn, 0.25 * cn, cn}, 4);
    }
}

TEST(PhongTerm, ZeroExponentIsAFlatHighlightOnTheLitSide) {
    // ns = 0 is allowed for Phong (>= 0): c^0 = 1 wherever V.R > 0.
    const auto t = make_term("phong", {{"ks", 0.5}, {"ns", 0.0}});
    expect_rgb(t->direct(surface(kUp, kUp), light(kL)), {0.5, 0.25, 1.0}, 2);
}

TEST(BlinnPhongTerm, IsKsTimesIlTimesNdotHToTheNs) {
    const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", 10.0}});
    // L + V = (0.6,0,0.8) + (-0.6,0,0.8) = (0,0,1.6), |L+V| = 1.6, H = (0,0,1).
    // N = (0.6,0,0.8): N.H = 0.8; 0.5 * 0.8^10 = 0.0536870912; times Il = (1, 0.5, 2).
    // An unnormalised H would give N.(L+V) = 1.28 and a clamp to 1 instead.
    // N.H = (0.8 * 1.6) / 1.6 rounds twice; the exponent multiplies that by 10: 12 ulps.
    expect_rgb(t->direct(surface(kL, {-0.6f, 0, 0.8f}), light(kL)),
               {0.0536870912, 0.0268435456, 0.1073741824}, 12);
    expect_zero(t->ambient(surface(kUp, kUp), glm::vec3(1.0f)));
}

TEST(BlinnPhongTerm, OffAxisHalfway) {
    const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", 10.0}});
    // N = V = (0,0,1), L = (0.6,0,0.8): L + V = (0.6, 0, 1.8), |L+V| = sqrt(3.6),
    // N.H = 1.8 / sqrt(3.6) = sqrt(0.9), (N.H)^10 = 0.9^5 = 0.59049; times 0.5 = 0.295245.
    // N.H carries about one ulp from the square root and division; the exponent multiplies
    // it by 10.
    expect_rgb(t->direct(surface(kUp, kUp), light(kL)), {0.295245, 0.1476225, 0.59049}, 12);
}

TEST(BlinnPhongTerm, ClampsWhenNdotHIsNegative) {
    const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", 2.0}});
    // V = (0,0,-1): L + V = (0.6, 0, -0.2), N.H = -0.2 / 0.632 < 0. The even exponent would
    // turn an unclamped value positive (0.5 * 0.1 = 0.05).
    expect_zero(t->direct(surface(kUp, {0, 0, -1}), light(kL)));
}

TEST(BlinnPhongTerm, OppositeLightAndViewGiveZeroNotNaN) {
    const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", 2.0}});
    // L = -V: L + V = 0 and H is undefined; the term must not divide by zero.
    expect_zero(t->direct(surface(kUp, {0, 0, -1}), light(kUp)));
}

TEST(BlinnPhongTerm, ShadowlessLightGivesNoHighlight) {
    const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", 10.0}});
    expect_zero(t->direct(surface(kL, {-0.6f, 0, 0.8f}), light(kL, {1, 1, 1}, false)));
}

TEST(BlinnPhongTerm, Exponents) {
    // L = V = (0,0,1) gives H = (0,0,1) exactly; N = (sqrt(1-c^2), 0, c) gives N.H = c.
    const glm::vec3 N(std::sqrt(1.0f - kC * kC), 0, kC);
    for (const auto& [ns, cn] : kPowers) {
        const auto t = make_term("blinn_phong", {{"ks", 0.5}, {"ns", ns}});
        SCOPED_TRACE("ns = " + std::to_string(ns));
        expect_rgb(t->direct(surface(N, kUp), light(kUp)), {0.5 * cn, 0.25 * cn, cn}, 4);
    }
}

TEST(TermSchemas, MatchTheDocTables) {
    const Registry& reg = Registry::global();
    auto def = [&](const char* term, const char* param) {
        return std::get<double>(
            reg.find<TermPlugin>(term)->info().schema.find(param)->default_value);
    };
    EXPECT_EQ(std::get<glm::dvec3>(
                  reg.find<TermPlugin>("ambient")->info().schema.find("ka")->default_value),
              glm::dvec3(0.1));
    EXPECT_EQ(def("lambert", "kd"), 0.6);
    EXPECT_EQ(def("phong", "ks"), 0.5);
    EXPECT_EQ(def("phong", "ns"), 40);
    EXPECT_EQ(def("blinn_phong", "ks"), 0.5);
    EXPECT_EQ(def("blinn_phong", "ns"), 40);
    // Phong allows ns = 0; Blinn needs ns > 0 because POV-Ray's roughness is 1/ns.
    const ParamSchema& phong = reg.find<TermPlugin>("phong")->info().schema;
    const ParamSchema& blinn = reg.find<TermPlugin>("blinn_phong")->info().schema;
    EXPECT_NO_THROW(validate_params(phong, {{"ns", 0.0}}, "t: "));
    EXPECT_THROW(validate_params(blinn, {{"ns", 0.0}}, "t: "), std::runtime_error);
}

TEST(PointLight, DirectionDistanceAndColour) {
    const auto l =
        make_light("point", {{"position", glm::dvec3(1, 2, 3)}, {"color", glm::dvec3(0.5, 1, 2)}});
    LightSample ls;
    // From P = (4, 6, 3) the light is at (-3, -4, 0): distance 5, L = (-0.6, -0.8, 0).
    ASSERT_TRUE(l->illuminate({4, 6, 3}, ls));
    expect_rgb(ls.L, {-0.6, -0.8, 0}, 2);
    EXPECT_FLOAT_EQ(ls.distance, 5.0f);
    EXPECT_EQ(ls.Il, glm::vec3(0.5f, 1.0f, 2.0f));
    EXPECT_TRUE(ls.highlights);
    EXPECT_TRUE(l->casts_shadows());
    // No fall-off with distance: ten times farther, the same colour.
    ASSERT_TRUE(l->illuminate({31, 42, 3}, ls));
    EXPECT_FLOAT_EQ(ls.distance, 50.0f);
    EXPECT_EQ(ls.Il, glm::vec3(0.5f, 1.0f, 2.0f));
}

TEST(PointLight, AtTheLightItselfThereIsNoDirection) {
    const auto l = make_light("point", {{"position", glm::dvec3(1, 2, 3)}});
    LightSample ls;
    EXPECT_FALSE(l->illuminate({1, 2, 3}, ls));
}

TEST(PointLight, ShadowlessGivesNoHighlightsAndNoShadows) {
    const auto l = make_light("point", {{"position", glm::dvec3(0, 5, 0)}, {"shadows", false}});
    LightSample ls;
    ASSERT_TRUE(l->illuminate({0, 0, 0}, ls));
    EXPECT_EQ(ls.L, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(ls.distance, 5.0f);
    EXPECT_EQ(ls.Il, glm::vec3(1.0f));  // default colour
    EXPECT_FALSE(ls.highlights);
    EXPECT_FALSE(l->casts_shadows());
}

TEST(DirectionalLight, PointsAgainstItsDirectionEverywhere) {
    const auto l = make_light(
        "directional", {{"direction", glm::dvec3(0, -2, 0)}, {"color", glm::dvec3(0.25, 0.5, 4)}});
    for (const glm::vec3 P : {glm::vec3(0), glm::vec3(100, -7, 3)}) {
        LightSample ls;
        ASSERT_TRUE(l->illuminate(P, ls));
        // L = -normalize(direction) = (0, 1, 0), whatever the length of `direction`.
        EXPECT_EQ(ls.L, glm::vec3(0, 1, 0));
        EXPECT_EQ(ls.distance, std::numeric_limits<float>::infinity());
        EXPECT_EQ(ls.Il, glm::vec3(0.25f, 0.5f, 4.0f));
        EXPECT_TRUE(ls.highlights);
    }
    EXPECT_TRUE(l->casts_shadows());
}

TEST(DirectionalLight, DiagonalAndShadowless) {
    const auto l =
        make_light("directional", {{"direction", glm::dvec3(-1, -1, -1)}, {"shadows", false}});
    LightSample ls;
    ASSERT_TRUE(l->illuminate({3, 2, 1}, ls));
    // -(-1,-1,-1)/sqrt(3) = (0.57735, 0.57735, 0.57735)
    const double k = 1.0 / std::sqrt(3.0);
    expect_rgb(ls.L, {k, k, k}, 2);
    EXPECT_FALSE(ls.highlights);
    EXPECT_FALSE(l->casts_shadows());
}

TEST(DirectionalLight, DefaultShinesStraightDown) {
    const auto l = make_light("directional", {});
    LightSample ls;
    ASSERT_TRUE(l->illuminate({0, 0, 0}, ls));
    EXPECT_EQ(ls.L, glm::vec3(0, 1, 0));
}

TEST(DirectionalLight, ZeroDirectionIsRejected) {
    const LightPlugin* p = Registry::global().find<LightPlugin>("directional");
    EXPECT_THROW(validate_params(p->info().schema, {{"direction", glm::dvec3(0)}}, "t: "),
                 std::runtime_error);
}

// The batch hooks (for the packet renderer) give what the one-point hooks give, point by point.
TEST(TermBatches, EqualThePointwiseHooks) {
    for (const char* name : {"ambient", "lambert", "phong", "blinn_phong"}) {
        const auto t = make_term(name, {});
        SurfacePoint sp[3] = {t.bound(surface(kUp, kUp)), t.bound(surface(kUp, kL)),
                              t.bound(surface(kL, kUp))};
        const LightSample ls[3] = {light(kL), light(kUp), light(kL, {1, 1, 1}, false)};
        glm::vec3 direct[3] = {}, ambient[3] = {};
        t.term().direct_batch(sp, ls, 3, direct);
        t.term().ambient_batch(sp, 3, {1.0f, 0.5f, 2.0f}, ambient);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(direct[i], t.term().direct(sp[i], ls[i])) << name << " " << i;
            EXPECT_EQ(ambient[i], t.term().ambient(sp[i], {1.0f, 0.5f, 2.0f})) << name;
        }
    }
}

// The renderer calls prepare() only on the terms that say they prepare (ShadingTerm::prepares):
// every other term's prepare() must leave the point as it was, and the transparent term,
// which sets the opacity, must say so.
TEST(ShadingTerm, OnlyTermsThatPrepareChangeThePointInPrepare) {
    int checked = 0;
    for (const PluginInfo* info : Registry::global().list(PluginKind::Term)) {
        SCOPED_TRACE(info->name);
        const BoundTerm t = make_term(info->name, {});  // its defaults
        SurfacePoint sp = surface({0, 0, 1}, {0, 0, 1});
        const SurfacePoint before = t.bound(sp);
        t.prepare(sp);
        const bool changed = sp.opacity != before.opacity ||
                             sp.transmission != before.transmission || sp.N != before.N ||
                             sp.base != before.base || sp.eta != before.eta;
        if (!t.term().prepares()) {
            EXPECT_FALSE(changed);
        }
        if (info->name == "transparent") {
            EXPECT_TRUE(changed);  // what the check looks at
        }
        ++checked;
    }
    EXPECT_GT(checked, 3);
    EXPECT_TRUE(make_term("transparent", {{"transmit", 0.5}}).term().prepares());
    EXPECT_FALSE(make_term("lambert", {}).term().prepares());
}

}  // namespace
}  // namespace specula
