// SPDX-License-Identifier: Apache-2.0
// Bump mapping: Blinn's formula against the closed form of b = a sin(k u) on a plane, the
// convergence of its finite differences, POV-Ray's bump_map frame and slope method on cases
// worked by hand, the mirror ray about a perturbed normal, and, through the renderer, that a
// flat height map leaves every pixel unchanged to the last bit while a sloped one does not, and
// Blinn's method against closed forms on a plane (solid) and a sphere (uv-mapped).
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "imaging/color.h"
#include "imaging/error.h"
#include "imaging/image_io.h"
#include "imaging/texture_cache.h"
#include "materials/mapping/bump.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

constexpr double kA = 0.3, kK = 5.0;
double b_of(double u) {
    return kA * std::sin(kK * u);
}

// The plane P(u, v) = (u, v, 0), n = +z: the displaced surface z = b(u) has the normal
// (-b'(u), 0, 1), exactly, for a height that is linear in the displacement.
TEST(Bump, BlinnFormulaMatchesTheClosedFormOnAPlane) {
    const glm::dvec3 pu(1, 0, 0), pv(0, 1, 0), n(0, 0, 1);
    for (double u : {0.0, 0.1, 0.37, 1.2, 2.5}) {
        const double bu = kA * kK * std::cos(kK * u);
        const glm::dvec3 got = blinn_bump_normal(pu, pv, n, bu, 0.0);
        EXPECT_EQ(got, glm::dvec3(-bu, 0, 1)) << "u = " << u;
    }
    // Scaled tangents (P = (2u, 3v, 0)): the formula keeps Blinn's unnormalised N = P_u x P_v,
    // so the direction is still that of the surface z = b(u) seen in x: (-b_u / 2, 0, 1).
    const glm::dvec3 got = glm::normalize(blinn_bump_normal({2, 0, 0}, {0, 3, 0}, n, 0.8, 0.0));
    const glm::dvec3 want = glm::normalize(glm::dvec3(-0.4, 0, 1));
    EXPECT_NEAR(glm::length(got - want), 0.0, 1e-15);
    // A back face (n against P_u x P_v) turns the whole normal to n's side.
    const glm::dvec3 back = blinn_bump_normal(pu, pv, -n, 0.5, 0.0);
    EXPECT_LT(back.z, 0.0);
    EXPECT_NEAR(glm::length(glm::normalize(back) - glm::normalize(glm::dvec3(-0.5, 0, -1))), 0,
                1e-15);
}

