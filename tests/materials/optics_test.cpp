// SPDX-License-Identifier: Apache-2.0
// Fresnel, Snell, total internal reflection, fog transmittance and the surface plugins'
// parameter checks, against closed forms.
#include <xmmintrin.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "imaging/error.h"
#include "materials/model/fresnel.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "renderer/optics.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "translator/conventions.h"
#include "translator/povray_writer.h"
#include "translator/sdl.h"

namespace specula {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Fresnel, NormalIncidenceIsR0) {
    EXPECT_NEAR(fresnel_dielectric(1.0, 1.5), 0.04, 1e-15);  // ((1.5 - 1)/(1.5 + 1))^2
    EXPECT_NEAR(fresnel_schlick(1.0, 1.5), 0.04, 1e-15);
    EXPECT_NEAR(fresnel_dielectric(1.0, 1.0 / 1.5), 0.04, 1e-15);  // the same from inside
    EXPECT_NEAR(fresnel_dielectric(1.0, 2.4), std::pow(1.4 / 3.4, 2), 1e-15);
}

TEST(Fresnel, GrazingTendsToOne) {
    EXPECT_GT(fresnel_dielectric(1e-4, 1.5), 0.999);
    EXPECT_EQ(fresnel_dielectric(0.0, 1.5), 1.0);
    EXPECT_GT(fresnel_schlick(1e-4, 1.5), 0.999);
}

TEST(Fresnel, MatchesTheSPolarisedAndPPolarisedMean) {
    // The textbook form: Rs, Rp from Snell's cos_t, averaged.
    const double n = 1.5;
    for (int deg = 0; deg < 90; deg += 5) {
        const double ci = std::cos(deg * kPi / 180), si = std::sin(deg * kPi / 180);
        const double ct = std::sqrt(1 - si * si / (n * n));
        const double rs = std::pow((ci - n * ct) / (ci + n * ct), 2);
        const double rp = std::pow((ct - n * ci) / (ct + n * ci), 2);
        EXPECT_NEAR(fresnel_dielectric(ci, n), 0.5 * (rs + rp), 1e-12) << deg;
    }
}

TEST(Fresnel, TotalInternalReflectionBeyondTheCriticalAngle) {
    const double eta = 1.0 / 1.5, critical = std::asin(eta);  // 41.81 degrees
    EXPECT_LT(fresnel_dielectric(std::cos(critical - 0.01), eta), 1.0);
    EXPECT_EQ(fresnel_dielectric(std::cos(critical + 0.01), eta), 1.0);
    EXPECT_EQ(fresnel_schlick(std::cos(critical + 0.01), eta), 1.0);
}

TEST(Fresnel, SchlickStaysCloseToTheExactForm) {
    // The largest gap over [0, 90) degrees for glass; the benchmark reports it too. An
    // independent evaluation of the s/p-polarised mean gives 0.035693 at 84.97 degrees.
    double worst = 0, at = 0;
    for (int i = 0; i < 9000; ++i) {
        const double c = std::cos(i / 100.0 * kPi / 180);
        const double e = std::abs(fresnel_schlick(c, 1.5) - fresnel_dielectric(c, 1.5));
        if (e > worst) {
            worst = e;
            at = i / 100.0;
        }
    }
    EXPECT_NEAR(worst, 0.035693, 1e-5);
    EXPECT_NEAR(at, 84.97, 0.01);
}

TEST(Snell, TransmittedAngleObeysSnellsLaw) {
    const float n1 = 1.0f, n2 = 1.5f;
    const glm::vec3 N(0, 1, 0);
    for (float deg : {0.0f, 10.0f, 30.0f, 60.0f, 89.0f}) {
        const float a = deg * float(kPi) / 180;
        const glm::vec3 d(std::sin(a), -std::cos(a), 0);
        glm::vec3 T;
        ASSERT_TRUE(refract_dir(d, N, n1 / n2, T));
        EXPECT_NEAR(glm::length(T), 1.0f, 1e-6f);
        EXPECT_NEAR(n2 * T.x, n1 * d.x, 1e-6f) << deg;  // n1 sin(i) = n2 sin(t), same side
        EXPECT_LT(T.y, 0.0f);                           // goes on through the surface
    }
}

TEST(Snell, CriticalAngleForTotalInternalReflection) {
    const float eta = 1.5f;  // inside glass, towards air
    const float critical = std::asin(1.0f / eta);
    const glm::vec3 N(0, 1, 0);
    glm::vec3 T;
    auto dir = [](float a) { return glm::vec3(std::sin(a), -std::cos(a), 0); };
    EXPECT_TRUE(refract_dir(dir(critical - 1e-3f), N, eta, T));
    EXPECT_NEAR(T.x, 1.0f, 0.05f);  // just below: leaves almost along the surface
    EXPECT_FALSE(refract_dir(dir(critical + 1e-3f), N, eta, T));
}

