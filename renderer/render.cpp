// SPDX-License-Identifier: Apache-2.0
// render(): the scene prepared, the tile grid traced in parallel (renderer/tile_loops.cpp) at a
// fixed sample count or adaptively, and the statistics of the run.
#include "renderer/render.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "imaging/error.h"
#include "imaging/texture.h"
#include "renderer/adaptive.h"
#include "renderer/image_memory.h"
#include "renderer/prepared_scene.h"
#include "renderer/scanline.h"
#include "renderer/tile_loops.h"

namespace specula {
namespace {

// The solids around the camera, as POV-Ray's initial interior list (render space has the
// camera at its origin).
Interior interior_at_camera(const CompiledScene& compiled) {
    Interior inside{};
    for (std::size_t i = 0; i < compiled.shapes.size(); ++i)
        if (compiled.shapes[i]->inside(glm::dvec3(0.0)))
            inside = inside.crossed(
                int(i), compiled.materials[std::size_t(compiled.object_material[i])].ior, true);
    return inside;
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& opts, RenderStats* stats,
             const Registry& reg) {
    if (opts.spp < 1 || opts.spp > 65536)
        throw InputError("--spp: expected an integer in [1, 65536], got " +
                         std::to_string(opts.spp));
    if (!(opts.error_target >= 0) || !std::isfinite(opts.error_target))
        throw InputError("--error-target: expected a finite number >= 0, got " +
                         std::to_string(opts.error_target));
    if (opts.max_spp < 1 || opts.max_spp > 65536)
        throw InputError("--max-spp: expected an integer in [1, 65536], got " +
                         std::to_string(opts.max_spp));
    if (opts.threads < 0 || opts.threads > 1024)
        throw InputError("--threads: expected an integer in [0, 1024], got " +
                         std::to_string(opts.threads));
    check_image_fits(scene.source, scene.width, scene.height);
    if (opts.renderer == RendererKind::Scanline) {
        if (opts.precision == ShadingPrecision::Double)
            throw InputError(
                "--precision double: the ray tracer's shading reference; the "
                "scanline rasterizer shades in float only");
        if (opts.error_target > 0)
            throw InputError(
                "--error-target: adaptive sampling is the ray tracer's; the scanline "
                "rasterizer takes one sample per pixel");
        return render_scanline(scene, opts, stats, reg);
    }
    const auto t0 = std::chrono::steady_clock::now();
    RenderPlan plan = make_plan(scene, reg, opts.specialize);
    if (opts.precision == ShadingPrecision::Double) {
        plan.double_shading = true;
        plan.log.push_back("local shading: in double, the reference (--precision double)");
    }
    const PreparedScene prep(scene, opts, reg);
    const Interior camera_interior = interior_at_camera(prep.compiled);
    const auto traced_from = std::chrono::steady_clock::now();

    // Every pixel is set by its tile.
    Image img = Image::unfilled(scene.width, scene.height);
    WorkerTotals totals;
    const bool adaptive = opts.error_target > 0;
    const int base = opts.area_light_rays == AreaLightRays::Full ? 1
                     : adaptive                                  ? adaptive_first_pass(opts)
                                                                 : opts.spp;
    const TileContext ctx{prep,   plan, opts, camera_interior, adaptive ? opts.max_spp : opts.spp,
                          totals, base};
    if (adaptive)
        render_adaptive(ctx, img, stats);
    else
        render_fixed(ctx, img);
    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        stats->setup_seconds = std::chrono::duration<double>(traced_from - t0).count();
        stats->camera_rays = totals.camera;
        stats->samples = totals.camera;
        stats->shadow_rays = totals.shadow;
        stats->secondary_rays = totals.secondary;
        stats->cut_rays = totals.cut;
        stats->shadow_rays_skipped = totals.skipped;
        stats->shadow_rays_blocked = totals.blocked;
        stats->plan = plan;
        if (opts.textures) {
            stats->textures = opts.textures->count();
            stats->texture_bytes = opts.textures->memory_bytes();
        }
    }
    return img;
}

}  // namespace specula