TEST(Bump, FiniteDifferencesConvergeQuadratically) {
    const double u = 0.37;
    const double exact = kA * kK * std::cos(kK * u);
    double previous = 0;
    for (double h : {0.1, 0.05, 0.025, 0.0125}) {
        const double d = central_difference([&](double e) { return b_of(u + e); }, h);
        const double err = std::abs(d - exact);
        EXPECT_GT(err, 0.0);
        if (previous > 0) {
            // Central differences: the error falls as h^2, by 4 per halving.
            EXPECT_NEAR(previous / err, 4.0, 0.05) << "h = " << h;
        }
        previous = err;
        // And so does the normal's.
        const glm::dvec3 nd =
            glm::normalize(blinn_bump_normal({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, d, 0));
        const glm::dvec3 ne =
            glm::normalize(blinn_bump_normal({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, exact, 0));
        EXPECT_LT(glm::length(nd - ne), 2 * err);
    }
}

// docs/povray-semantics.md 10.2 for a plane facing -z (POV-Ray's axes): X' = +x, Z' = +y, so a
// height rising to the right (g3 > g2) tilts the normal towards -x, and one rising down the
// image (g2 = g3 > g1, the lower row higher) tilts it towards +y, away from the image's down
// direction -Z'.
TEST(Bump, PovRayBumpMapFrameOnAPlane) {
    const glm::dvec3 n(0, 0, -1);
    const glm::dvec3 flat = glm::normalize(povray_bump_map_normal(n, 0.4, 0.4, 0.4, 0.5));
    EXPECT_NEAR(glm::length(flat - n), 0, 1e-15);
    const glm::dvec3 right = glm::normalize(povray_bump_map_normal(n, 0.5, 0.2, 0.8, 1.0));
    // b = norm(-A (g3 - g2), 2, A (2 g1 - g2 - g3)) = norm(-0.6, 2, 0).
    const glm::dvec3 b = glm::normalize(glm::dvec3(-0.6, 2, 0));
    EXPECT_NEAR(glm::length(right - glm::dvec3(b.x, 0, -b.y)), 0, 1e-15);
    const glm::dvec3 down = glm::normalize(povray_bump_map_normal(n, 0.2, 0.6, 0.6, 1.0));
    const glm::dvec3 c = glm::normalize(glm::dvec3(0, 2, -0.8));
    EXPECT_NEAR(glm::length(down - glm::dvec3(0, -c.z, -c.y)), 0, 1e-15);
    EXPECT_GT(down.y, 0);
    // Along +y the cross product vanishes and the frame is +x, +y.
    const glm::dvec3 up = glm::normalize(povray_bump_map_normal({0, 1, 0}, 0.5, 0.2, 0.8, 1.0));
    EXPECT_NEAR(up.x, b.x, 1e-15);
    EXPECT_NEAR(up.y, b.y, 1e-15);
}

TEST(Bump, SlopeMethodOfALinearPatternIsItsGradient) {
    // The tetrahedron's directions sum to zero and their outer products to 4/3 I, so a linear
    // pattern g . q perturbs the normal by A (-5)(0.02/d) d (4/3) g for any accuracy d.
    const glm::dvec3* dir = slope_directions();
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(glm::length(dir[k]), 1.0, 1e-15);
        sum += dir[k];
    }
    EXPECT_NEAR(glm::length(sum), 0, 1e-15);
    const glm::dvec3 g(0.3, -0.2, 0.7), q(0.1, 0.2, 0.3), n(0, 1, 0);
    for (double d : {0.02, 0.005}) {
        double v[4];
        for (int k = 0; k < 4; ++k)
            v[k] = glm::dot(g, q + d * dir[k]);
        const glm::dvec3 got = povray_slope_normal(n, v, 0.5, d) - n;
        const glm::dvec3 want = 0.5 * -5.0 * 0.02 * (4.0 / 3.0) * g;
        EXPECT_NEAR(glm::length(got - want), 0, 1e-14) << d;
    }
}

TEST(Bump, MirrorAboutAPerturbedNormalStaysAboveTheSurface) {
    const glm::dvec3 raw(0, 0, 1);
    // Unperturbed: the plain mirror.
    const glm::dvec3 d = glm::normalize(glm::dvec3(1, 0, -1));
    EXPECT_NEAR(glm::length(bumped_reflection(d, raw, raw) - glm::normalize(glm::dvec3(1, 0, 1))),
                0, 1e-15);
    // A normal tilted away from a grazing ray: the mirror ray about N would dive below the
    // surface but not below N: it is reflected back up about the raw normal.
    const glm::dvec3 g = glm::normalize(glm::dvec3(1, 0, -0.3));
    const glm::dvec3 N = glm::normalize(glm::dvec3(0.2, 0, 1));
    const glm::dvec3 plain = g - 2.0 * glm::dot(g, N) * N;
    ASSERT_LT(glm::dot(plain, raw), 0.0);  // the case is the one meant
    ASSERT_GE(glm::dot(plain, N), 0.0);
    const glm::dvec3 r = bumped_reflection(g, N, raw);
    EXPECT_GE(glm::dot(r, raw), 0.0);
    const glm::dvec3 twice = glm::normalize(plain - 2.0 * glm::dot(plain, raw) * raw);
    EXPECT_NEAR(glm::length(r - twice), 0, 1e-15);
    // Further tilted, the ray meets N from behind (below N too): the mirror about the raw normal.
    const glm::dvec3 h = glm::normalize(glm::dvec3(1, 0, -0.1));
    const glm::dvec3 M = glm::normalize(glm::dvec3(0.5, 0, 1));
    const glm::dvec3 hp = h - 2.0 * glm::dot(h, M) * M;
    ASSERT_LT(glm::dot(hp, raw), 0.0);
    ASSERT_LT(glm::dot(hp, M), 0.0);
    EXPECT_NEAR(glm::length(bumped_reflection(h, M, raw) - glm::normalize(glm::dvec3(1, 0, 0.1))),
                0, 1e-15);
}

// A scene with one bump-mapped plane and sphere; `method` and the map file vary.
std::string bump_scene(const std::string& method, const std::string& extra = "") {
    return R"({
  "camera": {"location": [0, 0.5, 4], "look_at": [0, 0, 0], "angle": 50},
  "lights": [{"type": "point", "position": [2, 4, 6]}],
  "materials": {
    "m": {"color": [0.8, 0.7, 0.6], "ambient": {"ka": 0.1}, "lambert": {"kd": 0.8},
          "phong": {"ks": 0.4, "ns": 30},
          "normal": {"pattern": "image", "file": "h.png", "filter": "bilinear",
                     "bump_size": 2, "method": ")" +
           method + R"(")" + extra + R"(}}
  },
  "objects": [
    {"type": "plane", "normal": [0, 0, 1], "offset": -1, "material": "m"},
    {"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "m"}
  ],
  "image": {"width": 40, "height": 30}
})";
}

