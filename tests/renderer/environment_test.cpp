// SPDX-License-Identifier: Apache-2.0
// The environment map end to end without POV-Ray: the JSON keys and their messages, which
// texel a direction reads through the renderer's lookup (on in-memory textures whose texels
// name their column, row and face), the map's transform, the background where the map has no
// colour, the footprint against finite differences, a render, and the exported sky_sphere.
#include "renderer/environment.h"

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "imaging/texture.h"
#include "materials/model/registry.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "support/input_error.h"
#include "translator/povray_writer.h"

namespace specula {
namespace {

using testing::input_error;

// Texel (x, y) of the texture named "...<k>.exr" is (x, y, k): a lookup says which texel of
// which image it read. Paths without a digit before the extension are image 9.
class IndexTextures final : public TextureSource {
  public:
    IndexTextures(int w, int h) : w_(w), h_(h) {}
    std::shared_ptr<const Texture> get(const std::string& path, const std::string&) override {
        const char c = path.size() > 5 ? path[path.size() - 5] : 'x';
        const int k = c >= '0' && c <= '9' ? c - '0' : 9;
        auto t = std::make_shared<Texture>();
        t->path = path;
        t->colorspace = "raw";
        t->width = w_;
        t->height = h_;
        t->channels = 3;
        for (int y = 0; y < h_; ++y)
            for (int x = 0; x < w_; ++x)
                t->texels.insert(t->texels.end(), {float(x), float(y), float(k)});
        return t;
    }

  private:
    int w_, h_;
};

Scene load(const std::string& environment) {
    return load_scene_text("{\"environment\": " + environment + "}", "/mem/scene.json");
}

struct Env {
    Scene scene;
    IndexTextures textures;
    std::unique_ptr<EnvironmentLookup> lookup;
    Env(const std::string& json, int w, int h) : scene(load(json)), textures(w, h) {
        lookup = std::make_unique<EnvironmentLookup>(*scene.environment, Registry::global(),
                                                     &textures, glm::dvec3(-1.0));
    }
    glm::vec3 at(const glm::vec3& d) const {
        return lookup->radiance(glm::normalize(d), glm::vec3(0.0f), glm::vec3(0.0f));
    }
};

TEST(Environment, JsonKeysAndMessages) {
    const Scene s = load(R"({"type": "cube", "file": "cross.png", "mode": "classic",
                            "background": false, "filter": "mipmap"})");
    ASSERT_TRUE(s.environment);
    EXPECT_EQ(s.environment->layout, EnvironmentLayout::cube);
    EXPECT_EQ(s.environment->mode, EnvironmentMode::classic);
    EXPECT_FALSE(s.environment->background);
    ASSERT_EQ(s.environment->images.size(), 1u);
    EXPECT_EQ(s.environment->images[0].params.str("file"), "/mem/cross.png");
    EXPECT_EQ(s.environment->images[0].params.str("map_type"), "planar");
    EXPECT_FALSE(load("{\"type\": \"sphere\", \"file\": \"a.png\"}").environment->cube_faces());
    EXPECT_FALSE(load_scene_text("{}", "s.json").environment);

    const auto error = [](const std::string& j) { return input_error([&] { load(j); }); };
    EXPECT_NE(error(R"({"type": "torus", "file": "a.png"})")
                  .find("/environment/type: expected one of \"sphere\", \"cylinder\", \"cube\", "
                        "got \"torus\""),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "sphere"})").find("/environment: missing key \"file\""),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "sphere", "faces": {}})").find("/environment/faces: only a cube"),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "cube", "faces": {"+x": "a.png"}})")
                  .find("/environment/faces/+y: missing face"),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "sphere", "file": "a.png", "mode": "fast"})")
                  .find("/environment/mode: expected one of \"traced\", \"classic\", got \"fast\""),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "sphere", "file": "a.png", "filter": "box"})")
                  .find("/environment/filter"),
              std::string::npos);
    EXPECT_NE(error(R"({"type": "sphere", "file": "a.png", "size": 2})")
                  .find("/environment/size: unknown key"),
              std::string::npos);
}

