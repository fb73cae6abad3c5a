// SPDX-License-Identifier: Apache-2.0
// Native renderer throughput, and "skip what a scene does not need": the same Lambert-only
// scene rendered with the specialised plan and with every stage forced on.
//   build/bin/specula_bench --benchmark_filter=Lambert
#include <benchmark/benchmark.h>

#include "materials/builder.h"
#include "renderer/render.h"

namespace specula {
namespace {

// Lambert-only spheres under shadowless lights: the specialised plan needs no shadow rays.
Scene lambert_scene(bool shadows) {
    SceneBuilder b;
    b.image(320, 240)
        .camera({.location = {0, 2, 9}, .look_at = {0, 0.5, 0}, .angle = 50})
        .point_light({4, 6, 5}, {1, 1, 1}, shadows)
        .point_light({-5, 4, 3}, {0.4, 0.4, 0.5}, shadows)
        .material("m", Material::lambert().color({0.8, 0.6, 0.4}))
        .plane({0, 1, 0}, 0, "m");
    for (int i = 0; i < 5; ++i)
        b.sphere({-4.0 + 2.0 * i, 0.8, 0}, 0.8, "m");
    return b.build();
}

Scene phong_scene() {
    SceneBuilder b;
    b.image(320, 240)
        .camera({.location = {0, 2, 9}, .look_at = {0, 0.5, 0}, .angle = 50})
        .point_light({4, 6, 5}, {1, 1, 1})
        .material("m", Material::phong().color({0.8, 0.6, 0.4}).ks(0.5).ns(40))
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

void BM_LambertSpecialized(benchmark::State& s) {
    run(s, lambert_scene(false), true);
}
void BM_LambertAllStages(benchmark::State& s) {
    run(s, lambert_scene(false), false);
}
void BM_PhongShadowed(benchmark::State& s) {
    run(s, phong_scene(), true);
}

BENCHMARK(BM_LambertSpecialized)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LambertAllStages)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PhongShadowed)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace specula

BENCHMARK_MAIN();
