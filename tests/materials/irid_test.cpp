// SPDX-License-Identifier: Apache-2.0
// POV-Ray's iridescence (materials/model/irid.h): the film's factor against values worked by
// hand, its turbulence's point, what the local model multiplies by it, and the scene keys,
// export and import that carry it.
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "importer/pov_parser.h"
#include "importer/pov_to_specula.h"
#include "materials/model/local_model.h"
#include "materials/model/plugin.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "support/expect_rgb.h"
#include "support/load_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using testing::expect_rgb;

const glm::dvec3 kUp(0, 0, 1);
const glm::dvec3 kFront(0.6, 0, 0.8);  // N.L = 0.8, exact in float

// 1 + amount cos(2 pi d (cos_l + cos_v) / w) per channel, at POV-Ray's single-precision
// wavelengths.
glm::dvec3 by_hand(double amount, double d, double cos_l, double cos_v,
                   glm::vec3 w = {0.70f, 0.52f, 0.48f}) {
    const double phase = 2 * std::numbers::pi * d * (cos_l + cos_v);
    return {1 + amount * std::cos(phase / double(w.x)), 1 + amount * std::cos(phase / double(w.y)),
            1 + amount * std::cos(phase / double(w.z))};
}

Irid film(float amount, float thickness) {
    Irid irid;
    irid.amount = amount;
    irid.thickness = thickness;
    return irid;
}

TEST(Irid, FactorIsTheFilmsInterferencePerChannel) {
    const Irid irid = film(0.4f, 0.6f);
    const glm::dvec3 want = by_hand(0.4, double(0.6f), 0.8, 1.0);
    expect_rgb(irid.factor(double(irid.thickness), kUp, kFront, kUp), want, 1);
    // The float path takes the phase in double and rounds the factor once.
    const glm::vec3 f =
        irid.factor(double(irid.thickness), glm::vec3(kUp), glm::vec3(kFront), glm::vec3(kUp));
    EXPECT_EQ(f, glm::vec3(by_hand(0.4, double(0.6f), double(0.8f), 1.0)));
    // The cosines are absolute: a light or a viewer behind the surface tints alike.
    const glm::dvec3 behind(0.6, 0, -0.8);
    expect_rgb(irid.factor(double(irid.thickness), kUp, behind, -kUp), want, 1);
    // Each channel follows its own wavelength.
    Irid blue = irid;
    blue.wavelength = {0.25f, 0.18f, 0.14f};
    expect_rgb(blue.factor(double(irid.thickness), kUp, kFront, kUp),
               by_hand(0.4, double(0.6f), 0.8, 1.0, blue.wavelength), 1);
}

TEST(Irid, TheFloatFactorIsTheDoubleOneRoundedOnce) {
    // What makes the float render and its double reference agree on a film: the same phase
    // from the same (widened) vectors, the float factor rounded from it once.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 3.0f);
    const auto unit = [&] {
        glm::vec3 v(u(rng), u(rng), u(rng));
        return glm::length(v) > 1e-3f ? glm::normalize(v) : glm::vec3(0, 0, 1);
    };
    for (int i = 0; i < 2000; ++i) {
        Irid irid = film(pos(rng), pos(rng));
        irid.wavelength = {0.1f + pos(rng), 0.1f + pos(rng), 0.1f + pos(rng)};
        const glm::vec3 N = unit(), L = unit(), V = unit();
        const double d = double(irid.thickness) * (1.0 + 0.5 * double(u(rng)));
        const glm::vec3 f = irid.factor(d, N, L, V);
        const glm::dvec3 fd = irid.factor(d, glm::dvec3(N), glm::dvec3(L), glm::dvec3(V));
        ASSERT_EQ(f, glm::vec3(fd)) << i;
        for (int c = 0; c < 3; ++c) {
            ASSERT_GE(fd[c], 1.0 - double(irid.amount) - 1e-12);
            ASSERT_LE(fd[c], 1.0 + double(irid.amount) + 1e-12);
        }
    }
}

