// SPDX-License-Identifier: Apache-2.0
// The cost of Specula's procedural texturing: one evaluation of the gradient noise and of its
// turbulence (ns each), the same for POV-Ray's noise and turbulence and for POV-Ray's crackle,
// and a whole render with procedural materials against the same scene with plain colours.
//   build/bin/specula_bench --benchmark_filter='Noise|Turbulence|Crackle|Procedural|PlainColours'
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "materials/mapping/noise.h"
#include "materials/mapping/pov_crackle.h"
#include "materials/mapping/pov_noise.h"
#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// Points spread over many lattice cells, so the hash and the fade see varied input.
const std::vector<glm::dvec3>& points() {
    static const std::vector<glm::dvec3> pts = [] {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> u(-50, 50);
        std::vector<glm::dvec3> p(4096);
        for (glm::dvec3& q : p)
            q = {u(rng), u(rng), u(rng)};
        return p;
    }();
    return pts;
}

// Per evaluation: the reported time is per noise call.
void BM_GradientNoise(benchmark::State& state) {
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(gradient_noise(pts[i]));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_GradientNoise);

// Scalar turbulence with `range(0)` octaves: about that many noise calls.
void BM_Turbulence(benchmark::State& state) {
    const Turbulence t{int(state.range(0)), 0.5, 2};
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(t.scalar(pts[i]));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_Turbulence)->Arg(1)->Arg(6);

void BM_Granite(benchmark::State& state) {
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(granite(pts[i]));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_Granite);

// POV-Ray's noise over a stand-in table: its cost does not depend on the constants (the table
// is measured from POV-Ray at run time, validation/pov_noise_table.h, which this program does
// not run), so any 267 numbers time it faithfully.
const PovNoise& pov_noise() {
    static const PovNoise n = [] {
        PovNoiseTable t{};
        std::mt19937_64 rng(2);
        std::uniform_real_distribution<double> u(-1, 1);
        for (double& e : t)
            e = u(rng);
        return PovNoise(t);
    }();
    return n;
}

// POV-Ray's Noise for generator `range(0)` (1, 2, or 3: Perlin's improved noise).
void BM_PovNoise(benchmark::State& state) {
    const int g = int(state.range(0));
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(pov_noise().noise(pts[i], g));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_PovNoise)->Arg(1)->Arg(2)->Arg(3);

// POV-Ray's scalar Turbulence (generator 2) and its vector DTurbulence, `range(0)` octaves.
void BM_PovTurbulence(benchmark::State& state) {
    const PovTurbulence t{int(state.range(0)), 0.5, 2};
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(pov_noise().turbulence(pts[i], t, 2));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_PovTurbulence)->Arg(1)->Arg(6);

void BM_PovDTurbulence(benchmark::State& state) {
    const PovTurbulence t{int(state.range(0)), 0.5, 2};
    const std::vector<glm::dvec3>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(pov_noise().dturbulence(pts[i], t));
        i = (i + 1) % pts.size();
    }
}
BENCHMARK(BM_PovDTurbulence)->Arg(1)->Arg(6);

// POV-Ray's crackle with metric `range(0)` (2 Euclidean, 3 through pow) per evaluation: 81
// candidate distances. With `range(1)` 0 every point lies in another unit cube, so each call
// also places the 81 random points around it; with 1 the points walk through one cube, as
// neighbouring pixels do, and the points placed for the last cube serve again.
void BM_PovCrackle(benchmark::State& state) {
    PovCrackle c;
    c.metric = double(state.range(0));
    const bool coherent = state.range(1) != 0;
    const std::vector<glm::dvec3>& pts = points();
    std::vector<glm::dvec3> walk(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k)
        walk[k] = glm::dvec3(3.5) + 0.001 * pts[k];  // within the cube [3, 4)^3
    const std::vector<glm::dvec3>& at = coherent ? walk : pts;
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(c.value(at[i], nullptr, 2));
        i = (i + 1) % at.size();
    }
}
BENCHMARK(BM_PovCrackle)->Args({2, 0})->Args({2, 1})->Args({3, 1});

// The showcase's materials (validation/suite/proc_showcase) against plain colours on the same
// objects: what procedural texturing adds to a render.
Scene showcase(bool procedural) {
    const std::vector<std::pair<double, glm::dvec3>> marble = {
        {0, {0.92, 0.9, 0.86}}, {0.6, {0.75, 0.72, 0.7}}, {1, {0.12, 0.1, 0.12}}};
    auto mat = [&](PatternRef p, const glm::dvec3& plain) {
        return procedural ? Material::phong().color(p).ks(0.3).ns(40)
                          : Material::phong().color(plain).ks(0.3).ns(40);
    };
    return SceneBuilder()
        .image(320, 240)
        .camera(looking_at({0.5, 2.8, 7.5}, {0, 0.8, 0}, 45))
        .point_light({4, 8, 5}, {1, 1, 1})
        .material("floor", mat(bind("wood")
                                   .param("turbulence", 0.08)
                                   .scale({0.25, 0.25, 4})
                                   .color_map({{0, {0.8, 0.55, 0.3}}, {1, {0.35, 0.18, 0.08}}}),
                               {0.6, 0.4, 0.2}))
        .material(
            "marble",
            mat(bind("marble").param("turbulence", 1.4).scale({0.5, 0.5, 0.5}).color_map(marble),
                {0.8, 0.8, 0.8}))
        .material("leaves", mat(bind("noise")
                                    .param("turbulence", 0.5)
                                    .param("octaves", 3.0)
                                    .scale({0.25, 0.25, 0.25})
                                    .color_map({{0, {0.02, 0.12, 0.02}}, {1, {0.9, 0.85, 0.3}}}),
                                {0.2, 0.5, 0.1}))
        .material("granite", mat(bind("granite").color_map(marble), {0.5, 0.5, 0.5}))
        .plane({0, 1, 0}, 0, "floor")
        .sphere({-1.5, 0.9, 0.3}, 0.9, "marble")
        .sphere({0.4, 0.8, -0.6}, 0.8, "leaves")
        .sphere({2.0, 0.6, 0.6}, 0.6, "granite")
        .build();
}

void run(benchmark::State& state, const Scene& scene) {
    RenderOptions o;
    o.threads = 1;
    RenderStats stats;
    for (auto _ : state)
        benchmark::DoNotOptimize(render(scene, o, &stats));
    state.counters["ns/ray"] =
        benchmark::Counter(double(stats.camera_rays) * state.iterations(),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ProceduralMaterials(benchmark::State& s) {
    run(s, showcase(true));
}
void BM_PlainColours(benchmark::State& s) {
    run(s, showcase(false));
}
BENCHMARK(BM_ProceduralMaterials)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PlainColours)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace specula
