// SPDX-License-Identifier: Apache-2.0
// Triangle meshes: a UV sphere of about a million triangles (1000 x 500), Phong-shaded,
// through the scanline rasterizer (Mtriangles/s, one thread) and the ray tracer (Mrays/s,
// camera and shadow rays, scene build included), and the mesh build itself (tessellation and
// the averaged vertex normals).
// The ray-traced render includes the BVH build, which BM_MeshGeometry measures alone.
//   build/bin/specula_bench --benchmark_filter=Mesh
#include <benchmark/benchmark.h>

#include "materials/meshes/mesh.h"
#include "materials/params/builder.h"
#include "renderer/geometry.h"
#include "renderer/render.h"

namespace specula {
namespace {

Scene million(const std::string& shading) {
    return SceneBuilder()
        .image(320, 240)
        .camera(looking_at({0, 0.5, 4}, {0, 0, 0}, 45))
        .point_light({3, 5, 4}, {1, 1, 1})
        .material("m", Material::phong().color({0.8, 0.3, 0.2}).ks(0.5).ns(40))
        .object("mesh",
                {{"source", std::string("uv_sphere")},
                 {"segments", 1000.0},
                 {"rings", 500.0},
                 {"shading", shading}},
                "m")
        .build();
}

void BM_MeshScanline(benchmark::State& state) {
    const Scene scene = million(state.range(0) ? "gouraud" : "phong");
    RenderOptions o;
    o.renderer = RendererKind::Scanline;
    RenderStats stats;
    for (auto _ : state)
        benchmark::DoNotOptimize(render(scene, o, &stats));
    state.counters["Mtriangles/s"] = benchmark::Counter(
        double(stats.triangles) * state.iterations() / 1e6, benchmark::Counter::kIsRate);
    state.SetLabel(state.range(0) ? "gouraud" : "phong");
}
BENCHMARK(BM_MeshScanline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MeshRayTraced(benchmark::State& state) {
    const Scene scene = million("phong");
    RenderOptions o;
    o.threads = int(state.range(0));
    RenderStats stats;
    for (auto _ : state)
        benchmark::DoNotOptimize(render(scene, o, &stats));
    state.counters["Mrays/s"] =
        benchmark::Counter(double(stats.camera_rays + stats.shadow_rays) * state.iterations() / 1e6,
                           benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MeshRayTraced)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The part of a ray-traced render that is not tracing: the shape placed into render space and
// Embree's BVH over its triangles. Mrays/s of the tracing itself = rays / (render - this).
void BM_MeshGeometry(benchmark::State& state) {
    const Scene scene = million("phong");
    const ShapePlugin* p = Registry::global().find<ShapePlugin>("mesh");
    for (auto _ : state) {
        const auto shape =
            p->create(scene.objects[0].shape.params, scene.objects[0].transform, RenderFrame{});
        const Geometry geo({shape.get()});
        benchmark::DoNotOptimize(&geo);
    }
}
BENCHMARK(BM_MeshGeometry)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MeshBuild(benchmark::State& state) {
    for (auto _ : state) {
        MeshData m = uv_sphere(1.0, 1000, 500);
        compute_vertex_normals(m, NormalRule::Average);
        benchmark::DoNotOptimize(m.normals.data());
    }
}
BENCHMARK(BM_MeshBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace specula