std::string plain_scene() {
    std::string s = bump_scene("blinn");
    const std::size_t a = s.find(",\n          \"normal\"");
    const std::size_t b = s.find("}}", a);
    return s.substr(0, a) + "}" + s.substr(b + 2);
}

class BumpRender : public ::testing::Test {
  protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path() /
                ("specula_bump_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    void write_map(bool flat) {
        Image img(8, 8);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                img.set(x, y, glm::vec3(flat ? 0.6f : float((x * 37 + y * 11) % 8) / 7.0f));
        write_png8((m_dir / "h.png").string(), img);
    }
    Image render_text(const std::string& text) {
        const Scene s = load_scene_text(text, (m_dir / "scene.json").string());
        // A cache per render, as the CLI keeps one: the map is rewritten between renders.
        TextureCache textures(ColorManager::from_environment(SPECULA_DEFAULT_OCIO_CONFIG));
        RenderOptions o;
        o.threads = 1;
        o.textures = &textures;
        return render(s, o);
    }
    std::filesystem::path m_dir;
};

TEST_F(BumpRender, AFlatMapLeavesTheNormalUnchangedToTheLastBit) {
    write_map(true);
    const Image plain = render_text(plain_scene());
    for (const char* method : {"blinn", "povray"}) {
        const Image bumped = render_text(bump_scene(method));
        ASSERT_EQ(plain.rgb.size(), bumped.rgb.size());
        for (std::size_t i = 0; i < plain.rgb.size(); ++i)
            ASSERT_EQ(plain.rgb[i], bumped.rgb[i]) << method << " at " << i;
    }
    // And a sloped map does change the picture, with either method.
    write_map(false);
    for (const char* method : {"blinn", "povray"}) {
        const Image bumped = render_text(bump_scene(method));
        double diff = 0;
        for (std::size_t i = 0; i < plain.rgb.size(); ++i)
            diff = std::max(diff, double(std::abs(plain.rgb[i] - bumped.rgb[i])));
        EXPECT_GT(diff, 0.05) << method;
    }
}

TEST_F(BumpRender, ExportsPovRaysNormalBlocks) {
    write_map(false);
    const std::string sdl =
        export_povray(load_scene_text(bump_scene("povray"), (m_dir / "scene.json").string()));
    const std::string file =
        (std::filesystem::absolute(m_dir) / "h.png").lexically_normal().string();
    EXPECT_NE(sdl.find("normal { bump_map { png \"" + file +
                       "\" gamma 1.0 map_type 0 interpolate 2 bump_size 2 } }"),
              std::string::npos)
        << sdl;
    EXPECT_EQ(sdl.find("Blinn method"), std::string::npos);
    // Blinn's method has no POV-Ray form: POV-Ray's is written, and says so.
    const std::string seed =
        export_povray(load_scene_text(bump_scene("blinn"), (m_dir / "scene.json").string()));
    EXPECT_NE(seed.find("bump_size 2 } }  // Specula's Blinn method has no POV-Ray form"),
              std::string::npos)
        << seed;
    // uv-mapped: POV-Ray's uv_mapping reads (u, v, 0) whatever encloses the normal.
    const std::string uv = export_povray(load_scene_text(
        bump_scene("povray", R"(, "mapping": "uv", "transform": [{"scale": [0.5, 1, 1]}])"),
        (m_dir / "scene.json").string()));
    EXPECT_NE(uv.find("normal { uv_mapping bump_map { png \"" + file +
                      "\" gamma 1.0 map_type 0 interpolate 2 bump_size 2 } scale <0.5, 1, 1> }"),
              std::string::npos)
        << uv;
    // A procedural height: the slope method with its accuracy.
    std::string text = bump_scene("povray", R"(, "step": 0.01)");
    const std::size_t a = text.find("\"pattern\": \"image\"");
    const std::size_t b = text.find("\"bump_size\"");
    text = text.substr(0, a) + "\"pattern\": \"noise\", " + text.substr(b);
    const std::string proc = export_povray(load_scene_text(text, (m_dir / "scene.json").string()));
    EXPECT_NE(proc.find("normal { function {"), std::string::npos) << proc;
    EXPECT_NE(proc.find("bump_size 2 accuracy 0.01 }"), std::string::npos) << proc;
}