TEST(Reflect, MirrorsAboutTheNormal) {
    const glm::vec3 r = reflect_dir(glm::normalize(glm::vec3(1, -1, 0)), glm::vec3(0, 1, 0));
    EXPECT_NEAR(r.x, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(r.y, std::sqrt(0.5f), 1e-6f);
}

TEST(Snell, TurnedNormalAndTotalReflectionTest) {
    const glm::vec3 N(0, 1, 0), d = glm::normalize(glm::vec3(1, -0.2f, 0));
    EXPECT_EQ(facing(d, N), N);
    EXPECT_EQ(facing(-d, N), -N);  // a perturbed normal facing away is turned
    // cos 78.7 degrees, beyond glass's critical 41.8 from inside but not from outside.
    EXPECT_TRUE(totally_reflects(d, N, 1.5f));
    EXPECT_FALSE(totally_reflects(d, N, 1.0f / 1.5f));
    glm::vec3 T;
    EXPECT_EQ(totally_reflects(d, N, 1.5f), !refract_dir(d, N, 1.5f, T));
}

// A camera inside a glass block looks up at its top face beyond the critical angle: the
// totally reflected ray leaves through the far side into the background. POV-Ray traces
// that ray in place of the surface's own reflection, so a Fresnel mirror on the glass (whose
// W is 1 there) adds nothing: the pixel is the background once, not twice (trace.cpp:
// ComputeLightedTexture skips the top layer's reflection after total internal reflection).
// max_trace_level 3 stops the far side's inner reflection, which would add more background.
// POV-Ray 3.7.0.10 renders this scene (exported) to the background exactly.
TEST(Snell, TotalInternalReflectionReplacesTheMirror) {
    const auto pixel = [](const std::string& mirror) {
        const Scene s = load_scene_text(
            R"({"image": {"width": 3, "height": 3}, "max_trace_level": 3,
                "background": [0.25, 0.5, 0.75],
                "camera": {"location": [0, 0, 0], "look_at": [0, 0.2, -1], "angle": 5},
                "materials": {"glass": {"ior": 1.5, "ambient": {"ka": 0},
                                        "transparent": {"transmit": 1})" +
                mirror + R"(}},
                "objects": [{"type": "box", "min": [-10, -10, -10], "max": [10, 1, 10],
                             "material": "glass"}]})",
            "o.json");
        return render(s).at(1, 1);
    };
    const glm::vec3 with = pixel(R"(, "mirror": {"kr": [1, 1, 1], "fresnel": true})");
    const glm::vec3 without = pixel("");
    EXPECT_EQ(with, without);
    EXPECT_NEAR(with.r, 0.25f, 1e-6f);
    EXPECT_NEAR(with.g, 0.5f, 1e-6f);
    EXPECT_NEAR(with.b, 0.75f, 1e-6f);
}

// The colour a fog returns for a ray bringing back `c`.
glm::vec3 apply(const Atmosphere& a, const glm::dvec3& o, const glm::vec3& d, float depth,
                const glm::vec3& c) {
    const Atmosphere::Effect e = a.effect(o, d, depth);
    return e.added + e.attenuation * c;
}

std::unique_ptr<Atmosphere> effect(const std::string& type,
                                   const std::map<std::string, ParamValue>& params) {
    const EffectPlugin* p = Registry::global().find<EffectPlugin>(type);
    return p->create(validate_params(p->info().schema, params, "test: "));
}

TEST(Fog, TransmittanceIsExpMinusDOverD) {
    // White fog, black scene: what comes back is 1 - a, a = exp(-d/D).
    const auto fog = effect("fog", {{"distance", 4.0}, {"color", glm::dvec3(1, 1, 1)}});
    for (float d : {0.0f, 1.0f, 4.0f, 12.0f}) {
        const glm::vec3 c = apply(*fog, {0, 0, 0}, {0, 0, -1}, d, glm::vec3(0.0f));
        EXPECT_NEAR(c.r, 1.0f - std::exp(-d / 4.0f), 1e-6f) << d;
    }
    // A missed ray (depth 2e10) shows only the fog.
    EXPECT_NEAR(apply(*fog, {0, 0, 0}, {0, 0, -1}, kMissDistance, glm::vec3(0.3f)).r, 1.0f, 1e-6f);
}

