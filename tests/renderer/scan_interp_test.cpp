// SPDX-License-Identifier: Apache-2.0
// The classic incremental interpolation (renderer/scan_interp.h) against values worked by
// hand, incremental against direct evaluation over long spans with the error bound stated,
// and the scanline rasterizer against the ray tracer on the same Gouraud and Phong meshes.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "materials/params/builder.h"
#include "renderer/render.h"
#include "renderer/scan_interp.h"
#include "support/input_error.h"

namespace specula {
namespace {

TEST(ScanInterp, EdgeAndSpanByHand) {
    // Edge (y1, I1) = (8, 0.9) to (y2, I2) = (2, 0.3): at y = 6, I = 0.9 (4/6) + 0.3 (2/6) = 0.7.
    EXPECT_NEAR(edge_value(6.0, 8.0, 0.9, 2.0, 0.3), 0.7, 1e-15);
    // The classic update down one line: I' = I + (I2 - I1)/(y1 - y2) = I - 0.1: 0.9, 0.8, 0.7.
    const double seed_step = (0.3 - 0.9) / (8.0 - 2.0);
    EXPECT_NEAR(0.9 + 2 * seed_step, 0.7, 1e-15);
    // The same edge walked with y growing (screen rows) from y = 2: +0.1 per row.
    Stepper<double> e = edge_stepper(2.5, 2.0, 0.3, 8.0, 0.9);
    EXPECT_NEAR(e.value, 0.35, 1e-15);
    EXPECT_NEAR(e.step, 0.1, 1e-15);
    for (int k = 0; k < 3; ++k)
        e.next();
    EXPECT_NEAR(e.value, edge_value(5.5, 8.0, 0.9, 2.0, 0.3), 1e-15);  // 0.65
    // A span from (xa, Ia) = (1, 0.7) to (xb, Ib) = (11, 0.2): -0.05 per pixel, 0.5 at x = 5.
    Stepper<double> s = edge_stepper(1.0, 1.0, 0.7, 11.0, 0.2);
    for (int x = 1; x < 5; ++x)
        s.next();
    EXPECT_NEAR(s.value, 0.5, 1e-15);
    // Phong: N = (y - y2)/(y1 - y2) N1 + (y1 - y)/(y1 - y2) N2 with N1 = +z at y1 = 4, N2 = +x
    // at y2 = 0; at y = 1, (0.75, 0, 0.25), renormalised (3, 0, 1)/sqrt(10).
    const glm::dvec3 n =
        glm::normalize(edge_value(1.0, 4.0, glm::dvec3(0, 0, 1), 0.0, glm::dvec3(1, 0, 0)));
    EXPECT_NEAR(n.x, 3 / std::sqrt(10.0), 1e-15);
    EXPECT_NEAR(n.z, 1 / std::sqrt(10.0), 1e-15);
}

// Incremental against direct over n steps: each addition rounds once, to half a unit in the
// last place of the running value, so |error| <= n * u * max|I| (u = 2^-24 in float, 2^-53 in
// double) plus n times the step's own rounding, together under n * 2u * max|I| here.
template <class T>
double worst_error(int n, double unit) {
    const double Ia = 0.1, Ib = 0.9;  // max |I| = 0.9
    Stepper<T> s = edge_stepper<T>(T(0), T(0), T(Ia), T(n), T(Ib));
    double worst = 0;
    for (int k = 0; k <= n; ++k, s.next())
        worst = std::max(worst, std::abs(double(s.value) - (Ia + (Ib - Ia) * k / n)));
    EXPECT_LE(worst, n * 2 * unit * 0.9) << n << " steps";
    return worst;
}

TEST(ScanInterp, IncrementalErrorGrowsAtMostLinearly) {
    for (const int n : {100, 1000, 10000, 100000}) {
        const double f = worst_error<float>(n, std::ldexp(1.0, -24));
        const double d = worst_error<double>(n, std::ldexp(1.0, -53));
        // Measured (x86-64): float 3e-8, 2.4e-7, 2.1e-6, 1.5e-5; double about 1e-16 .. 1e-13.
        RecordProperty("float_error_" + std::to_string(n), std::to_string(f));
        RecordProperty("double_error_" + std::to_string(n), std::to_string(d));
    }
}

// A UV sphere, and for Gouraud (which has no shadows) a torus, which shadows itself.
Scene meshes(const std::string& shading) {
    SceneBuilder b;
    b.image(96, 72)
        .camera(looking_at({0, 1.5, 5}, {0, 0.7, 0}, 45))
        // Near the camera, so that the terminator (where the ray tracer's shadow rays meet the
        // faceted mesh itself, and the rasterizer has no shadows) stays out of view.
        .point_light({0.5, 2, 5}, {1, 1, 1})
        .material("red", Material::phong().color({0.9, 0.2, 0.1}).ka(0.15).kd(0.7).ks(0.6).ns(40))
        .object("mesh",
                {{"source", std::string("uv_sphere")},
                 {"segments", 24.0},
                 {"rings", 12.0},
                 {"shading", shading}},
                "red")
        .place(Placement().translate({-0.9, 0.8, 0}));
    if (shading != "gouraud") return b.build();
    return b
        .object("mesh",
                {{"source", std::string("torus")},
                 {"radius", 0.7},
                 {"minor_radius", 0.25},
                 {"shading", shading}},
                "red")
        .place(Placement().rotate({60, 0, 0}).translate({1.1, 0.8, -0.5}))
        .build();
}

// Mean |a - b| over the pixels both cover (either non-black), and how many only one covers.
std::pair<double, int> compare(const Image& a, const Image& b) {
    double sum = 0;
    int n = 0, one = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec3 p = a.at(x, y), q = b.at(x, y);
            const bool pa = p != glm::vec3(0.0f), qb = q != glm::vec3(0.0f);
            if (pa != qb) ++one;
            if (!pa || !qb) continue;
            sum += (std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b)) / 3;
            ++n;
        }
    return {n ? sum / n : 0.0, one};
}

