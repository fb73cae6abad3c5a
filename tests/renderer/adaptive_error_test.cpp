// SPDX-License-Identifier: Apache-2.0
// Adaptive sampling's error estimate bounds the error it reaches: on the benchmark scenes,
// small, rendered to an error target, the RMSE measured against a high-spp reference (of
// another seed, so that it shares no sample with the render) is at most the render's own
// estimate, which is at most the target; and an image that stops at its first pass, what an
// estimator that always answers "converged" would give, is above the target.
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/render.h"
#include "sceneio/scene_json.h"
#include "sceneio/scene_overrides.h"

namespace specula {
namespace {

// 96 x 54: a tenth of the size of the benchmark's quick look, so the five scenes, each with
// its reference, render in seconds.
constexpr int kWidth = 96, kHeight = 54;
// The reference: 256 samples, its own error several times below each target (each scene's
// 64-spp image is within 0.006 of it, deep_reflection's, 0.0026 or less the others').
constexpr int kReferenceSpp = 256;
// What the measured RMSE may reach, as a multiple of the estimate (itself at most the
// target). The estimate treats the samples as independent, and stratified samples converge
// faster, so the measured error is below it: 0.28 to 0.86 of it on these scenes when this
// test was written (combined_all's the closest, at about 5.5 spp). A factor of 1 is the claim
// itself, and tight enough that the first pass alone breaks it on every scene.
constexpr double kBound = 1.0;

struct Case {
    const char* scene;
    double target;  // where the first pass is still well above kBound x target
    // The first pass: 1, each pixel's centre (the default); 4, a first net (--spp 4), for a
    // scene with lines thinner than a pixel between its centres, which no centre sees.
    int first = 1;
};

Scene bench_scene(const std::string& name) {
    const std::string file =
        std::string(SPECULA_TEST_DIR) + "/../bench/scenes/" + name + "/scene.json";
    return load_scene_text(
        scene_text_with(file, {{"/image/width", kWidth}, {"/image/height", kHeight}}), file);
}

double rmse(const Image& a, const Image& b) {
    double sq = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        sq += double(a.rgb[i] - b.rgb[i]) * double(a.rgb[i] - b.rgb[i]);
    return std::sqrt(sq / double(a.rgb.size()));
}

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.scene << " at " << c.target << ", first pass " << c.first;
}

class AdaptiveError : public ::testing::TestWithParam<Case> {};

TEST_P(AdaptiveError, TheEstimateBoundsTheMeasuredError) {
    const Scene s = bench_scene(GetParam().scene);
    const double target = GetParam().target;
    RenderOptions ref;
    ref.spp = kReferenceSpp;
    ref.seed = 1;
    const Image truth = render(s, ref);

    RenderOptions o;
    o.spp = GetParam().first;
    o.error_target = target;
    o.max_spp = 256;
    RenderStats st;
    const Image img = render(s, o, &st);
    const double measured = rmse(img, truth);
    const double pixels = double(kWidth * kHeight);
    RecordProperty("measured_rmse", std::to_string(measured));
    RecordProperty("estimated_rmse", std::to_string(st.estimated_rmse));
    RecordProperty("mean_spp", std::to_string(double(st.samples) / pixels));
    EXPECT_LE(st.estimated_rmse, target);
    EXPECT_LE(measured, kBound * st.estimated_rmse)
        << "estimated " << st.estimated_rmse << ", " << double(st.samples) / pixels << " spp";
    // Adaptive: fewer samples than the cap everywhere would take.
    EXPECT_LT(double(st.samples), 0.5 * pixels * o.max_spp);

    // The first pass alone: the bound must reject it, or it proves nothing.
    o.max_spp = GetParam().first;
    const double first_pass = rmse(render(s, o), truth);
    EXPECT_GT(first_pass, kBound * target) << "the bound does not tell 4 spp from converged";
}

INSTANTIATE_TEST_SUITE_P(BenchScenes, AdaptiveError,
                         ::testing::Values(Case{"nine_spheres", 0.01},
                                           Case{"area_soft_shadows", 0.004},
                                           Case{"glass_refraction", 0.01},
                                           Case{"deep_reflection", 0.01, 4},
                                           Case{"combined_all", 0.01}),
                         [](const auto& info) { return std::string(info.param.scene); });

}  // namespace
}  // namespace specula