TEST(Irid, TurbulenceVariesTheFilmByPovRaysTurbulenceInPovRaysAxes) {
    // Any table serves: this checks the film's arithmetic, not POV-Ray's noise (which
    // tests/validation/pov_noise_test.cpp checks against POV-Ray).
    PovNoiseTable table;
    for (std::size_t i = 0; i < table.size(); ++i)
        table[i] = std::sin(double(i) * 1.7) * 0.9;
    const PovNoise noise(table);
    Irid irid = film(0.5f, 0.4f);
    EXPECT_EQ(irid.film_at({1, 2, 3}), double(0.4f));  // no turbulence: the thickness
    irid.turbulence = 0.7f;
    irid.noise = &noise;
    irid.noise_generator = 3;
    for (const glm::dvec3 p : {glm::dvec3(0.3, 1.1, -2.7), glm::dvec3(-4.2, 0.05, 1.9)}) {
        // POV-Ray reads the world point in its own axes: z mirrored.
        const double t = noise.turbulence({p.x, p.y, -p.z}, PovTurbulence{5, 0.5, 2.0}, 3);
        EXPECT_DOUBLE_EQ(irid.film_at(p), double(0.4f) * (1 + double(0.7f) * (2 * t - 1)));
    }
}

// A material of ambient, lambert and phong terms on one record, with `irid` on it.
struct Lit {
    std::vector<float> record;
    CompiledMaterial m;
};

Lit lit_material(const Irid& irid) {
    Lit l;
    l.record = {0.9f, 0.6f, 0.3f};  // the colour
    std::vector<std::unique_ptr<ShadingTerm>> terms;
    const std::pair<const char*, std::map<std::string, ParamValue>> uses[] = {
        {"ambient", {{"ka", 0.2}}},
        {"lambert", {{"kd", 0.5}}},
        {"phong", {{"ks", 0.7}, {"ns", 5.0}}}};
    for (const auto& [name, given] : uses) {
        const TermPlugin* plugin = Registry::global().find<TermPlugin>(name);
        ParamSet p = validate_params(plugin->info().schema, given, "test: ");
        p.set_base(int(l.record.size()));
        l.record.insert(l.record.end(), p.record().begin(), p.record().end());
        terms.push_back(plugin->create(p));
    }
    l.m = CompiledMaterial::of_terms(std::move(terms));
    l.m.irid = irid;
    l.m.irid.slot = std::uint16_t(l.record.size());  // the film's thickness, the last input
    l.record.push_back(irid.thickness);
    return l;
}

std::unique_ptr<Light> sun(const glm::dvec3& towards, const glm::dvec3& colour) {
    const LightPlugin* p = Registry::global().find<LightPlugin>("directional");
    return p->create(
        validate_params(p->info().schema, {{"direction", -towards}, {"color", colour}}, "test: "));
}

TEST(Irid, EachLightsDirectLightIsTintedByItsOwnFactorAndTheAmbientIsNot) {
    const Irid irid = film(0.6f, 0.35f);
    Lit tinted = lit_material(irid), plain = lit_material(Irid{});
    const glm::dvec3 l1 = kFront, l2 = glm::normalize(glm::dvec3(-0.3, 0.4, 0.5));
    const auto a = sun(l1, {1, 1, 1}), b = sun(l2, {0.5, 0.7, 0.9});
    const auto shade = [&](Lit& lit, std::vector<const Light*> lights) {
        SurfacePoint sp{};
        sp.N = sp.V = glm::vec3(kUp);
        sp.inputs = lit.record.data();
        sp.base = {0.9f, 0.6f, 0.3f};
        return glm::dvec3(
            shade_point(lit.m, sp, std::span<const Light* const>(lights), glm::vec3(1.0f)));
    };
    const glm::dvec3 ambient = shade(plain, {});
    EXPECT_EQ(shade(tinted, {}), ambient);  // no light: the ambient alone, untinted
    const glm::dvec3 from_a = shade(plain, {a.get()}) - ambient;
    const glm::dvec3 from_b = shade(plain, {b.get()}) - ambient;
    const double film_d = double(0.35f);
    const glm::dvec3 want = ambient + from_a * by_hand(0.6, film_d, glm::dot(kUp, l1), 1.0) +
                            from_b * by_hand(0.6, film_d, glm::dot(kUp, l2), 1.0);
    expect_rgb(shade(tinted, {a.get(), b.get()}), want, 64);
}

