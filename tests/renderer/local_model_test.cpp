// SPDX-License-Identifier: Apache-2.0
// The renderer shades by the local model the property tests prove (materials/model/local_model.h):
// a probe term records the surface point each hit reaches the light loop with, and the model
// evaluated directly at that point, with the scene's own compiled material and lights, must give
// the rendered pixel to the bit. A term, light or order of summation that differs between the
// two paths fails here.
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "materials/model/builtin.h"
#include "materials/model/local_model.h"
#include "materials/params/builder.h"
#include "renderer/render.h"
#include "support/registry.h"

namespace specula {
namespace {

// The surface points the probe saw, in the order the renderer prepared them.
std::vector<SurfacePoint>& seen() {
    static std::vector<SurfacePoint> points;
    return points;
}

// Adds a small colour of its own, so that it is part of the sum it observes.
class ProbeTerm final : public TermOf<ProbeTerm> {
  public:
    explicit ProbeTerm(const ParamSet&) {}
    template <class SP>
    void prepare_at(SP& sp) const {
        if constexpr (std::is_same_v<SP, SurfacePoint>) seen().push_back(sp);
    }
    template <class SP, class T = typename SP::Scalar>
    Vec3T<T> ambient_at(const SP& sp, const Vec3T<T>& Ia) const {
        return T(0.01) * Ia * sp.base;
    }
};

const PluginInfo& probe_info() {
    static const PluginInfo i{.kind = PluginKind::Term,
                              .name = "probe",
                              .summary = "records the points it is prepared at",
                              .doc = "test only",
                              .schema = {},
                              .needs = Need::AmbientLight};
    return i;
}

// The scene rendered on one thread with the probe's record cleared first.
Image probed_render(const Scene& scene, const Registry& reg, bool specialize) {
    seen().clear();
    RenderOptions opts;
    opts.threads = 1;
    opts.specialize = specialize;
    return render(scene, opts, nullptr, reg);
}

std::vector<std::unique_ptr<Light>> scene_lights(const Scene& scene, const Registry& reg) {
    std::vector<std::unique_ptr<Light>> lights;
    for (const PluginUse& l : scene.lights)
        lights.push_back(reg.find<LightPlugin>(l.type)->create(l.params));
    return lights;
}

// Four pixels of a sphere under two point lights (one behind it for some pixels) and a
// directional one, the camera at the origin so that render space is the scene's own.
Scene probe_scene(const Registry& reg) {
    CameraDesc cam;
    cam.location = {0, 0, 0};
    cam.look_at = {0, 0, -4};
    cam.angle = 20;
    return SceneBuilder(reg)
        .image(2, 2)
        .camera(cam)
        .ambient_light({0.3, 0.4, 0.5})
        .point_light({2, 3, 1}, {0.9, 0.8, 0.7})
        .point_light({0.5, -1, -9}, {0.4, 0.6, 0.2})
        .directional_light({-1, -2, -1}, {0.3, 0.3, 0.3}, true)
        .material("m", Material::none()
                           .color({0.8, 0.5, 0.3})
                           .term("probe", {})
                           .term("ambient", {{"ka", 0.2}})
                           .term("lambert", {{"kd", 0.7}})
                           .term("phong", {{"ks", 0.6}, {"ns", 25.0}}))
        .sphere({0, 0, -4}, 1.2, "m")
        .build();
}

TEST(LocalModel, TheRendererShadesByTheModelTheTestsCall) {
    const Registry reg =
        testing::builtins_with({std::make_shared<NativePlugin<TermPlugin, ProbeTerm>>(probe_info)});
    const Scene scene = probe_scene(reg);
    for (const bool specialize : {true, false}) {
        const Image img = probed_render(scene, reg, specialize);
        ASSERT_EQ(seen().size(), 4u) << "one hit per pixel";

        const CompiledMaterial m =
            CompiledMaterial::compile(scene.materials[0], reg, scene, nullptr);
        const auto lights = scene_lights(scene, reg);
        // The tiles' rays go row by row; the probe saw them in that order.
        for (int i = 0; i < 4; ++i) {
            SurfacePoint sp = seen()[std::size_t(i)];
            sp.inputs = m.record.data();
            const glm::vec3 model = shade_point(m, sp, lights, glm::vec3(scene.ambient_light));
            const glm::vec3 pixel = img.at(i % 2, i / 2);
            EXPECT_EQ(0, std::memcmp(&model, &pixel, sizeof model))
                << "pixel " << i << (specialize ? "" : " (--no-specialize)") << ": model ("
                << model.x << ", " << model.y << ", " << model.z << "), rendered (" << pixel.x
                << ", " << pixel.y << ", " << pixel.z << ")";
        }
    }
}

// A layered material (materials/model/layers.h): each hit's pixel is its top layer's model
// plus the lower layer's times what the top lets through, to the bit. The probe sees the
// batch's tops, then their lower layers, in the order the renderer prepares them.
TEST(LocalModel, ALayeredPixelIsTheTopPlusTheLowerThroughTheTop) {
    const Registry reg =
        testing::builtins_with({std::make_shared<NativePlugin<TermPlugin, ProbeTerm>>(probe_info)});
    CameraDesc cam;
    cam.location = {0, 0, 0};
    cam.look_at = {0, 0, -4};
    cam.angle = 20;
    const Scene scene =
        SceneBuilder(reg)
            .image(2, 2)
            .camera(cam)
            .ambient_light({0.3, 0.4, 0.5})
            .point_light({2, 3, 1}, {0.9, 0.8, 0.7})
            .material("under", Material::none()
                                   .color({0.8, 0.5, 0.3})
                                   .term("probe", {})
                                   .term("ambient", {{"ka", 0.2}})
                                   .term("lambert", {{"kd", 0.7}}))
            .material("over", Material::none()
                                  .color({0.2, 0.4, 0.9})
                                  .term("probe", {})
                                  .term("lambert", {{"kd", 0.5}})
                                  .term("phong", {{"ks", 0.6}, {"ns", 25.0}})
                                  .term("transparent", {{"filter", 0.5}, {"transmit", 0.2}}))
            .material("layered", Material::none().layers({"under", "over"}))
            .sphere({0, 0, -4}, 1.2, "layered")
            .build();
    for (const bool specialize : {true, false}) {
        const Image img = probed_render(scene, reg, specialize);
        ASSERT_EQ(seen().size(), 8u) << "two layers per pixel";
        const CompiledMaterial under =
            CompiledMaterial::compile(scene.materials[0], reg, scene, nullptr);
        const CompiledMaterial over =
            CompiledMaterial::compile(scene.materials[1], reg, scene, nullptr);
        const auto lights = scene_lights(scene, reg);
        const glm::vec3 Ia(scene.ambient_light);
        for (int i = 0; i < 4; ++i) {
            SurfacePoint top = seen()[std::size_t(i)];
            SurfacePoint low = seen()[std::size_t(4 + i)];
            top.inputs = over.record.data();
            low.inputs = under.record.data();
            glm::vec3 model = shade_point(over, top, lights, Ia);
            model += top.transmission * shade_point(under, low, lights, Ia);
            const glm::vec3 pixel = img.at(i % 2, i / 2);
            EXPECT_EQ(0, std::memcmp(&model, &pixel, sizeof model))
                << "pixel " << i << (specialize ? "" : " (--no-specialize)") << ": model ("
                << model.x << ", " << model.y << ", " << model.z << "), rendered (" << pixel.x
                << ", " << pixel.y << ", " << pixel.z << ")";
        }
    }
}

}  // namespace
}  // namespace specula