TEST(Fog, TransmitIsAFloorAndFilterTints) {
    const auto fog = effect("fog", {{"distance", 1.0},
                                    {"color", glm::dvec3(0.5, 0.2, 0.1)},
                                    {"filter", 0.4},
                                    {"transmit", 0.25}});
    const glm::vec3 in(1.0f);
    const glm::vec3 c = apply(*fog, {0, 0, 0}, {0, 0, -1}, 1e6f, in);
    // a = max(0, 0.25): (1 - a) fog + a ((1 - f) + f fog) in.
    EXPECT_NEAR(c.r, 0.75f * 0.5f + 0.25f * (0.6f + 0.4f * 0.5f), 1e-6f);
    EXPECT_NEAR(c.g, 0.75f * 0.2f + 0.25f * (0.6f + 0.4f * 0.2f), 1e-6f);
}

TEST(Fog, GroundFogIsConstantFogBelowItsOffsetAndThinsAbove) {
    const auto ground = effect(
        "ground_fog",
        {{"distance", 2.0}, {"color", glm::dvec3(1, 1, 1)}, {"offset", 1.0}, {"altitude", 0.5}});
    const auto constant = effect("fog", {{"distance", 2.0}, {"color", glm::dvec3(1, 1, 1)}});
    const glm::vec3 low = apply(*ground, {0, 0, 0}, {1, 0, 0}, 3, glm::vec3(0.0f));
    EXPECT_NEAR(low.r, apply(*constant, {0, 0, 0}, {1, 0, 0}, 3, glm::vec3(0.0f)).r, 1e-6f);
    // At height 3, y = 4 everywhere: density 1/17.
    const glm::vec3 high = apply(*ground, {0, 3, 0}, {1, 0, 0}, 3, glm::vec3(0.0f));
    EXPECT_NEAR(high.r, 1.0f - std::exp(-3.0f / 17.0f / 2.0f), 1e-6f);
}

std::string material_scene(const std::string& material, const std::string& extra = "") {
    return R"({"lights": [{"type": "point", "position": [0, 5, 0]}], "materials": {"m": )" +
           material + R"(}, "objects": [{"type": "sphere", "radius": 1, "center": [0, 0, -5],
           "material": "m"}])" +
           extra + "}";
}