TEST(Irid, SceneKeysAreCheckedAndALayeredMaterialHasNone) {
    const std::string head =
        R"({"lights": [], "objects": [], "materials": {"a": {"lambert": {"kd": 1}, )";
    EXPECT_NE(testing::load_error(head + R"("irid": -0.5}}})").find("/materials/a/irid"),
              std::string::npos);
    const std::string layered =
        R"({"materials": {"a": {"lambert": {"kd": 1}}, "l": {"layers": ["a"], "irid": 0.3}}})";
    EXPECT_NE(testing::load_error(layered).find("expected no colour, terms, normal or irid"),
              std::string::npos);
    EXPECT_NE(testing::load_error(R"({"noise_generator": 4})").find("/noise_generator"),
              std::string::npos);
    const Scene ok = load_scene_text(
        R"({"irid_wavelength": [0.25, 0.18, 0.14], "noise_generator": 1, "materials": {"a":
            {"lambert": {"kd": 1}, "irid": 0.3, "irid_thickness": 0.5, "irid_turbulence": -0.2}}})",
        "t.json");
    EXPECT_EQ(ok.irid_wavelength, glm::dvec3(0.25, 0.18, 0.14));
    EXPECT_EQ(ok.noise_generator, 1);
    EXPECT_EQ(ok.materials[0].irid_turbulence, -0.2);
}

Scene one_sphere(const Material& m) {
    return SceneBuilder()
        .material("m", m)
        .sphere({0, 0, 0}, 1, "m")
        .point_light({0, 5, 5}, {1, 1, 1})
        .build();
}

TEST(Irid, ExportWritesTheFilmInTheFinishAndOnlyChangedSettings) {
    const Material m = Material::lambert().color({0.5, 0.5, 0.5}).kd(0.6).irid(0.3, 0.5, 0.2);
    const std::string sdl = export_povray(one_sphere(m));
    EXPECT_NE(sdl.find("irid { 0.3 thickness 0.5 turbulence 0.2 }"), std::string::npos) << sdl;
    EXPECT_EQ(sdl.find("irid_wavelength"), std::string::npos);
    EXPECT_EQ(sdl.find("noise_generator"), std::string::npos);
    Scene s = one_sphere(m);
    s.irid_wavelength = {0.25, 0.18, 0.14};
    s.noise_generator = 3;
    const std::string changed = export_povray(s);
    EXPECT_NE(changed.find("adc_bailout 0.00392156862745098\n  irid_wavelength rgb <0.25, 0.18, "
                           "0.14>\n  noise_generator 3\n}"),
              std::string::npos)
        << changed;
    // A material without a film writes none.
    EXPECT_EQ(export_povray(one_sphere(Material::lambert().kd(0.6))).find("irid"),
              std::string::npos);
}

TEST(Irid, ImportReadsTheFilmAndDropsOneWithoutAmount) {
    pov::Parser p;
    p.parse_text(
        "#declare F = finish { diffuse 0.6 irid { 0.3 thickness 0.5 turbulence 0.2 } }\n"
        "#declare G = finish { irid { 0 thickness 0.5 } }\n",
        "t.inc");
    const auto f = pov::to_specula("F", p.globals().at("F"), Registry::global()).at("F");
    EXPECT_EQ(f.at("irid"), 0.3);
    EXPECT_EQ(f.at("irid_thickness"), 0.5);
    EXPECT_EQ(f.at("irid_turbulence"), 0.2);
    // POV-Ray ignores a film whose amount is not positive.
    const auto g = pov::to_specula("G", p.globals().at("G"), Registry::global()).at("G");
    EXPECT_FALSE(g.contains("irid"));
    EXPECT_FALSE(g.contains("irid_thickness"));
}

}  // namespace
}  // namespace specula