// The C++ builder makes the map the JSON key makes: the same image uses, so the same texels
// in every direction, and the same refusals.
TEST(Environment, BuilderMatchesTheJsonKey) {
    const Scene json = load(R"({"type": "cube", "mode": "classic", "background": false,
        "filter": "bilinear", "transform": [{"rotate": [0, 30, 0]}],
        "faces": {"+x": "/m/f0.exr", "+y": "/m/f1.exr", "-z": "/m/f2.exr",
                  "-x": "/m/f3.exr", "-y": "/m/f4.exr", "+z": "/m/f5.exr"}})");
    EnvironmentSpec spec;
    spec.layout = EnvironmentLayout::cube;
    spec.files = {"/m/f0.exr", "/m/f1.exr", "/m/f2.exr", "/m/f3.exr", "/m/f4.exr", "/m/f5.exr"};
    spec.filter = "bilinear";
    spec.mode = EnvironmentMode::classic;
    spec.background = false;
    spec.placement.rotate({0, 30, 0});
    const Scene built = SceneBuilder().environment(spec).build();
    ASSERT_TRUE(built.environment);
    EXPECT_EQ(built.environment->mode, EnvironmentMode::classic);
    EXPECT_FALSE(built.environment->background);
    ASSERT_TRUE(built.environment->cube_faces());
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(built.environment->images[i].params.values(),
                  json.environment->images[i].params.values())
            << "face " << kCubeFaceKeys[i];
    IndexTextures textures(8, 8);
    const EnvironmentLookup a(*json.environment, Registry::global(), &textures, glm::dvec3(-1.0));
    const EnvironmentLookup b(*built.environment, Registry::global(), &textures, glm::dvec3(-1.0));
    for (const glm::vec3 d : {glm::vec3(1, 0.2f, 0.1f), glm::vec3(-0.3f, 1, 0.4f),
                              glm::vec3(0.2f, -0.1f, -1), glm::vec3(-1, -0.7f, 0.5f)}) {
        const glm::vec3 n = glm::normalize(d);
        EXPECT_EQ(a.radiance(n, glm::vec3(0.0f), glm::vec3(0.0f)),
                  b.radiance(n, glm::vec3(0.0f), glm::vec3(0.0f)));
    }

    EnvironmentSpec two;
    two.layout = EnvironmentLayout::sphere;
    two.files = {"/m/a.exr", "/m/b.exr"};
    EXPECT_NE(input_error([&] {
                  SceneBuilder().environment(two).build();
              }).find("SceneBuilder: environment/files: expected one image, got 2"),
              std::string::npos);
    EnvironmentSpec bad;
    bad.files = {"/m/a.exr"};
    bad.filter = "box";
    EXPECT_NE(input_error([&] {
                  SceneBuilder().environment(bad).build();
              }).find("SceneBuilder: environment/file/filter"),
              std::string::npos);
}

// docs/povray-semantics.md 8: +x is column 0, Specula's -z (POV-Ray's +z) a quarter round,
// up the top row.
TEST(Environment, SphereReadsPovRaysTexels) {
    const Env e(R"({"type": "sphere", "file": "sky.exr"})", 8, 4);
    EXPECT_EQ(e.at({1, 0.01f, -0.01f}).x, 0.0f);
    EXPECT_EQ(e.at({0.01f, 0.01f, -1}).x, 1.0f);  // s just under 1/4: column 1 of 8
    EXPECT_EQ(e.at({-1, 0.01f, 0.01f}).x, 4.0f);
    EXPECT_EQ(e.at({0.01f, 0.01f, 1}).x, 6.0f);
    EXPECT_EQ(e.at({0.05f, 1, 0}).y, 0.0f);  // near the north pole: the top row
    EXPECT_EQ(e.at({0.05f, -1, 0}).y, 3.0f);
    EXPECT_EQ(e.at({1, 0.3f, 0}).y, 1.0f);  // latitude 16.7 degrees: t = 0.593, row 1
}

// The transform places the map in the world: turned 90 degrees about y, what was on +x is
// found on -z (a right-handed turn of +x about +y).
TEST(Environment, TransformTurnsTheMap) {
    const Env e(R"({"type": "sphere", "file": "sky.exr", "transform": [{"rotate": [0, 90, 0]}]})",
                8, 4);
    EXPECT_EQ(e.at({-0.01f, 0.01f, -1}).x, 0.0f);
    EXPECT_EQ(e.at({0.01f, 0.01f, -1}).x, 7.0f);  // the other side of the turned seam
    EXPECT_EQ(e.at({-1, 0.01f, 0.01f}).x, 2.0f);
}

// The cylinder: the horizon is the middle of the image, t linear in y; along the axis there
// is no colour and the background shows (here -1).
TEST(Environment, CylinderHeightAndAxis) {
    const Env e(R"({"type": "cylinder", "file": "sky.exr"})", 8, 8);
    EXPECT_EQ(e.at({1, 0.01f, -0.01f}).y, 3.0f);   // t just over 1/2: row 3 from the top
    EXPECT_EQ(e.at({1, -0.01f, -0.01f}).y, 4.0f);  // just under: row 4
    EXPECT_EQ(e.at({0.2f, 0.98f, -0.01f}).y, 0.0f);
    EXPECT_EQ(e.at({0, 1, 0}), glm::vec3(-1.0f));
    EXPECT_EQ(e.at({0, -1, 0}), glm::vec3(-1.0f));
}

