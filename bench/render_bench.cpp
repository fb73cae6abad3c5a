// SPDX-License-Identifier: Apache-2.0
// Native renderer throughput, and "skip what a scene does not need": the same Lambert-only
// scene rendered with the specialised plan and with every stage forced on.
//   build/bin/specula_bench --benchmark_filter=Lambert
#include <benchmark/benchmark.h>

#include "materials/params/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// Spheres on a floor under two shadow-casting lights, with one material.
Scene spheres(const Material& m, bool shadows) {
    SceneBuilder b;
    b.image(320, 240)
        .camera(looking_at({0, 2, 9}, {0, 0.5, 0}, 50))
        .point_light({4, 6, 5}, {1, 1, 1}, shadows)
        .point_light({-5, 4, 3}, {0.4, 0.4, 0.5}, shadows)
        .material("m", m)
        .plane({0, 1, 0}, 0, "m");
    for (int i = 0; i < 5; ++i)
        b.sphere({-4.0 + 2.0 * i, 0.8, 0}, 0.8, "m");
    return b.build();
}

void run(benchmark::State& state, const Scene& scene, bool specialize) {
    RenderOptions o;
    o.specialize = specialize;
    o.threads = int(state.range(0));
    RenderStats stats;
    for (auto _ : state)
        benchmark::DoNotOptimize(render(scene, o, &stats));
    state.counters["rays/s"] =
        benchmark::Counter(double(stats.camera_rays + stats.shadow_rays) * state.iterations(),
                           benchmark::Counter::kIsRate);
}

const Material kAmbient = Material::none().term("ambient").color({0.8, 0.6, 0.4});
const Material kLambert = Material::lambert().color({0.8, 0.6, 0.4});
const Material kPhong = Material::phong().color({0.8, 0.6, 0.4}).ks(0.5).ns(40);
// The Phong material with its colour on a checker and kd on a gradient: what a per-hit
// pattern evaluation (object-space point, two patterns, two map lookups) costs.
const Material kPhongPatterned =
    Material::phong()
        .color(bind("checker").scale({0.5, 0.5, 0.5}).colors({{0.8, 0.6, 0.4}, {0.2, 0.3, 0.6}}))
        .set("kd", bind("gradient")
                       .param("direction", glm::dvec3(1, 0, 0))
                       .param("frequency", 0.25)
                       .value_map({{0.0, 0.4}, {1.0, 0.8}}))
        .ks(0.5)
        .ns(40);

// Ambient-only materials need neither the light loop nor shadow rays: the specialised plan
// skips both, the all-stages plan (the off switch) pays for them. Same image either way.
void BM_AmbientSpecialized(benchmark::State& s) {
    run(s, spheres(kAmbient, true), true);
}
void BM_AmbientAllStages(benchmark::State& s) {
    run(s, spheres(kAmbient, true), false);
}
void BM_LambertShadowed(benchmark::State& s) {
    run(s, spheres(kLambert, true), true);
}
void BM_LambertShadowless(benchmark::State& s) {
    run(s, spheres(kLambert, false), true);
}
void BM_PhongShadowed(benchmark::State& s) {
    run(s, spheres(kPhong, true), true);
}
void BM_PhongPatterned(benchmark::State& s) {
    run(s, spheres(kPhongPatterned, true), true);
}

#define SPECULA_BENCH(fn) \
    BENCHMARK(fn)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()
SPECULA_BENCH(BM_AmbientSpecialized);
SPECULA_BENCH(BM_AmbientAllStages);
SPECULA_BENCH(BM_LambertShadowed);
SPECULA_BENCH(BM_LambertShadowless);
SPECULA_BENCH(BM_PhongShadowed);
SPECULA_BENCH(BM_PhongPatterned);

// The hot path against its visibility limit: the nine Phong spheres of
// bench/scenes/nine_spheres.json (at 480x270 here), rendered in full, and the same camera and
// shadow rays through Embree alone, 8-wide packets and single rays, with no shading.
Scene nine_spheres() {
    SceneBuilder b;
    b.image(480, 270)
        .camera(looking_at({0, 4, 9}, {0, 0.5, 0}, 50))
        .point_light({4, 7, 5}, {1, 1, 1}, true)
        .point_light({-5, 5, 4}, {0.4, 0.4, 0.5}, true)
        .material("m", kPhong)
        .material("floor", kLambert)
        .plane({0, 1, 0}, 0, "floor");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            b.sphere({-2.5 + 2.5 * i, 0.8, -2.5 + 2.5 * j}, 0.8, "m");
    return b.build();
}

void visibility(benchmark::State& state, bool packets) {
    const Scene scene = nine_spheres();
    RenderOptions o;
    o.threads = int(state.range(0));
    RenderStats stats;
    double traced = 0.0;
    for (auto _ : state) {
        trace_visibility(scene, o, packets, stats);
        traced += stats.seconds;
    }
    state.counters["rays/s"] = benchmark::Counter(double(stats.camera_rays + stats.shadow_rays) *
                                                  state.iterations() / traced);
}

void BM_NineSpheresRender(benchmark::State& s) {
    run(s, nine_spheres(), true);
}
void BM_NineSpheresVisibilityPackets(benchmark::State& s) {
    visibility(s, true);
}
void BM_NineSpheresVisibilitySingle(benchmark::State& s) {
    visibility(s, false);
}
SPECULA_BENCH(BM_NineSpheresRender);
SPECULA_BENCH(BM_NineSpheresVisibilityPackets);
SPECULA_BENCH(BM_NineSpheresVisibilitySingle);

}  // namespace
}  // namespace specula

BENCHMARK_MAIN();