void expect_error(const std::string& text, const std::string& message) {
    try {
        load_scene_text(text, "o.json");
        ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
}

TEST(SurfaceParameters, BadValuesNameTheParameter) {
    expect_error(material_scene(R"({"ior": 0})"),
                 "o.json: /materials/m/ior: expected a number in [0.001, 1000]");
    expect_error(material_scene(R"({"ior": -1.5})"), "o.json: /materials/m/ior");
    expect_error(material_scene(R"({"transparent": {"filter": 0.6, "transmit": 0.6}})"),
                 "o.json: /materials/m/transparent/transmit: expected filter + transmit <= 1");
    expect_error(material_scene(R"({"mirror": {"schlick": true}})"),
                 "o.json: /materials/m/mirror/schlick: only meaningful with");
    expect_error(material_scene(R"({"mirror": {"kr": [1, -1, 1]}})"),
                 "o.json: /materials/m/mirror/kr: expected an RGB colour");
    expect_error(material_scene("{}", R"(, "atmosphere": [{"type": "fog", "distance": 0}])"),
                 "o.json: /atmosphere/0/distance: expected a number > 0, got 0");
    expect_error(material_scene("{}", R"(, "atmosphere": [{"type": "smoke"}])"),
                 "o.json: /atmosphere/0/type: unknown effect plugin \"smoke\"");
    expect_error(material_scene("{}", R"(, "max_trace_level": 0)"), "o.json: /max_trace_level");
    expect_error(material_scene("{}", R"(, "adc_bailout": 1.5)"), "o.json: /adc_bailout");
    EXPECT_THROW(SceneBuilder()
                     .material("m", Material::lambert().ior(std::nan("")))
                     .sphere({0, 0, -5}, 1, "m")
                     .build(),
                 InputError);
}

TEST(SurfaceExport, GlassAndFogBecomePovRayKeywords) {
    const std::string pov = export_povray(load_scene_text(
        material_scene(R"({"ior": 1.5, "transparent": {"filter": 0.1, "transmit": 0.8},
                           "mirror": {"kr": [1, 1, 1], "fresnel": true}})",
                       R"(, "atmosphere": [{"type": "fog", "distance": 6}])"),
        "o.json"));
    EXPECT_NE(pov.find("pigment { rgb <1, 1, 1> filter 0.1 transmit 0.8 }"), std::string::npos)
        << pov;
    EXPECT_NE(pov.find("reflection { rgb <1, 1, 1> fresnel on }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("#declare I_m = interior { ior 1.5 }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("texture { M_m } interior { I_m }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("fog_type 1\n  distance 6"), std::string::npos) << pov;
}

TEST(SurfaceExport, SchlickIsRefusedNotApproximated) {
    const Scene s = load_scene_text(
        material_scene(R"({"mirror": {"fresnel": true, "schlick": true}})"), "o.json");
    try {
        export_povray(s);
        ADD_FAILURE() << "exported";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("o.json: /materials/m/mirror/schlick"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace specula

namespace specula {
namespace {

TEST(Robustness, DuplicateJsonKeysAreRefusedWithTheirPointer) {
    expect_error(material_scene(R"({"lambert": {"kd": 0.1, "kd": 0.9}})"),
                 "o.json: /materials/m/lambert/kd: duplicate key");
    expect_error(R"({"objects": [{"type": "sphere", "radius": 1, "radius": 2, "material": "m"}],
                     "materials": {"m": {}}})",
                 "o.json: /objects/0/radius: duplicate key");
}

TEST(Robustness, NonFiniteSdlValuesAreRefusedWithTheirPlace) {
    EXPECT_THROW(sdl_number(std::numeric_limits<double>::infinity()), InputError);
    EXPECT_THROW(sdl_number(std::nan("")), InputError);
    // roughness = 1/ns overflowed for a denormal ns; the loader now refuses such an ns
    // (below 1e-15, params.h) before the writer sees it.
    try {
        load_scene_text(material_scene(R"({"blinn_phong": {"ns": 1e-320}})"), "o.json");
        ADD_FAILURE() << "loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("o.json: /materials/m/blinn_phong"), std::string::npos)
            << e.what();
    }
}

TEST(Robustness, InteriorIdentifiersCannotCollideWithMaterials) {
    const std::string pov = export_povray(load_scene_text(
        R"({"materials": {"glass": {"ior": 1.5}, "glass_interior": {}},
            "objects": [{"type": "sphere", "radius": 1, "center": [0, 0, -5], "material": "glass"},
                        {"type": "sphere", "radius": 1, "center": [2, 0, -5],
                         "material": "glass_interior"}]})",
        "o.json"));
    EXPECT_NE(pov.find("#declare I_glass = interior { ior 1.5 }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("#declare M_glass_interior = texture"), std::string::npos) << pov;
    EXPECT_EQ(pov.find("#declare M_glass_interior = interior"), std::string::npos) << pov;
}

TEST(Robustness, TinyValidDirectionsDoNotUnderflow) {
    // point_at differs from position by 1e-40, which float cannot hold; the axis is
    // normalised in double, so the spot still points along +x and lights nothing at -x.
    const Scene s = load_scene_text(
        R"({"image": {"width": 4, "height": 4},
            "camera": {"location": [0, 0, 0], "look_at": [-1, 0, 0], "angle": 10},
            "lights": [{"type": "warn_spot", "position": [0, 0, 0], "point_at": [1e-40, 0, 0],
                        "cutoff": 30, "exponent": 0}],
            "materials": {"m": {"lambert": {"kd": 1}}},
            "objects": [{"type": "sphere", "radius": 1, "center": [-5, 0, 0], "material": "m"}]})",
        "o.json");
    for (float v : render(s).rgb)
        EXPECT_EQ(v, 0.0f);
}

TEST(Robustness, RenderLeavesTheCallersFloatModeAlone) {
    // Only the modes matter (flush-to-zero 0x8000, denormals-are-zero 0x40, rounding 0x6000);
    // the low bits are sticky exception flags that any arithmetic may set.
    constexpr unsigned kModes = 0x8000 | 0x0040 | 0x6000;
    const unsigned before = _mm_getcsr() & kModes;
    render(load_scene_text(material_scene(R"({"lambert": {}})"), "o.json"));
    EXPECT_EQ(_mm_getcsr() & kModes, before);
    volatile float tiny = 1e-39f;  // a denormal survives arithmetic afterwards
    EXPECT_GT(tiny * 1.0f, 0.0f);
}

TEST(Robustness, FadeDistancesPovRayWouldIgnoreAreRefused) {
    Attenuation a;
    a.a0 = 1e-24;
    a.a2 = 1;  // fd = sqrt(1e-24) = 1e-12 <= POV-Ray's 1e-10
    EXPECT_FALSE(pov_fade(a).has_value());
    Attenuation tiny_fade;
    tiny_fade.fade_distance = 1e-11;
    tiny_fade.fade_power = 2;
    EXPECT_FALSE(tiny_fade.has_fade());  // "no fade", as POV-Ray reads it
}

}  // namespace
}  // namespace specula
