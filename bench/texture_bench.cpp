// SPDX-License-Identifier: Apache-2.0
// Texture filters, time against error: the aliasing case's receding checkerboard
// (validation/suite/tex_aliasing) rendered at 1 spp with each filter, its mean absolute error
// against a 16x16-supersampled ground truth reported beside its time, so the trade the filters
// make (aliasing, blur, cost) is a measured curve, not a claim. The same for the environment
// map's lookup (validation/suite/env_filtered): a lat-long checkerboard seen in a curved mirror,
// each filter over the reflected ray's footprint against supersampling.
//   build/bin/specula_texture_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "imaging/color.h"
#include "imaging/texture_cache.h"
#include "renderer/render.h"
#include "sceneio/scene_json.h"

namespace specula {
namespace {

const std::string kScene = SPECULA_SOURCE_DIR "/validation/suite/tex_aliasing/scene.json";
const char* kFilters[] = {"nearest", "bilinear", "bicubic", "mipmap", "anisotropic", "sat"};
constexpr int kTruthSpp = 256;

Scene with_filter(const std::string& filter) {
    std::ifstream in(kScene);
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json j = nlohmann::json::parse(text.str());
    j["materials"]["floor"]["color"]["filter"] = filter;
    return load_scene_text(j.dump(), kScene);
}

// One cache for every render of the run: the texture is read and its filters built once, so
// the benchmark times rendering, not file reading.
TextureCache& textures() {
    static TextureCache cache(ColorManager(SPECULA_OCIO_CONFIG));
    return cache;
}

// The ground truth, rendered once per run: point sampling supersampled, i.e. the texture's
// box integral over each pixel.
const Image& truth() {
    static const Image t = [] {
        RenderOptions o;
        o.spp = kTruthSpp;
        o.textures = &textures();
        return render(with_filter("nearest"), o);
    }();
    return t;
}

double mean_abs(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        sum += std::abs(double(a.rgb[i]) - double(b.rgb[i]));
    return sum / double(a.rgb.size());
}

// One benchmark row: `scene` rendered at `spp` on 2 threads, its error against `reference`
// reported beside the time. Shared by the texture and the environment benchmarks.
void render_against(benchmark::State& state, const Scene& scene, const Image& reference, int spp) {
    RenderOptions o;
    o.threads = 2;
    o.spp = spp;
    o.textures = &textures();
    Image img;
    for (auto _ : state)
        benchmark::DoNotOptimize(img = render(scene, o));
    state.counters["mean_abs_vs_truth"] = mean_abs(img, reference);
}

void BM_TextureFilter(benchmark::State& state) {
    const std::string filter = kFilters[state.range(0)];
    state.SetLabel(filter);
    render_against(state, with_filter(filter), truth(), 1);
}
BENCHMARK(BM_TextureFilter)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

// The ground truth's own cost: what supersampling pays for the same scene.
void BM_TextureSupersampled(benchmark::State& state) {
    render_against(state, with_filter("nearest"), truth(), int(state.range(0)));
}
BENCHMARK(BM_TextureSupersampled)->Arg(4)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();

const std::string kEnvScene = SPECULA_SOURCE_DIR "/validation/suite/env_filtered/scene.json";
const char* kEnvFilters[] = {"nearest", "bilinear", "mipmap", "anisotropic", "sat"};

Scene env_with_filter(const std::string& filter) {
    std::ifstream in(kEnvScene);
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json j = nlohmann::json::parse(text.str());
    j["environment"]["filter"] = filter;
    return load_scene_text(j.dump(), kEnvScene);
}

const Image& env_truth() {
    static const Image t = [] {
        RenderOptions o;
        o.spp = kTruthSpp;
        o.textures = &textures();
        return render(env_with_filter("nearest"), o);
    }();
    return t;
}

void BM_EnvironmentFilter(benchmark::State& state) {
    const std::string filter = kEnvFilters[state.range(0)];
    state.SetLabel(filter);
    render_against(state, env_with_filter(filter), env_truth(), 1);
}
BENCHMARK(BM_EnvironmentFilter)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EnvironmentSupersampled(benchmark::State& state) {
    render_against(state, env_with_filter("nearest"), env_truth(), int(state.range(0)));
}
BENCHMARK(BM_EnvironmentSupersampled)
    ->Arg(4)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace specula

BENCHMARK_MAIN();
