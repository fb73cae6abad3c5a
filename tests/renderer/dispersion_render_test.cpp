// SPDX-License-Identifier: Apache-2.0
// Dispersion through the tracer: white light split into bands where it enters a dispersing
// solid, each band refracted on without splitting again, and a split beyond the critical
// angle (the camera inside the glass), where POV-Ray keeps the filter and the surface's own
// mirror; a layered material's dispersion is its interior's; the specialised and the
// all-stages plans agree to the bit.
#include <gtest/gtest.h>

#include "materials/model/dispersion.h"
#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// The mean of n bands' hues, summed as the tracer sums them (for light of colour c).
glm::vec3 split_of(const glm::vec3& c, int n) {
    glm::vec3 sum(0.0f);
    for (int i = 0; i < n; ++i)
        sum += c * band_hue(spectral_band(i, n));
    return sum / float(n);
}

// A clear slab (z from -3 to -2) seen head-on through a narrow camera, against a white
// background: every band crosses both faces at normal incidence and reaches the background.
Scene slab(double dispersion, int samples) {
    CameraDesc cam = looking_at({0, 0, 0}, {0, 0, -1}, 1);
    return SceneBuilder()
        .image(3, 3)
        .camera(cam)
        .background({1, 1, 1})
        .material("glass", Material::none()
                               .ior(1.5)
                               .dispersion(dispersion, samples)
                               .term("transparent", {{"transmit", 1.0}}))
        .box({-5, -5, -3}, {5, 5, -2}, "glass")
        .build();
}

TEST(DispersionRender, WhiteLightSplitsOnceIntoItsBands) {
    for (int n : {2, 3, 7}) {
        RenderStats stats;
        const Image img = render(slab(1.15, n), {.threads = 1}, &stats);
        const glm::vec3 want = split_of(glm::vec3(1.0f), n);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x) {
                const glm::vec3 got = img.at(x, y);
                EXPECT_EQ(got, want) << x << "," << y << ", " << n << " bands";
            }
        // n bands into the slab, each leaving it as one ray: a band does not split again.
        EXPECT_EQ(stats.secondary_rays, 9u * 2u * unsigned(n)) << n << " bands";
    }
    RenderStats plain;
    const Image none = render(slab(1.0, 7), {.threads = 1}, &plain);
    EXPECT_EQ(none.at(1, 1), glm::vec3(1.0f));
    EXPECT_EQ(plain.secondary_rays, 9u * 2u);
    EXPECT_FALSE(plain.plan.dispersion);
}

TEST(DispersionRender, ALayeredMaterialsDispersionIsItsInteriors) {
    // The same slab, its glass a layered material whose one layer lets everything through.
    CameraDesc cam = looking_at({0, 0, 0}, {0, 0, -1}, 1);
    const Scene layered =
        SceneBuilder()
            .image(3, 3)
            .camera(cam)
            .background({1, 1, 1})
            .material("clear", Material::none().term("transparent", {{"transmit", 1.0}}))
            .material("glass", Material::none().layers({"clear"}).ior(1.5).dispersion(1.15, 5))
            .box({-5, -5, -3}, {5, 5, -2}, "glass")
            .build();
    EXPECT_EQ(render(layered, {.threads = 1}).at(1, 1), split_of(glm::vec3(1.0f), 5));
}

// The camera inside a dispersing box, its centre ray meeting the face x = 1 at 80 degrees,
// beyond every band's critical angle; the reflected ray reaches an opaque sphere lit by the
// ambient light alone. The face filters by C and has a mirror of 0.3.
Scene inside_box(double dispersion) {
    const double a = 80.0 * 3.14159265358979323846 / 180.0;
    CameraDesc cam = looking_at({0, 0, 0}, {std::cos(a), 0, -std::sin(a)}, 0.5);
    return SceneBuilder()
        .image(3, 3)
        .camera(cam)
        .material("glass", Material::none()
                               .color({1.0, 0.5, 0.25})
                               .ior(1.5)
                               .dispersion(dispersion, 5)
                               .term("transparent", {{"filter", 1.0}, {"transmit", 0.0}})
                               .term("mirror", {{"kr", glm::dvec3(0.3)}}))
        .material(
            "lamp",
            Material::none().color({0.2, 0.4, 0.6}).term("ambient", {{"ka", glm::dvec3(1.0)}}))
        .box({-1, -1, -10}, {1, 1, 1}, "glass")
        .sphere({0.5, 0, -7.5}, 0.5, "lamp")
        .build();
}

TEST(DispersionRender, ASplitBeyondTheCriticalAngleIsFilteredAndMirrored) {
    const glm::vec3 lamp(0.2f, 0.4f, 0.6f), filter(1.0f, 0.5f, 0.25f);
    // Without dispersion: total internal reflection, unfiltered, replacing the mirror.
    const glm::vec3 plain = render(inside_box(1.0), {.threads = 1}).at(1, 1);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(plain[c], lamp[c], 1e-6) << c;
    // Split: each band is totally reflected, bringing the white ray's reflection, weighed by its
    // hue and filtered; the surface's mirror is added as well (POV-Ray skips it only when the
    // whole ray is reflected).
    const glm::vec3 split = render(inside_box(1.1), {.threads = 1}).at(1, 1);
    const glm::vec3 want = 0.3f * lamp + filter * split_of(lamp, 5);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(split[c], want[c], 1e-6) << c;
}

TEST(DispersionRender, TheSpecialisedPlanTracesTheSameBands) {
    for (const Scene& s : {slab(1.3, 3), inside_box(1.2)}) {
        const Image a = render(s, {.threads = 1});
        const Image b = render(s, {.threads = 1, .specialize = false});
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x)
                EXPECT_EQ(a.at(x, y), b.at(x, y)) << x << "," << y;
    }
}

}  // namespace
}  // namespace specula