TEST(Scanline, MatchesTheRayTracerWherePerspectiveCorrect) {
    for (const char* shading : {"gouraud", "phong"}) {
        const Scene scene = meshes(shading);
        RenderOptions ray, scan, correct;
        scan.renderer = correct.renderer = RendererKind::Scanline;
        correct.perspective_correct = true;
        // The ray tracer's Phong has shadows and the rasterizer has not: a lone convex mesh.
        const Image traced = render(scene, ray), screen = render(scene, scan),
                    exact = render(scene, correct);
        const auto [pc_err, pc_edge] = compare(traced, exact);
        const auto [ss_err, ss_edge] = compare(traced, screen);
        // The same coverage rule (pixel centres) and the same interpolation: what remains is
        // float against double, ties at edges and, for Phong, a few pixels where the ray
        // tracer's shadow rays still meet the faceted sphere near its terminator.
        EXPECT_LT(pc_err, std::string(shading) == "gouraud" ? 1e-5 : 1e-4) << shading;
        RecordProperty(std::string(shading) + "_perspective_correct", std::to_string(pc_err));
        RecordProperty(std::string(shading) + "_screen_space", std::to_string(ss_err));
        std::printf(
            "%s: |ray traced - scanline| mean %.3g perspective-correct, %.3g screen-space; "
            "%d and %d pixels covered by one only\n",
            shading, pc_err, ss_err, pc_edge, ss_edge);
        EXPECT_LE(pc_edge, 4) << shading;
        // Screen-space interpolation differs, but not by much on triangles this small.
        EXPECT_GT(ss_err, pc_err) << shading;
        EXPECT_LT(ss_err, 2e-2) << shading;
    }
}

TEST(Scanline, RefusesWhatItCannotDraw) {
    const Scene scene =
        SceneBuilder().material("m", Material::lambert()).sphere({0, 0, -3}, 1, "m").build();
    RenderOptions o;
    o.renderer = RendererKind::Scanline;
    EXPECT_NE(testing::input_error([&] { render(scene, o); }).find("draws meshes only"),
              std::string::npos);
}

}  // namespace
}  // namespace specula