// Through the renderer: Blinn's method on the plane z = 0 with b = A (1 + sin(2 pi x)) / 2 (a
// gradient with the sine wave), one pixel looking straight down at (x0, 0, 0), white Lambert
// under a directional light L: the pixel is N'.L with N' = norm(-b_x, 0, 1), b_x = A pi
// cos(2 pi x0), up to the central difference's error, which falls as the step squared.
TEST_F(BumpRender, BlinnMethodOnASinePlaneMatchesTheClosedForm) {
    const double A = 0.2;
    const glm::dvec3 L = glm::normalize(glm::dvec3(0.6, 0, 0.8));
    for (double step : {0.02, 0.002}) {
        double worst = 0;
        for (double x0 : {0.15, 0.3, 0.45, 0.6, 0.8}) {
            const std::string text = R"({
  "camera": {"location": [)" + std::to_string(x0) +
                                     R"(, 0, 2], "look_at": [)" + std::to_string(x0) +
                                     R"(, 0, 0], "angle": 10},
  "lights": [{"type": "directional", "direction": [-0.6, 0, -0.8]}],
  "materials": {"m": {"color": [1, 1, 1], "lambert": {"kd": 1},
    "normal": {"pattern": "gradient", "wave": "sine", "bump_size": 0.2, "step": )" +
                                     std::to_string(step) + R"(}}},
  "objects": [{"type": "plane", "normal": [0, 0, 1], "offset": 0, "material": "m"}],
  "image": {"width": 1, "height": 1}
})";
            const Image img = render_text(text);
            const double bx = A * M_PI * std::cos(2 * M_PI * x0);
            const double want = glm::dot(glm::normalize(glm::dvec3(-bx, 0, 1)), L);
            worst = std::max(worst, std::abs(double(img.rgb[0]) - want));
        }
        // The difference quotient's error: the third derivative times h^2 / 6, at most
        // A pi (2 pi)^2 h^2 / 6, with float shading on top.
        const double bound = A * M_PI * 4 * M_PI * M_PI * step * step / 6 + 1e-6;
        EXPECT_LT(worst, bound) << "step " << step;
        if (step == 0.02) {
            EXPECT_GT(worst, 1e-5);  // the difference shows at the coarse step
        }
    }
}

// Through the renderer: Blinn's method with uv mapping on the unit sphere, whose (u, v) is
// POV-Ray's spherical map (v = 1/2 + latitude / pi). The height b = A v rises northwards by A
// per pi of arc, so the perturbed normal is that of the surface tilted by that slope:
// N' = norm(n - (A / pi) e_north), e_north the unit dP/dv, at every longitude. b is linear, so
// the central differences are exact; one pixel looks straight at the point with normal n,
// white Lambert under a directional light L gives N'.L.
TEST_F(BumpRender, BlinnMethodWithUvMappingOnASphereMatchesTheClosedForm) {
    const double A = 0.5;
    for (double lat : {-40.0, 0.0, 25.0, 50.0})
        for (double lon : {20.0, 75.0, 160.0}) {
            const double p = lat * M_PI / 180, t = lon * M_PI / 180;
            const glm::dvec3 n(std::cos(p) * std::cos(t), std::sin(p), std::cos(p) * std::sin(t));
            const glm::dvec3 north(-std::sin(p) * std::cos(t), std::cos(p),
                                   -std::sin(p) * std::sin(t));
            // A light from the north-east of each point, so that the tilt changes N'.L.
            const glm::dvec3 L = glm::normalize(n + 0.6 * north + 0.3 * glm::cross(n, north));
            const auto v3 = [](const glm::dvec3& v) {
                return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " +
                       std::to_string(v.z) + "]";
            };
            const std::string text = R"({
  "camera": {"location": )" + v3(3.0 * n) +
                                     R"(, "look_at": [0, 0, 0], "angle": 1},
  "lights": [{"type": "directional", "direction": )" +
                                     v3(-L) + R"(}],
  "materials": {"m": {"color": [1, 1, 1], "lambert": {"kd": 1},
    "normal": {"pattern": "gradient", "direction": [0, 1, 0], "mapping": "uv",
               "bump_size": 0.5}}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
  "image": {"width": 1, "height": 1}
})";
            const double want = glm::dot(glm::normalize(n - (A / M_PI) * north), L);
            const double flat = glm::dot(n, L);
            const double got = render_text(text).rgb[0];
            EXPECT_NEAR(got, want, 2e-5) << "latitude " << lat << ", longitude " << lon;
            EXPECT_GT(std::abs(want - flat), 0.02);  // the tilt shows
        }
}

TEST_F(BumpRender, BadBumpsAreRefusedWithTheirPlace) {
    write_map(true);
    try {
        load_scene_text(bump_scene("sideways"), (m_dir / "scene.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/m/normal/method"), std::string::npos)
            << e.what();
    }
    try {
        load_scene_text(bump_scene("blinn", R"(, "step": 0)"), (m_dir / "scene.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/m/normal/step"), std::string::npos)
            << e.what();
    }
    // The method's former name is refused with the name it has.
    try {
        load_scene_text(bump_scene("seed"), (m_dir / "scene.json").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/materials/m/normal/method: \"seed\" is not a bump "
                                             "method: Blinn's perturbation is \"blinn\""),
                  std::string::npos)
            << e.what();
    }
}