// Six faces: each direction reads its own face's image (the z channel), at the texel its
// face-local coordinates give; the front face (-z) seen from inside is not mirrored.
TEST(Environment, CubeFacesReadTheirImages) {
    const Env e(R"({"type": "cube", "faces": {"+x": "f0.exr", "+y": "f1.exr", "-z": "f2.exr",
                   "-x": "f3.exr", "-y": "f4.exr", "+z": "f5.exr"}})",
                4, 4);
    EXPECT_EQ(e.at({1, 0, 0}).z, 0.0f);
    EXPECT_EQ(e.at({0, 1, 0}).z, 1.0f);
    EXPECT_EQ(e.at({0, 0, -1}).z, 2.0f);
    EXPECT_EQ(e.at({-1, 0, 0}).z, 3.0f);
    EXPECT_EQ(e.at({0, -1, 0}).z, 4.0f);
    EXPECT_EQ(e.at({0, 0, 1}).z, 5.0f);
    const glm::vec3 right = e.at({0.9f, 0.9f, -1});  // up and to the right of the front face
    EXPECT_EQ(right.x, 3.0f);
    EXPECT_EQ(right.y, 0.0f);
    const glm::vec3 left = e.at({-0.9f, -0.9f, -1});
    EXPECT_EQ(left.x, 0.0f);
    EXPECT_EQ(left.y, 3.0f);
}

// A cross: 4 x 3 cells of 2 x 2 texels; the front face is the cell in column 1, middle row.
TEST(Environment, CubeCrossCells) {
    const Env e(R"({"type": "cube", "file": "cross.exr"})", 8, 6);
    const glm::vec3 front = e.at({0.5f, 0.5f, -1});
    EXPECT_EQ(front.x, 3.0f);
    EXPECT_EQ(front.y, 2.0f);
    EXPECT_EQ(e.at({1, -0.5f, -0.5f}).x, 4.0f);  // +x: cell column 2, its left half towards -z
    EXPECT_EQ(e.at({1, -0.5f, 0.5f}).x, 5.0f);
    EXPECT_EQ(e.at({0.5f, 1, -0.5f}).y, 1.0f);  // +y: above the front cell
    EXPECT_EQ(e.at({0.5f, -1, -0.5f}).y, 4.0f);
    EXPECT_EQ(e.at({0.5f, 0.5f, 1}).x, 6.0f);  // +z (back): column 3, mirrored x
}

// The footprint the lookup hands to the image pattern is the derivative of the mapping: a
// central difference of the image point over a small step of the direction, for each layout,
// near the cube's edges too.
TEST(Environment, FootprintIsTheMappingsDerivative) {
    IndexTextures tex(8, 6);  // 4:3, as a cube cross must be
    for (const char* json :
         {R"({"type": "sphere", "file": "a.exr"})", R"({"type": "cylinder", "file": "a.exr"})",
          R"({"type": "cube", "file": "a.exr"})",
          R"({"type": "cube", "faces": {"+x": "f0.exr", "+y": "f1.exr",
                                 "-z": "f2.exr", "-x": "f3.exr", "-y": "f4.exr", "+z": "f5.exr"}})"}) {
        const Scene s = load(json);
        const EnvironmentLookup env(*s.environment, Registry::global(), &tex, glm::dvec3(0.0));
        for (const glm::dvec3 d0 : {glm::dvec3(0.3, 0.4, -0.8), glm::dvec3(0.9, -0.2, 0.88),
                                    glm::dvec3(-0.5, 0.7, 0.2)}) {
            const glm::dvec3 d = glm::normalize(d0);
            const glm::dvec3 step = 1e-3 * glm::normalize(glm::cross(d, glm::dvec3(0.2, 1, 0.1)));
            int image = 0, a = 0, b = 0;
            const PatternPoint pp = env.image_point(d, step, glm::dvec3(0.0), image);
            const PatternPoint pa = env.image_point(d + 1e-3 * step, {}, {}, a);
            const PatternPoint pb = env.image_point(d - 1e-3 * step, {}, {}, b);
            ASSERT_EQ(a, b);
            const glm::dvec3 fd = (pa.q - pb.q) / 2e-3;
            EXPECT_NEAR(glm::length(pp.dqdx - fd), 0.0, 1e-6 * (1 + glm::length(fd))) << json;
            EXPECT_EQ(pp.dqdy, glm::dvec3(0.0));
        }
    }
}