// A procedural height in place of the image: `pattern` with `extra` keys.
std::string procedural_scene(const std::string& pattern, const std::string& extra) {
    std::string text = bump_scene("povray", extra);
    const std::size_t a = text.find("\"pattern\": \"image\"");
    const std::size_t b = text.find("\"bump_size\"");
    return text.substr(0, a) + "\"pattern\": \"" + pattern + "\", " + text.substr(b);
}

TEST_F(BumpRender, SlopeMapsAreExportedAndRefusedWherePovRayTakesNone) {
    write_map(false);
    const std::string where = (m_dir / "scene.json").string();
    const std::string sdl = export_povray(load_scene_text(
        procedural_scene("onion", R"(, "slope_map": [[0, [0, 1]], [0.5, [1, -0.5]]])"), where));
    EXPECT_NE(sdl.find("bump_size 2 accuracy 0.02 slope_map { [0 <0, 1>] [0.5 <1, -0.5>] }"),
              std::string::npos)
        << sdl;
    const auto refused = [&](const std::string& text, const std::string& what) {
        try {
            load_scene_text(text, where);
            FAIL() << "accepted: " << what;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    // An image's bump_map takes none, nor do POV-Ray's normals with a perturbation of their own.
    refused(bump_scene("povray", R"(, "slope_map": [[0, [0, 1]]])"),
            "/materials/m/normal/slope_map: pattern \"image\" is a bump map of its own");
    refused(procedural_scene("ripples", R"(, "slope_map": [[0, [0, 1]]])"),
            "/materials/m/normal/slope_map: POV-Ray's normal \"ripples\" is a perturbation of "
            "its own");
    refused(procedural_scene("onion", R"(, "slope_map": [[0, 1]])"),
            "/materials/m/normal/slope_map/0: expected [value, [height, slope]]");
    refused(procedural_scene("onion", R"(, "slope_map": [])"),
            "/materials/m/normal/slope_map: expected a non-empty array");
}

}  // namespace
}  // namespace specula