// A scene of nothing but the map renders the map: each pixel the texel its camera ray reads;
// with "background": false the camera sees the background colour instead.
TEST(Environment, CameraRaysSeeTheMapUnlessTold) {
    IndexTextures tex(16, 8);
    const std::string scene = R"({"image": {"width": 8, "height": 6}, "background": [0.5, 0.5, 0.5],
        "camera": {"location": [0, 0, 0], "look_at": [0, 0, -1], "angle": 60},
        "environment": {"type": "sphere", "file": "a.exr")";
    RenderOptions o;
    o.textures = &tex;
    const Image seen = render(load_scene_text(scene + "}}", "/mem/s.json"), o);
    // Pixel (4, 3) looks just right of -z: s just under 1/4 (seen from inside, s grows to the
    // left), column 3 of 16; pixel (3, 3) just left of it, column 4.
    EXPECT_EQ(seen.at(4, 3).x, 3.0f);
    EXPECT_EQ(seen.at(3, 3).x, 4.0f);
    const Image plain =
        render(load_scene_text(scene + ", \"background\": false}}", "/mem/s.json"), o);
    EXPECT_EQ(plain.at(4, 3), glm::vec3(0.5f));
}

// The export: one sky_sphere per layout, the conventions of environment_mapping.h, and
// no_reflection on every object in classic mode.
TEST(Environment, ExportsASkySphere) {
    const auto pov = [](const std::string& env, const std::string& extra = "") {
        return export_povray(load_scene_text(
            "{\"environment\": " + env + ", \"materials\": {\"m\": {\"lambert\": {\"kd\": 0.5}" +
                extra + "}}, \"objects\": [{\"type\": \"sphere\", \"material\": \"m\"}]}",
            "/mem/s.json"));
    };
    const std::string sphere = pov(R"({"type": "sphere", "file": "a.png", "filter": "bilinear"})");
    EXPECT_NE(sphere.find("sky_sphere {\n  pigment { image_map { png \"/mem/a.png\" gamma srgb "
                          "map_type 1 interpolate 2 } }"),
              std::string::npos)
        << sphere;
    EXPECT_EQ(sphere.find("no_reflection"), std::string::npos);
    EXPECT_NE(pov(R"({"type": "cylinder", "file": "a.png"})")
                  .find("map_type 2 } scale <1, 2, 1> translate <0, -1, 0> }"),
              std::string::npos);
    EXPECT_NE(pov(R"({"type": "cube", "file": "a.png"})").find("map_type 0 } warp { cubic } }"),
              std::string::npos);
    const std::string faces =
        pov(R"({"type": "cube", "faces": {"+x": "px.png", "-x": "nx.png", "+y": "py.png",
                "-y": "ny.png", "+z": "pz.png", "-z": "nz.png"}})");
    // POV-Ray's cubic order +x, +y, +z', -x, -y, -z': Specula's +x, +y, -z, -x, -y, +z.
    const std::size_t px = faces.find("px.png"), py = faces.find("py.png"),
                      nz = faces.find("nz.png"), nx = faces.find("nx.png"),
                      ny = faces.find("ny.png"), pz = faces.find("pz.png");
    EXPECT_TRUE(px < py && py < nz && nz < nx && nx < ny && ny < pz) << faces;
    EXPECT_NE(faces.find("pigment { cubic"), std::string::npos);
    EXPECT_NE(faces.find("map_type 0 once } scale <0.25, 0.333333"), std::string::npos) << faces;
    const std::string classic = pov(R"({"type": "sphere", "file": "a.png", "mode": "classic"})");
    EXPECT_NE(classic.find("texture { M_m } no_reflection"), std::string::npos) << classic;
    const std::string off = pov(R"({"type": "sphere", "file": "a.png", "background": false})");
    // The background box: twelve triangles, hidden from mirror rays and shadows, emissive; a
    // transparent material is exported as well.
    EXPECT_NE(off.find("mesh {\n  triangle {"), std::string::npos) << off;
    EXPECT_NE(off.find("emission 1 } }\n  no_reflection no_shadow\n}"), std::string::npos) << off;
    std::size_t triangles = 0;
    for (std::size_t at = off.find("triangle {"); at != std::string::npos;
         at = off.find("triangle {", at + 1))
        ++triangles;
    EXPECT_EQ(triangles, 12u);
    EXPECT_NE(pov(R"({"type": "sphere", "file": "a.png", "background": false})",
                  ", \"transparent\": {\"transmit\": 0.5}")
                  .find("mesh {"),
              std::string::npos);
}

}  // namespace
}  // namespace specula
